#include "apfield/io/run_output.h"

#include <limits>
#include <regex>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apfield/core/critical_points.h"

namespace apfield {
namespace {

Scenario scenario_of(const SimulationInput& input) {
  return {.title = "Lab", .workspace = {}, .simulation = input};
}

/// What the callers pass: the scenario's critical points.
std::vector<CriticalPoint> points_of(const Scenario& scenario) {
  return find_critical_points(scenario.simulation.field, scenario.workspace);
}

TEST(TrajectoryCsv, IntegratorRowsRoundTripExactly) {
  const Scenario scenario = scenario_of(testing::lab_integrator_one_point_obstacle());
  const SimulationResult result = simulate(scenario.simulation);
  const testing::CsvTable table = testing::parse_csv(trajectory_csv(scenario, result));
  EXPECT_EQ(table.header, (std::vector<std::string>{"step", "t", "x", "y"}));
  ASSERT_EQ(table.rows.size(), result.trajectory.states.size());
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    EXPECT_EQ(table.rows[k][0], static_cast<double>(k));
    EXPECT_EQ(table.rows[k][1], static_cast<double>(k) * 0.01);
    EXPECT_EQ(table.rows[k][2], result.trajectory.states[k].position.x());
    EXPECT_EQ(table.rows[k][3], result.trajectory.states[k].position.y());
  }
}

TEST(TrajectoryCsv, UnicycleRowsCarrySpeedAndHeading) {
  const Scenario scenario = scenario_of(testing::lab_unicycle_two_disc_obstacles());
  const SimulationResult result = simulate(scenario.simulation);
  const std::string csv = trajectory_csv(scenario, result);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "step,t,x,y,v,theta");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n') - 1),
            "0,0,2,1,1,0.7853981633974483");
  const testing::CsvTable table = testing::parse_csv(csv);
  const RobotState& last = result.trajectory.states.back();
  EXPECT_EQ(table.rows.back()[4], last.speed);
  EXPECT_EQ(table.rows.back()[5], last.heading);
}

TEST(RunJson, CarriesTheOutcomeAndMetrics) {
  const Scenario scenario = scenario_of(testing::lab_unicycle_two_disc_obstacles());
  const SimulationResult result = simulate(scenario.simulation);
  const auto json =
      nlohmann::json::parse(run_json(scenario, "lab.yaml", result, points_of(scenario)));
  EXPECT_EQ(json["scenario"], "lab.yaml");
  EXPECT_EQ(json["robot"], "unicycle");
  EXPECT_EQ(json["outcome"], std::string(to_string(result.outcome)));
  EXPECT_EQ(json["steps"], 299);
  EXPECT_EQ(json["final_state"]["theta"].get<double>(), result.trajectory.states.back().heading);
  EXPECT_EQ(json["final_distance"].get<double>(), result.metrics.final_distance);
  EXPECT_EQ(json["path_length"].get<double>(), result.metrics.path_length);
  ASSERT_EQ(json["min_clearance"].size(), 2u);
  EXPECT_EQ(json["min_clearance"][1].get<double>(), result.metrics.min_clearance[1]);
  EXPECT_EQ(json["time_to_reach"].get<double>(), *result.metrics.time_to_reach);
}

TEST(RunJson, WritesNullForAGoalNeverReached) {
  SimulationInput input = testing::lab_integrator_one_point_obstacle();
  input.settings.steps = 5;
  const Scenario scenario = scenario_of(input);
  const auto json =
      nlohmann::json::parse(run_json(scenario, "s.yaml", simulate(input), points_of(scenario)));
  EXPECT_TRUE(json["time_to_reach"].is_null());
  EXPECT_EQ(json["outcome"], "max_steps");
}

/// The lab's Figure 7 case: beta = 20 alpha, the point obstacle at (5, 5) next to the goal.
Scenario beta20_scenario() {
  SimulationInput input = testing::lab_integrator_one_point_obstacle();
  input.field.environment.obstacles = {{.center = {5, 5}, .radius = 0}};
  input.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{20.0}};
  return scenario_of(input);
}

TEST(RunJson, ListsTheCriticalPointsOfU) {
  const Scenario scenario = beta20_scenario();
  const auto json = nlohmann::json::parse(
      run_json(scenario, "s.yaml", simulate(scenario.simulation), points_of(scenario)));
  const std::vector<CriticalPoint> expected =
      find_critical_points(scenario.simulation.field, scenario.workspace);
  ASSERT_EQ(expected.size(), 2u);
  const auto& points = json.at("critical_points");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0]["kind"], "minimum");
  EXPECT_EQ(points[1]["kind"], "saddle");
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(points[i]["position"].size(), 2u);
    EXPECT_EQ(points[i]["position"][0].get<double>(), expected[i].position.x());
    EXPECT_EQ(points[i]["position"][1].get<double>(), expected[i].position.y());
    EXPECT_EQ(points[i]["potential"].get<double>(), expected[i].potential);
  }
}

TEST(RunJson, AnEmptyListWhenUHasNoCriticalPoint) {
  SimulationInput input = testing::lab_integrator_one_point_obstacle();
  input.field.terms = {KhatibRepulsion{.weight = 1.0, .influence = 2.0}};
  const Scenario scenario = scenario_of(input);
  const auto json =
      nlohmann::json::parse(run_json(scenario, "s.yaml", simulate(input), points_of(scenario)));
  EXPECT_TRUE(json.at("critical_points").is_array());
  EXPECT_TRUE(json.at("critical_points").empty());
  EXPECT_NE(run_summary(scenario, "s.yaml", simulate(input), points_of(scenario))
                .find("no critical point of U in the free workspace"),
            std::string::npos);
}

TEST(RunSummary, ListsTheCriticalPointsOfU) {
  const Scenario scenario = beta20_scenario();
  const std::string summary =
      run_summary(scenario, "s.yaml", simulate(scenario.simulation), points_of(scenario));
  // The closed form puts the minimum 1.3289 m beyond the goal and the saddle 1.7717 m behind the
  // obstacle, both on the diagonal (critical_points_test.cpp).
  EXPECT_NE(summary.find("  critical points of U:\n"
                         "    minimum at (6.9397, 6.9397), U = 9.05696, 1.3289 m from the goal\n"
                         "    saddle at (3.7472, 3.7472), U = 21.4386, 3.1859 m from the goal\n"),
            std::string::npos)
      << summary;
}

TEST(RunSummary, SaysHowTheRunEndedAndWhere) {
  const Scenario scenario = scenario_of(testing::lab_integrator_one_point_obstacle());
  const std::string summary =
      run_summary(scenario, "lab.yaml", simulate(scenario.simulation), points_of(scenario));
  EXPECT_EQ(summary.rfind("lab.yaml: reached after 299 steps (t = 2.99 s)\n", 0), 0u) << summary;
  EXPECT_NE(summary.find("final position (6.0380, 6.0291)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("min clearance 0.5505 m to obstacles[0] at (4.0000, 4.0000)"),
            std::string::npos)
      << summary;
  EXPECT_EQ(summary.find("nan"), std::string::npos);
}

/// The summary names each obstacle as the file numbers them: discs, polygons, then the map.
TEST(RunSummary, NamesPolygonsAndTheMapAfterTheDiscs) {
  Scenario scenario = scenario_of(testing::lab_integrator_one_point_obstacle());
  SimulationResult result = simulate(scenario.simulation);
  Environment& environment = scenario.simulation.field.environment;
  environment.polygons.push_back({{{8, 1}, {9, 1}, {9, 2}}});
  environment.map = make_obstacle_map(
      {.width = 1, .height = 1, .resolution = 1, .origin = {0, 9}, .cells = {Cell::occupied}},
      UnknownCells::occupied);
  result.metrics.min_clearance = {0.5, 0.25, 1.0};
  const std::string summary = run_summary(scenario, "s.yaml", result, {});
  EXPECT_NE(summary.find("  min clearance 0.5000 m to obstacles[0] at (4.0000, 4.0000)\n"
                         "  min clearance 0.2500 m to obstacles[1], a polygon of 3 vertices\n"
                         "  min clearance 1.0000 m to the map\n"),
            std::string::npos)
      << summary;
}

TEST(RunSummary, SaysAMapWithoutOccupiedCellsHasNoClearance) {
  Scenario scenario = scenario_of(testing::lab_integrator_one_point_obstacle());
  SimulationResult result = simulate(scenario.simulation);
  scenario.simulation.field.environment.map = make_obstacle_map(
      {.width = 1, .height = 1, .resolution = 1, .origin = {0, 9}, .cells = {Cell::free}},
      UnknownCells::occupied);
  result.metrics.min_clearance = {0.5, std::numeric_limits<double>::infinity()};
  const std::string summary = run_summary(scenario, "s.yaml", result, {});
  EXPECT_NE(summary.find("  no clearance to the map: it has no occupied cell\n"), std::string::npos)
      << summary;
  EXPECT_EQ(summary.find("infinite"), std::string::npos) << summary;
}

/// A run that blows up to 1e300 m: the summary stays readable, without "inf" or "nan".
TEST(RunSummary, WritesHugeAndInfiniteNumbersReadably) {
  SimulationInput input = testing::lab_integrator_one_point_obstacle();
  input.settings.dt = 50.0;
  const Scenario scenario = scenario_of(input);
  const SimulationResult result = simulate(input);
  ASSERT_EQ(result.outcome, Outcome::diverged);
  const std::string summary = run_summary(scenario, "s.yaml", result, points_of(scenario));
  EXPECT_FALSE(std::regex_search(summary, std::regex(R"(\b(inf|nan)\b)"))) << summary;
  EXPECT_NE(summary.find("infinite m from the goal"), std::string::npos) << summary;
  EXPECT_LT(summary.size(), 1000u) << summary;
}

}  // namespace
}  // namespace apfield
