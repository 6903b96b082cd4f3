#include <algorithm>
#include <filesystem>
#include <map>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/core/overloaded.h"
#include "apfield/figure/annotation_layout.h"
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

/// The labels of an Annotations layer, markup removed, by the kind of element they label.
std::multimap<std::string, std::string> labelled_elements(const Annotations& layer) {
  std::multimap<std::string, std::string> labels;
  for (const Annotation& annotation : layer.items) {
    const std::string kind = std::visit(overloaded{
                                            [](const AnnotationArrow&) { return "arrow"; },
                                            [](const AnnotationPoint&) { return "point"; },
                                            [](const AnnotationDimension&) { return "dimension"; },
                                            [](const AnnotationText&) { return "text"; },
                                        },
                                        annotation.shape);
    labels.emplace(kind, plain_text(annotation.label));
  }
  return labels;
}

TEST(Figures, TheCircularObstacleSketchLabelsItsGeometry) {
  const auto document =
      load_scenario_document(testing::figures_dir() / "sketch_q1_5_circular_obstacle.yaml");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const Scenario& scenario = document.value().scenario;
  const SimulationResult result = simulate(scenario.simulation);
  const Figure figure = build_figure(document.value().figure, {{"", &scenario, &result}});
  ASSERT_EQ(figure.panels.size(), 1u);
  const Axes& axes = figure.panels[0];
  EXPECT_FALSE(axes.decorations);     // a diagram: no frame, ticks or axis labels
  ASSERT_EQ(axes.layers.size(), 2u);  // the disc, then the annotations
  const auto& disc = std::get<Discs>(axes.layers[0]);
  ASSERT_EQ(disc.centers.size(), 1u);
  const auto& annotations = std::get<Annotations>(axes.layers[1]);
  const auto labels = labelled_elements(annotations);
  auto has = [&labels](const std::string& kind, const std::string& label) {
    const auto [first, last] = labels.equal_range(kind);
    return std::any_of(first, last, [&label](const auto& entry) { return entry.second == label; });
  };
  EXPECT_TRUE(has("point", "Pobs"));
  EXPECT_TRUE(has("point", "P (robot)"));
  EXPECT_TRUE(has("arrow", "P − Pobs"));
  EXPECT_TRUE(has("dimension", "dobs"));
  EXPECT_TRUE(has("dimension", "Robs"));
  EXPECT_TRUE(has("arrow", "nearest point of the rim"));
  // The geometry is the disc's: d_obs runs from the rim along P - P_obs to the robot at P.
  const Vec2 center = disc.centers[0];
  const Vec2 robot = scenario.simulation.start.position;
  for (const Annotation& annotation : annotations.items) {
    if (plain_text(annotation.label) != "dobs") continue;
    const auto& dimension = std::get<AnnotationDimension>(annotation.shape);
    EXPECT_NEAR((dimension.from - center).norm(), disc.radii[0], 1e-4);
    EXPECT_NEAR((dimension.to - robot).norm(), 0.0, 1e-12);
    EXPECT_NEAR((dimension.from - center).normalized().dot((robot - center).normalized()), 1.0,
                1e-8);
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
