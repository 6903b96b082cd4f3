#include "support/lab_fixtures.h"

#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <gtest/gtest.h>

namespace apfield::testing {

std::filesystem::path test_data_dir() { return APFIELD_TEST_DATA_DIR; }

std::filesystem::path figures_dir() { return APFIELD_FIGURES_DIR; }

FigureSet test_figure_set() {
  return std::string_view(APFIELD_TEST_FIGURE_SET) == "representative" ? FigureSet::representative
                                                                       : FigureSet::whole;
}

std::filesystem::path figure_set_dir(const std::filesystem::path& scratch) {
  if (test_figure_set() == FigureSet::whole) {
    ::testing::Test::RecordProperty("figure_set", "whole");
    return figures_dir();
  }
  ::testing::Test::RecordProperty("figure_set", "representative");
  std::filesystem::create_directories(scratch);
  for (const std::string& stem : kRepresentativeFigures) {
    std::filesystem::copy_file(figures_dir() / (stem + ".yaml"), scratch / (stem + ".yaml"));
  }
  return scratch;
}

Scenario lab_scenario(SimulationInput input) {
  return {.title = "Lab", .workspace = {}, .simulation = std::move(input)};
}

SimulationInput lab_integrator_one_point_obstacle() {
  SimulationInput input;
  input.field.environment = {.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0}}};
  input.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{1.0}};
  input.robot = IntegratorRobot{};
  input.start.position = {2, 1};
  input.settings = {.dt = 0.01, .steps = 299};
  return input;
}

SimulationInput lab_unicycle_two_disc_obstacles() {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.field.environment.obstacles = {{.center = {4, 4}, .radius = 0.2},
                                       {.center = {6, 4}, .radius = 0.2}};
  input.robot = UnicycleRobot{.speed_gain = 1.0, .heading_gain = 10.0};
  input.start = {.position = {2, 1}, .speed = 1.0, .heading = std::numbers::pi / 4};
  return input;
}

SimulationInput disc_trap() {
  SimulationInput input;
  std::vector<Disc> trap;
  for (int i = 0; i <= 6; ++i) trap.push_back({{6.0, 3.8 + 0.4 * i}, 0.25});
  for (int i = 1; i <= 3; ++i) {
    trap.push_back({{6.0 - 0.4 * i, 3.8}, 0.25});
    trap.push_back({{6.0 - 0.4 * i, 6.2}, 0.25});
  }
  input.field = {.environment = {.goal = {8.5, 5}, .obstacles = trap},
                 .terms = {QuadraticAttraction{1.0}, InverseRepulsion{0.05}}};
  return input;
}

CsvTable parse_csv(const std::string& text) {
  std::istringstream in(text);
  CsvTable table;
  std::string line;
  auto split = [](const std::string& row) {
    std::vector<std::string> cells;
    std::istringstream cells_in(row);
    std::string cell;
    while (std::getline(cells_in, cell, ',')) cells.push_back(cell);
    return cells;
  };
  if (!std::getline(in, line)) throw std::runtime_error("CSV has no header");
  table.header = split(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& cell : split(line)) row.push_back(std::stod(cell));
    if (row.size() != table.header.size()) throw std::runtime_error("ragged CSV row: " + line);
    table.rows.push_back(row);
  }
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_csv(text.str());
}

}  // namespace apfield::testing
