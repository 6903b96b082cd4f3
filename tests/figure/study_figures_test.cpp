#include <cmath>

#include <gtest/gtest.h>

#include "apfield/figure/basin_figure.h"
#include "apfield/figure/figure_layout.h"
#include "apfield/figure/sweep_figure.h"

namespace apfield {
namespace {

Scenario lab_scenario() {
  Scenario scenario;
  scenario.title = "two discs";
  scenario.simulation.field = {
      .environment = {.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0.2}}},
      .terms = {QuadraticAttraction{1.0}, InverseRepulsion{1.0}}};
  scenario.simulation.robot = UnicycleRobot{};
  return scenario;
}

template <typename Layer>
const Layer* find_layer(const Axes& axes) {
  for (const auto& layer : axes.layers) {
    if (const auto* found = std::get_if<Layer>(&layer)) return found;
  }
  return nullptr;
}

BasinMap two_by_two() {
  return {.grid = 2,
          .cells = {{Outcome::reached, 1.5},
                    {Outcome::stalled, std::nullopt},
                    {Outcome::reached, 0.5},
                    {Outcome::collided, std::nullopt}}};
}

TEST(BasinFigure, ColoursCellsByOutcomeWithEachSharedOutcomeInTheLegend) {
  const Figure figure = build_basin_figure({}, lab_scenario(), {.grid = 2}, two_by_two());
  ASSERT_EQ(figure.panels.size(), 1u);
  const auto* map = find_layer<CategoryMap>(figure.panels[0]);
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(map->origin, Vec2(2.5, 2.5));
  EXPECT_EQ(map->spacing, 5.0);
  EXPECT_EQ(map->cells, (std::vector<std::uint8_t>{0, 1, 0, 4}));
  EXPECT_EQ(map->categories[0].color, outcome_color(Outcome::reached));
  EXPECT_EQ(map->categories[0].label, "reached · 50.0 %");
  EXPECT_EQ(map->categories[4].label, "collided · 25.0 %");
  std::vector<std::string> labels;
  for (const LegendItem& item : legend_items(figure)) labels.push_back(item.label);
  EXPECT_NE(std::find(labels.begin(), labels.end(), "stalled · 25.0 %"), labels.end());
  EXPECT_EQ(std::find(labels.begin(), labels.end(), "oscillating · 0.0 %"), labels.end());
  EXPECT_NE(figure.subtitle.find("2 × 2 starts · θ₀ = 0 rad"), std::string::npos)
      << figure.subtitle;
  EXPECT_FALSE(figure.panels[0].colorbar);
}

TEST(BasinFigure, LeavesOutTheStartsWhereTheRobotDoesNotFit) {
  // Cell centres (2.5, 2.5), (7.5, 2.5), (2.5, 7.5), (7.5, 7.5) of the default workspace; a
  // robot of radius 0.5 overlaps the disc of radius 0.2 at (7.9, 2.5) from the second.
  Scenario scenario = lab_scenario();
  scenario.simulation.field.environment.obstacles = {{.center = {7.9, 2.5}, .radius = 0.2}};
  scenario.simulation.field.environment.robot_radius = 0.5;
  const Figure figure = build_basin_figure({}, scenario, {.grid = 2}, two_by_two());
  const auto* map = find_layer<CategoryMap>(figure.panels[0]);
  ASSERT_NE(map, nullptr);
  const auto no_room = static_cast<std::uint8_t>(kOutcomes.size());
  EXPECT_EQ(map->cells, (std::vector<std::uint8_t>{0, no_room, 0, 4}));
  EXPECT_EQ(map->categories[no_room].label, "no room for the robot (left out)");
  EXPECT_EQ(map->categories[0].label, "reached · 66.7 %");
  EXPECT_EQ(map->categories[1].label, "stalled · 0.0 %");
  EXPECT_EQ(map->categories[4].label, "collided · 33.3 %");
}

TEST(BasinFigure, SharesOfAMapWithoutRoomForTheRobotAreZeroNotNaN) {
  Scenario scenario = lab_scenario();
  scenario.simulation.field.environment.robot_radius = 20.0;
  const Figure figure = build_basin_figure({}, scenario, {.grid = 2}, two_by_two());
  const auto* map = find_layer<CategoryMap>(figure.panels[0]);
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(map->cells, std::vector<std::uint8_t>(4, static_cast<std::uint8_t>(kOutcomes.size())));
  EXPECT_EQ(map->categories[0].label, "reached · 0.0 %");
}

TEST(BasinFigure, EachCategoryIsNamedByItsOutcomesLabel) {
  const Figure figure = build_basin_figure({}, lab_scenario(), {.grid = 2}, two_by_two());
  const auto* map = find_layer<CategoryMap>(figure.panels[0]);
  ASSERT_NE(map, nullptr);
  // One category per outcome, then the starts without room for the robot.
  ASSERT_EQ(map->categories.size(), kOutcomes.size() + 1);
  for (Outcome outcome : kOutcomes) {
    const std::string& label = map->categories[static_cast<std::size_t>(outcome)].label;
    EXPECT_EQ(label.rfind(std::string(outcome_label(outcome)) + " · ", 0), 0u) << label;
  }
}

TEST(BasinFigure, ByTimeShadesReachedCellsAndKeepsTheRestByOutcome) {
  const Figure figure = build_basin_figure({.basin_coloring = BasinColoring::time}, lab_scenario(),
                                           {.grid = 2, .headings = 8}, two_by_two());
  const auto* times = find_layer<Heatmap>(figure.panels[0]);
  const auto* map = find_layer<CategoryMap>(figure.panels[0]);
  ASSERT_NE(times, nullptr);
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(times->values[0], 1.5);
  EXPECT_TRUE(std::isnan(times->values[1]));
  EXPECT_EQ(map->cells[0], kNoCategory);
  EXPECT_EQ(map->cells[1], 1);
  ASSERT_TRUE(figure.panels[0].colorbar);
  // The scale ends at the 99th percentile of the times, rank rounded down: of two, the smaller.
  EXPECT_EQ(figure.panels[0].colorbar->max, 0.5);
  EXPECT_NE(figure.subtitle.find("worst of 8 headings"), std::string::npos);
}

SweepPlan beta_sweep(std::size_t values) {
  SweepPlan plan;
  plan.axes.push_back({.key = "potential.repulsive.weight", .label = "β"});
  for (std::size_t v = 0; v < values; ++v) {
    plan.axes[0].values.push_back(std::to_string(v + 1));
    plan.axes[0].positions.push_back(static_cast<double>(v + 1));
    plan.runs.push_back(
        {.value_index = {v}, .label = "β = " + std::to_string(v + 1), .scenario = lab_scenario()});
  }
  plan.axes[0].position_label = "β";
  plan.metric = Metric::time_to_reach;
  return plan;
}

std::vector<SimulationResult> results_for(const SweepPlan& plan) {
  std::vector<SimulationResult> results(plan.runs.size());
  for (std::size_t r = 0; r < results.size(); ++r) {
    results[r].trajectory.states = {RobotState{}, RobotState{.position = {1, 1}}};
    if (r != 1) results[r].metrics.time_to_reach = 2.0 * static_cast<double>(r);
  }
  return results;
}

TEST(SweepFigure, DrawsTrajectoriesBesideTheMetricWithGapsForMissingValues) {
  const SweepPlan plan = beta_sweep(3);
  const Figure figure = build_sweep_figure({}, plan, results_for(plan));
  ASSERT_EQ(figure.panels.size(), 2u);
  EXPECT_TRUE(figure.panels[0].equal_aspect);
  const Axes& metric = figure.panels[1];
  EXPECT_FALSE(metric.equal_aspect);
  EXPECT_EQ(metric.x.label, "β");
  EXPECT_EQ(metric.y.label, "time to reach the goal [s]");
  const auto* series = find_layer<Series>(metric);
  ASSERT_NE(series, nullptr);
  ASSERT_EQ(series->points.size(), 3u);
  EXPECT_EQ(series->points[2], Vec2(3, 4));
  EXPECT_TRUE(std::isnan(series->points[1].y()));
  EXPECT_EQ(metric.y.min, 0.0);
  EXPECT_GT(metric.y.max, 4.0);
  EXPECT_LT(metric.x.min, 1.0);
}

TEST(SweepFigure, DrawsNoLineThroughARunThatCollidedOrDiverged) {
  const SweepPlan plan = beta_sweep(4);
  std::vector<SimulationResult> results = results_for(plan);
  results[2].outcome = Outcome::collided;  // with a value: a cross, not joined to the others
  results[3].outcome = Outcome::diverged;
  results[3].metrics.time_to_reach.reset();  // without one: nothing at all
  const Figure figure = build_sweep_figure({}, plan, results);
  const Axes& metric = figure.panels[1];
  const auto* series = find_layer<Series>(metric);
  ASSERT_NE(series, nullptr);
  ASSERT_EQ(series->points.size(), 4u);
  EXPECT_EQ(series->points[0], Vec2(1, 0));
  EXPECT_TRUE(std::isnan(series->points[2].y()));
  EXPECT_TRUE(std::isnan(series->points[3].y()));
  std::vector<const Markers*> crosses;
  for (const Layer& layer : metric.layers) {
    const auto* markers = std::get_if<Markers>(&layer);
    if (markers && markers->shape == MarkerShape::cross) crosses.push_back(markers);
  }
  ASSERT_EQ(crosses.size(), 1u);
  EXPECT_EQ(crosses[0]->positions, std::vector<Vec2>{Vec2(3, 4)});
  EXPECT_EQ(crosses[0]->label, "collided (point not joined)");
  EXPECT_GT(metric.y.max, 4.0);  // the cross is inside the axes
}

TEST(SweepFigure, NamesUpToEightRunsInTheLegend) {
  const SweepPlan plan = beta_sweep(kMaxLegendRuns);
  const Figure figure = build_sweep_figure({}, plan, results_for(plan));
  EXPECT_FALSE(figure.panels[0].colorbar.has_value());
  std::size_t named = 0;
  for (const LegendItem& item : legend_items(figure)) named += item.label.starts_with("β = ");
  EXPECT_EQ(named, kMaxLegendRuns);
}

TEST(SweepFigure, ColoursMoreThanEightRunsByValueWithAColourBarInsteadOfALegend) {
  const SweepPlan plan = beta_sweep(11);
  const Figure figure = build_sweep_figure({}, plan, results_for(plan));
  const Axes& map = figure.panels[0];
  ASSERT_TRUE(map.colorbar.has_value());
  EXPECT_EQ(map.colorbar->label, "β");
  EXPECT_EQ(map.colorbar->min, 1.0);
  EXPECT_EQ(map.colorbar->max, 11.0);
  for (const LegendItem& item : legend_items(figure)) {
    EXPECT_FALSE(item.label.starts_with("β = ")) << item.label;
  }
  std::vector<Color> path_colors;
  for (const Layer& layer : map.layers) {
    if (const auto* path = std::get_if<Path>(&layer)) path_colors.push_back(path->stroke.color);
  }
  ASSERT_EQ(path_colors.size(), 11u);
  EXPECT_EQ(path_colors.front(), color_at(ColorMap::viridis, 0.0));
  EXPECT_EQ(path_colors[5], color_at(ColorMap::viridis, 0.5));
  EXPECT_EQ(path_colors.back(), color_at(ColorMap::viridis, 1.0));
}

TEST(SweepFigure, BeyondTheTrajectoryLimitDrawsOnlyTheMetric) {
  const SweepPlan plan = beta_sweep(kMaxSweepTrajectories + 1);
  EXPECT_FALSE(sweep_draws_trajectories(plan));
  const Figure figure = build_sweep_figure({}, plan, results_for(plan));
  ASSERT_EQ(figure.panels.size(), 1u);
  EXPECT_FALSE(figure.panels[0].equal_aspect);
}

}  // namespace
}  // namespace apfield
