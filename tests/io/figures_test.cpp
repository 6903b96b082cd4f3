#include <filesystem>
#include <map>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/io/scenario_file.h"

namespace apfield {
namespace {

std::vector<std::filesystem::path> figure_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(testing::figures_dir())) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Scenario load(const std::string& stem) {
  const auto loaded = load_scenario(testing::figures_dir() / (stem + ".yaml"));
  if (!loaded) throw std::runtime_error(to_string(loaded.error()));
  return loaded.value();
}

TEST(Figures, EveryScenarioLoadsAndNeverEntersAnObstacle) {
  const std::vector<std::filesystem::path> files = figure_files();
  ASSERT_GE(files.size(), 5u);
  for (const auto& file : files) {
    const auto loaded = load_scenario(file);
    ASSERT_TRUE(loaded.ok()) << to_string(loaded.error());
    const SimulationResult result = simulate(loaded.value().simulation);
    EXPECT_NE(result.outcome, Outcome::collided) << file;
    EXPECT_NE(result.outcome, Outcome::diverged) << file;
    for (const RobotState& state : result.trajectory.states) {
      EXPECT_FALSE(
          touches_any(loaded.value().simulation.field.environment.obstacles, state.position))
          << file;
    }
  }
}

/// The outcomes the reference report describes, in apfield's words.
TEST(Figures, OutcomesAreTheOnesTheReportDescribes) {
  const std::map<std::string, Outcome> expected{
      {"fig03_integrator_trajectory", Outcome::reached},
      {"fig05_unicycle_trajectory", Outcome::max_steps},  // still circling the goal at t = 2.99 s
      {"fig07_unicycle_beta20_trajectory", Outcome::max_steps},  // held off the goal
      {"fig09_unicycle_disc_trajectory", Outcome::reached},
      {"fig10_unicycle_two_discs_trajectory", Outcome::max_steps},  // circling, 0.14 m out
  };
  for (const auto& [stem, outcome] : expected) {
    EXPECT_EQ(simulate(load(stem).simulation).outcome, outcome) << stem;
  }
  const SimulationResult beta20 = simulate(load("fig07_unicycle_beta20_trajectory").simulation);
  EXPECT_GT(beta20.metrics.final_distance, 1.0);
}

TEST(Figures, ScenarioFilesReproduceTheLabsTrajectories) {
  const std::pair<const char*, const char*> pairs[] = {
      {"fig03_integrator_trajectory", "integrator_one_point_obstacle.csv"},
      {"fig10_unicycle_two_discs_trajectory", "unicycle_two_disc_obstacles.csv"},
  };
  for (const auto& [stem, lab_file] : pairs) {
    const SimulationResult result = simulate(load(stem).simulation);
    const testing::CsvTable lab =
        testing::read_csv(testing::test_data_dir() / "lab-trajectories" / lab_file);
    ASSERT_EQ(result.trajectory.states.size(), lab.rows.size()) << stem;
    for (std::size_t k = 0; k < lab.rows.size(); ++k) {
      ASSERT_NEAR(result.trajectory.states[k].position.x(), lab.rows[k][1], 1e-12) << stem << k;
      ASSERT_NEAR(result.trajectory.states[k].position.y(), lab.rows[k][2], 1e-12) << stem << k;
    }
  }
}

}  // namespace
}  // namespace apfield
