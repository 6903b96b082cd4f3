#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "apfield/core/scenario.h"
#include "apfield/core/simulation.h"

namespace apfield::testing {

/// tests/data, where the copied reference data lives.
std::filesystem::path test_data_dir();

/// figures/, the scenario files of the reference report.
std::filesystem::path figures_dir();

/// The figures the whole-set tests (report, gallery, manifest, determinism) run over.
enum class FigureSet {
  whole,           ///< every file of figures/
  representative,  ///< kRepresentativeFigures: where the whole set takes minutes (sanitizers)
};

/// One figure of each kind of output, with the sketch that opens the set: a field map, a map
/// with its animation, a panel grid with its animation, a sweep with its CSV, a basin map by
/// outcome and one by time, a 3D surface; each in PNG, SVG and PDF, and all in report.pdf.
inline const std::vector<std::string> kRepresentativeFigures{
    "sketch_q1_5_circular_obstacle", "fig01_integrator_field_initial",
    "fig05_unicycle_trajectory",     "beyond_circling",
    "sweep_q3_4_beta_ratio",         "basin_two_discs_unicycle",
    "basin_two_discs_unicycle_time", "surface_two_discs"};

/// The set this build's tests run over: whole unless configured with
/// -DAPFIELD_TEST_FIGURE_SET=representative, as the sanitize preset is.
FigureSet test_figure_set();

/// A folder holding the test figure set's scenario files: figures/ itself for the whole set,
/// else `scratch`, created, with a copy of each representative file. Records the set's name as
/// the running test's property `figure_set` (in the JUnit report).
std::filesystem::path figure_set_dir(const std::filesystem::path& scratch);

/// A scenario titled "Lab" that runs `input`.
Scenario lab_scenario(SimulationInput input);

/// The lab's Question 2 run: integrator, start (2, 1), goal (6, 6), point obstacle at (4, 4),
/// alpha = beta = 1, dt = 0.01, 299 steps.
SimulationInput lab_integrator_one_point_obstacle();

/// The lab's Question 4.3 run: unicycle, v0 = 1, theta0 = pi/4, discs of radius 0.2 at (4, 4)
/// and (6, 4), otherwise as above.
SimulationInput lab_unicycle_two_disc_obstacles();

/// A pocket of discs round (5, 5), open towards -x, between the left of the workspace and the goal
/// (8.5, 5): integrator, quadratic attraction with alpha 1 and inverse repulsion with beta 0.05,
/// so that starts in front of the opening stall in it.
SimulationInput disc_trap();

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
