#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support/figure_layers.h"
#include "support/map_fixture.h"
#include <gtest/gtest.h>

#include "apfield/core/simulation.h"
#include "apfield/figure/animation_builder.h"
#include "apfield/figure/basin_figure.h"
#include "apfield/figure/color.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/figure/figure_layout.h"

namespace apfield {
namespace {

using testing::layers_of;

using testing::hand_made_map_scenario;

template <class T>
std::ptrdiff_t index_of(const Axes& axes) {
  const auto found = std::find_if(axes.layers.begin(), axes.layers.end(), [](const Layer& layer) {
    return std::holds_alternative<T>(layer);
  });
  return found == axes.layers.end() ? -1 : found - axes.layers.begin();
}

FigureSpec showing(std::vector<FigureElement> show) {
  FigureSpec spec;
  spec.show = std::move(show);
  return spec;
}

Figure map_figure(const FigureSpec& spec, const Scenario& scenario, SimulationResult& result) {
  result = simulate(scenario.simulation);
  return build_figure(spec, {{"", &scenario, &result}});
}

/// Expects `layer`'s cells to be the hand-made map's: 10 x 10 cells of 1 m from (0, 0).
template <class CellLayer>
void expect_on_the_maps_cells(const CellLayer& layer) {
  EXPECT_EQ(layer.columns, 10);
  EXPECT_EQ(layer.rows, 10);
  EXPECT_EQ(layer.spacing, 1.0);
  EXPECT_EQ(layer.origin, Vec2(0.5, 0.5));  // the centre of cell (0, 0)
}

TEST(MapFigure, DrawsTheMapsCellsAtItsResolutionUnderThePath) {
  const Scenario scenario = hand_made_map_scenario();
  SimulationResult result;
  const Figure figure = map_figure(FigureSpec{}, scenario, result);
  const Axes& axes = figure.panels[0];
  const auto maps = layers_of<CategoryMap>(axes);
  ASSERT_EQ(maps.size(), 1u);
  const CategoryMap& map = *maps[0];
  expect_on_the_maps_cells(map);
  ASSERT_EQ(map.cells.size(), 100u);
  auto category = [&map](int column, int row) -> const Category* {
    const std::uint8_t cell = map.cells[static_cast<std::size_t>(row * 10 + column)];
    return cell < map.categories.size() ? &map.categories[cell] : nullptr;
  };
  EXPECT_EQ(category(0, 0), nullptr);  // free: transparent, the axes' white
  ASSERT_NE(category(4, 5), nullptr);
  EXPECT_EQ(category(4, 5)->color, palette::kMapOccupied);
  EXPECT_EQ(category(4, 5)->label, "occupied");
  ASSERT_NE(category(9, 3), nullptr);
  EXPECT_EQ(category(9, 3)->color, palette::kMapUnknown);
  EXPECT_EQ(category(9, 3)->label, "unknown (as occupied)");
  EXPECT_LT(index_of<CategoryMap>(axes), index_of<Path>(axes));
}

/// The labels of the figure's legend, in its order.
std::vector<std::string> legend_labels(const Figure& figure) {
  std::vector<std::string> labels;
  for (const LegendItem& item : legend_items(figure)) labels.push_back(item.label);
  return labels;
}

TEST(MapFigure, NamesOccupiedCellsInTheLegendAndUnknownOnesWhenThereAreSome) {
  Scenario scenario = hand_made_map_scenario();
  SimulationResult result;
  const FigureSpec spec = showing({FigureElement::obstacles});
  EXPECT_EQ(legend_labels(map_figure(spec, scenario, result)),
            (std::vector<std::string>{"occupied", "unknown (as occupied)"}));
  OccupancyGrid known = testing::hand_made_grid();
  std::replace(known.cells.begin(), known.cells.end(), Cell::unknown, Cell::free);
  scenario.simulation.field.environment.map = make_obstacle_map(known, UnknownCells::free);
  EXPECT_EQ(legend_labels(map_figure(spec, scenario, result)),
            (std::vector<std::string>{"occupied"}));
}

TEST(MapFigure, DrawsNoArrowInAnOccupiedOrUnknownCell) {
  const Scenario scenario = hand_made_map_scenario();
  SimulationResult result;
  FigureSpec spec;
  spec.field_spacing = 0.25;
  const Figure figure = map_figure(spec, scenario, result);
  const auto quivers = layers_of<Quiver>(figure.panels[0]);
  ASSERT_EQ(quivers.size(), 1u);
  std::size_t free_arrows = 0;
  for (const Vec2& p : quivers[0]->positions) {
    const bool block = p.x() > 4 && p.x() < 6 && p.y() > 4 && p.y() < 6;
    EXPECT_FALSE(block) << "an arrow at (" << p.x() << ", " << p.y() << ") in the block";
    EXPECT_LT(p.x(), 9.0) << "an arrow at (" << p.x() << ", " << p.y() << ") in unknown cells";
    free_arrows += 1;
  }
  // The 40 x 40 cell centres less the block's 64 and the unknown strip's 160, less at most the
  // goal's one: every free centre keeps its arrow.
  EXPECT_GE(free_arrows, 1600u - 64u - 160u - 1u);
}

TEST(MapFigure, DrawsTheClearanceAtTheMapsCellsLeavingObstaclesTransparent) {
  const Scenario scenario = hand_made_map_scenario();
  SimulationResult result;
  const Figure figure =
      map_figure(showing({FigureElement::distance, FigureElement::obstacles}), scenario, result);
  const Axes& axes = figure.panels[0];
  const auto heatmaps = layers_of<Heatmap>(axes);
  ASSERT_EQ(heatmaps.size(), 1u);
  const Heatmap& clearance = *heatmaps[0];
  expect_on_the_maps_cells(clearance);
  const Environment& environment = scenario.simulation.field.environment;
  auto value = [&clearance](int i, int j) {
    return clearance.values[static_cast<std::size_t>(j * clearance.columns + i)];
  };
  EXPECT_TRUE(std::isnan(value(4, 4)));  // in the occupied block
  EXPECT_TRUE(std::isnan(value(9, 0)));  // unknown, counted as occupied
  EXPECT_EQ(value(0, 0), least_clearance(environment, {0.5, 0.5}));
  EXPECT_EQ(value(2, 4), least_clearance(environment, {2.5, 4.5}));
  EXPECT_GT(value(0, 0), 0.0);
  ASSERT_TRUE(axes.colorbar);
  EXPECT_EQ(axes.colorbar->label, "clearance [m]");
  double greatest = 0.0;
  for (const double v : clearance.values)
    greatest = std::isnan(v) ? greatest : std::max(greatest, v);
  EXPECT_EQ(axes.colorbar->max, greatest);
  // Its contours, named with their levels, lie over it and under the map's cells.
  const auto lines = layers_of<Lines>(axes);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0]->polylines.empty());
  EXPECT_EQ(lines[0]->label.rfind("clearance ", 0), 0u) << lines[0]->label;
  EXPECT_LT(index_of<Heatmap>(axes), index_of<Lines>(axes));
  EXPECT_LT(index_of<Lines>(axes), index_of<CategoryMap>(axes));
}

TEST(MapFigure, DrawsTheClearanceOfDiscsOnTheHeatMapsGridWithoutAMap) {
  Scenario scenario = hand_made_map_scenario();
  scenario.simulation.field.environment.map = nullptr;
  scenario.simulation.field.environment.obstacles = {{.center = {5, 5}, .radius = 1.0}};
  SimulationResult result;
  const Figure figure = map_figure(showing({FigureElement::distance}), scenario, result);
  const Heatmap& clearance = *layers_of<Heatmap>(figure.panels[0])[0];
  EXPECT_EQ(clearance.columns, 240);
  EXPECT_EQ(clearance.rows, 240);
  for (int j = 0; j < clearance.rows; ++j) {
    for (int i = 0; i < clearance.columns; ++i) {
      const Vec2 p = clearance.origin + clearance.spacing * Vec2(i, j);
      const double value = clearance.values[static_cast<std::size_t>(j * 240 + i)];
      if ((p - Vec2(5, 5)).norm() <= 1.0) {
        ASSERT_TRUE(std::isnan(value)) << p.transpose();
      } else {
        ASSERT_NEAR(value, (p - Vec2(5, 5)).norm() - 1.0, 1e-12) << p.transpose();
      }
    }
  }
}

TEST(MapFigure, DrawsTheRobotToScaleAndItsFootprintUnderThePath) {
  const double radius = 0.3;
  const Scenario scenario = hand_made_map_scenario(radius);
  SimulationResult result;
  const Figure figure =
      map_figure(showing({FigureElement::obstacles, FigureElement::start, FigureElement::end,
                          FigureElement::path, FigureElement::footprint}),
                 scenario, result);
  const Axes& axes = figure.panels[0];
  const auto bands = layers_of<Band>(axes);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_EQ(bands[0]->width, 2 * radius);
  EXPECT_EQ(bands[0]->label, "footprint");
  ASSERT_EQ(bands[0]->points.size(), result.trajectory.states.size());
  EXPECT_EQ(bands[0]->points.back(), result.trajectory.states.back().position);
  const auto bodies = layers_of<Discs>(axes);
  ASSERT_EQ(bodies.size(), 1u);  // the map has no discs: these are the robot's
  EXPECT_EQ(bodies[0]->centers, (std::vector<Vec2>{scenario.simulation.start.position,
                                                   result.trajectory.states.back().position}));
  EXPECT_EQ(bodies[0]->radii, (std::vector<double>{radius, radius}));
  EXPECT_EQ(bodies[0]->label, "robot, r = 0.3 m");
  EXPECT_LT(index_of<Band>(axes), index_of<Path>(axes));
  EXPECT_LT(index_of<Discs>(axes), index_of<Path>(axes));
  EXPECT_LT(index_of<Discs>(axes), index_of<Markers>(axes));
}

TEST(MapFigure, DrawsNeitherBodiesNorFootprintForAPointRobot) {
  const Scenario scenario = hand_made_map_scenario(0.0);
  SimulationResult result;
  const Figure figure =
      map_figure(showing({FigureElement::start, FigureElement::end, FigureElement::footprint}),
                 scenario, result);
  EXPECT_TRUE(layers_of<Band>(figure.panels[0]).empty());
  EXPECT_TRUE(layers_of<Discs>(figure.panels[0]).empty());
}

TEST(MapFigure, FillsPolygonsAsDiscsAreFilled) {
  Scenario scenario = hand_made_map_scenario();
  Environment& environment = scenario.simulation.field.environment;
  environment.map = nullptr;
  environment.obstacles = {{.center = {2, 7}, .radius = 0.5}};
  environment.polygons = {{{{6, 2}, {8, 2}, {7, 4}}}};
  SimulationResult result;
  const Figure figure = map_figure(showing({FigureElement::obstacles}), scenario, result);
  const auto lines = layers_of<Lines>(figure.panels[0]);
  ASSERT_EQ(lines.size(), 1u);
  const Discs& discs = *layers_of<Discs>(figure.panels[0])[0];
  EXPECT_TRUE(lines[0]->closed);
  EXPECT_EQ(lines[0]->fill, discs.fill);
  EXPECT_EQ(lines[0]->label, discs.label);
  EXPECT_EQ(lines[0]->polylines, (std::vector<std::vector<Vec2>>{{{6, 2}, {8, 2}, {7, 4}}}));
}

TEST(MapFigure, DrawsTheMapsObstacleCellsOverABasinMap) {
  const Scenario scenario = hand_made_map_scenario();
  const BasinMap basin{.grid = 5, .cells = std::vector<BasinCell>(25, {Outcome::reached, 1.0})};
  const Figure figure = build_basin_figure(FigureSpec{}, scenario, BasinSpec{.grid = 5}, basin);
  const auto maps = layers_of<CategoryMap>(figure.panels[0]);
  ASSERT_EQ(maps.size(), 2u);  // the basin's cells, then the map's over them
  EXPECT_EQ(maps[0]->columns, 5);
  EXPECT_EQ(maps[1]->columns, 10);
  EXPECT_EQ(maps[1]->cells[0], kNoCategory);  // a free cell lets the basin show through
}

TEST(MapFigure, AnimatesOverTheMapAPointRobotWithASizeAsItsDiscToScale) {
  const Scenario scenario = hand_made_map_scenario(0.25);
  const SimulationResult result = simulate(scenario.simulation);
  const auto animation = build_animation(FigureSpec{}, {{"", &scenario, &result}}, {});
  ASSERT_TRUE(animation.ok()) << animation.error().message;
  const auto maps = layers_of<CategoryMap>(animation.value().scene.panels[0]);
  ASSERT_EQ(maps.size(), 1u);
  EXPECT_EQ(maps[0]->columns, 10);
  const Lines& robot = animation.value().tracks[0].robot;
  ASSERT_FALSE(robot.polylines.empty());
  EXPECT_EQ(robot.label, "robot, r = 0.25 m");
  for (const Vec2& point : robot.polylines.front()) {
    EXPECT_NEAR((point - scenario.simulation.start.position).norm(), 0.25, 1e-12);
  }
}

}  // namespace
}  // namespace apfield
