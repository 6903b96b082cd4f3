#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "apfield/core/simulation.h"

namespace apfield::testing {

/// tests/data, where the copied reference data lives.
std::filesystem::path test_data_dir();

/// figures/, the scenario files of the reference report.
std::filesystem::path figures_dir();

/// The lab's Question 2 run: integrator, start (2, 1), goal (6, 6), point obstacle at (4, 4),
/// alpha = beta = 1, dt = 0.01, 299 steps.
SimulationInput lab_integrator_one_point_obstacle();

/// The lab's Question 4.3 run: unicycle, v0 = 1, theta0 = pi/4, discs of radius 0.2 at (4, 4)
/// and (6, 4), otherwise as above.
SimulationInput lab_unicycle_two_disc_obstacles();

/// A numeric CSV file with a header row, as the lab's trajectory files are.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

/// Reads a CSV file of numbers; fails the calling test (by exception) when it cannot.
CsvTable read_csv(const std::filesystem::path& path);

/// The same from text in memory.
CsvTable parse_csv(const std::string& text);

}  // namespace apfield::testing
