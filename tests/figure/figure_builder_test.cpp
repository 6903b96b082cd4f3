#include "apfield/figure/figure_builder.h"

#include <algorithm>
#include <string>
#include <vector>

#include "support/fake_text.h"
#include "support/figure_layers.h"
#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/core/critical_points.h"
#include "apfield/figure/figure_layout.h"
#include "apfield/figure/marks.h"

namespace apfield {
namespace {

using testing::layers_of;

using testing::fake_measure;

using testing::lab_scenario;

TEST(BuildFigure, DrawsTheDefaultLayersOfOneRun) {
  const Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  const SimulationResult result = simulate(scenario.simulation);
  const Figure figure = build_figure(FigureSpec{}, {{"", &scenario, &result}});
  ASSERT_EQ(figure.panels.size(), 1u);
  EXPECT_EQ(figure.title, "Lab");
  EXPECT_NEAR(figure.width, 576.0, 1e-12);  // 800 px at 100 dpi
  const Axes& axes = figure.panels[0];
  ASSERT_EQ(layers_of<Quiver>(axes).size(), 1u);
  ASSERT_EQ(layers_of<Path>(axes).size(), 1u);
  EXPECT_EQ(layers_of<Path>(axes)[0]->points.size(), result.trajectory.states.size());
  EXPECT_EQ(layers_of<Markers>(axes).size(), 4u);  // point obstacle, start, goal, end
}

TEST(BuildFigure, QuiverArrowsAreUnitAndNeverInsideAnObstacle) {
  const Scenario scenario = lab_scenario(testing::lab_unicycle_two_disc_obstacles());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.field_spacing = 0.2;
  const Figure figure = build_figure(spec, {{"", &scenario, &result}});
  const Quiver& quiver = *layers_of<Quiver>(figure.panels[0])[0];
  std::size_t free_points = 0;  // cell centres outside both discs: each must carry an arrow
  for (int i = 0; i < 50; ++i) {
    for (int j = 0; j < 50; ++j) {
      const Vec2 p = Vec2(0.1, 0.1) + 0.2 * Vec2(i, j);
      free_points += touches_any(scenario.simulation.field.environment.obstacles, p) ? 0u : 1u;
    }
  }
  EXPECT_EQ(quiver.positions.size(), free_points);
  EXPECT_LT(free_points, 50u * 50u);
  for (const Vec2& p : quiver.positions) {  // centred in their cells, never on the frame
    EXPECT_GT(p.x(), 0.0);
    EXPECT_LT(p.y(), 10.0);
  }
  for (std::size_t i = 0; i < quiver.positions.size(); ++i) {
    EXPECT_NEAR(quiver.directions[i].norm(), 1.0, 1e-12);
    EXPECT_FALSE(touches_any(scenario.simulation.field.environment.obstacles, quiver.positions[i]));
    const Vec2 down = -gradient(scenario.simulation.field, quiver.positions[i]).value();
    EXPECT_GT(down.dot(quiver.directions[i]), 0.999 * down.norm());
  }
}

TEST(BuildFigure, ShowsOnlyTheChosenLayers) {
  const Scenario scenario = lab_scenario(testing::lab_unicycle_two_disc_obstacles());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::obstacles, FigureElement::start, FigureElement::pose};
  const Axes axes = build_figure(spec, {{"", &scenario, &result}}).panels[0];
  EXPECT_TRUE(layers_of<Quiver>(axes).empty());
  EXPECT_TRUE(layers_of<Path>(axes).empty());
  ASSERT_EQ(layers_of<Discs>(axes).size(), 1u);
  EXPECT_EQ(layers_of<Discs>(axes)[0]->radii, (std::vector<double>{0.2, 0.2}));
  ASSERT_EQ(layers_of<Lines>(axes).size(), 1u);  // the start pose glyph
  EXPECT_EQ(layers_of<Lines>(axes)[0]->polylines.size(), 1u);
}

TEST(BuildFigure, MarksEachKindOfCriticalPointWithItsOwnMarkAndLegendEntry) {
  const Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::path, FigureElement::critical_points};
  const Figure figure = build_figure(spec, {{"", &scenario, &result}});
  const std::vector<const Markers*> markers = layers_of<Markers>(figure.panels[0]);
  ASSERT_EQ(markers.size(), 2u);  // a minimum and a saddle; no maximum, so no layer for one
  const std::vector<CriticalPoint> points =
      find_critical_points(scenario.simulation.field, scenario.workspace);
  const std::array kinds{CriticalKind::minimum, CriticalKind::saddle};
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const MarkStyle& style = mark_style(critical_point_mark(kinds[i]));
    EXPECT_EQ(markers[i]->shape, style.shape);
    EXPECT_EQ(markers[i]->fill, style.fill);
    EXPECT_EQ(markers[i]->edge.color, style.edge);
    EXPECT_EQ(markers[i]->label, style.label);
    ASSERT_EQ(markers[i]->positions.size(), 1u);
    EXPECT_EQ(markers[i]->positions[0], points[i].position);
  }
  std::vector<std::string> labels;
  for (const LegendItem& item : legend_items(figure)) labels.push_back(item.label);
  EXPECT_NE(std::find(labels.begin(), labels.end(), "local minimum"), labels.end());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "saddle"), labels.end());
  EXPECT_EQ(std::find(labels.begin(), labels.end(), "local maximum"), labels.end());
}

TEST(BuildFigure, DrawsNoCriticalPointsUnlessShown) {
  const Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::path, FigureElement::field};
  EXPECT_TRUE(layers_of<Markers>(build_figure(spec, {{"", &scenario, &result}}).panels[0]).empty());
}

TEST(BuildFigure, OverlaysVariedRunsAndNamesWhatVaried) {
  std::vector<Scenario> scenarios;
  for (double beta : {1.0, 5.0, 20.0}) {
    SimulationInput input = testing::lab_unicycle_two_disc_obstacles();
    input.field.terms[1] = InverseRepulsion{beta};
    scenarios.push_back(lab_scenario(input));
  }
  std::vector<SimulationResult> results;
  for (const Scenario& s : scenarios) results.push_back(simulate(s.simulation));
  std::vector<FigureRun> runs;
  for (std::size_t i = 0; i < 3; ++i)
    runs.push_back({"β = " + std::to_string(i), &scenarios[i], &results[i]});
  FigureSpec spec;
  spec.show = {FigureElement::obstacles, FigureElement::path};
  const Figure overlay = build_figure(spec, runs);
  ASSERT_EQ(overlay.panels.size(), 1u);
  const auto paths = layers_of<Path>(overlay.panels[0]);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_NE(paths[0]->stroke.color, paths[2]->stroke.color);
  EXPECT_EQ(paths[1]->label, "β = 1");
  EXPECT_NE(overlay.subtitle.find("β ∈ {1, 5, 20}"), std::string::npos) << overlay.subtitle;
  EXPECT_NE(overlay.subtitle.find("α = 1"), std::string::npos);

  spec.layout = VariationLayout::panels;
  const Figure panels = build_figure(spec, runs);
  EXPECT_EQ(panels.panels.size(), 3u);
  EXPECT_EQ(panels.columns, 2);
  EXPECT_TRUE(panels.panel_letters);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(panels.panels[i].title,
              runs[i].label + ": " + std::string(outcome_label(results[i].outcome)));
  }
}

/// An overlay of `count` runs of β = 1, 2, ..., labelled as figure.vary labels them.
Figure varied_beta_overlay(int count) {
  std::vector<Scenario> scenarios;
  std::vector<double> betas;
  for (int k = 1; k <= count; ++k) {
    SimulationInput input = testing::lab_integrator_one_point_obstacle();
    input.field.terms[1] = InverseRepulsion{static_cast<double>(k)};
    input.settings.steps = 20;
    scenarios.push_back(lab_scenario(input));
    betas.push_back(k);
  }
  std::vector<SimulationResult> results;
  for (const Scenario& s : scenarios) results.push_back(simulate(s.simulation));
  std::vector<FigureRun> runs;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    runs.push_back({"β = " + std::to_string(i + 1), &scenarios[i], &results[i]});
  }
  FigureSpec spec;
  spec.show = {FigureElement::path};
  spec.varied_numbers = VariedNumbers{"β", betas};
  return build_figure(spec, runs);
}

std::size_t labelled_paths(const Axes& axes) {
  const auto paths = layers_of<Path>(axes);
  return static_cast<std::size_t>(std::count_if(
      paths.begin(), paths.end(), [](const Path* path) { return !path->label.empty(); }));
}

TEST(BuildFigure, ElevenVariedNumbersGetAColourBarNotElevenLegendEntries) {
  const Figure figure = varied_beta_overlay(11);
  const Axes& axes = figure.panels.front();
  ASSERT_TRUE(axes.colorbar);
  EXPECT_EQ(axes.colorbar->label, "β");
  EXPECT_EQ(axes.colorbar->min, 1.0);
  EXPECT_EQ(axes.colorbar->max, 11.0);
  EXPECT_EQ(labelled_paths(axes), 0u);
  const auto paths = layers_of<Path>(axes);
  ASSERT_EQ(paths.size(), 11u);
  EXPECT_EQ(paths.front()->stroke.color, color_at(ColorMap::viridis, 0.0));
  EXPECT_EQ(paths.back()->stroke.color, color_at(ColorMap::viridis, 1.0));
}

TEST(BuildFigure, EightVariedNumbersAreNamedInTheLegend) {
  const Figure figure = varied_beta_overlay(8);
  const Axes& axes = figure.panels.front();
  EXPECT_FALSE(axes.colorbar);
  EXPECT_EQ(labelled_paths(axes), 8u);
}

TEST(BuildFigure, ColoursThePathByTimeWithAColourBar) {
  const Scenario scenario = lab_scenario(testing::lab_unicycle_two_disc_obstacles());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::path};
  spec.path_coloring = PathColoring::time;
  const Axes axes = build_figure(spec, {{"", &scenario, &result}}).panels[0];
  const Path& path = *layers_of<Path>(axes)[0];
  ASSERT_EQ(path.values.size(), path.points.size());
  EXPECT_DOUBLE_EQ(path.values.back(), 2.99);
  ASSERT_TRUE(axes.colorbar.has_value());
  EXPECT_EQ(axes.colorbar->label, "t [s]");
}

TEST(BuildFigure, DrawsThePotentialAsAHeatMapWithContours) {
  const Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::potential, FigureElement::contours};
  const Axes axes = build_figure(spec, {{"", &scenario, &result}}).panels[0];
  ASSERT_EQ(layers_of<Heatmap>(axes).size(), 1u);
  const Heatmap& map = *layers_of<Heatmap>(axes)[0];
  EXPECT_EQ(map.values.size(), static_cast<std::size_t>(map.columns * map.rows));
  EXPECT_LT(map.scale.min, map.scale.max);
  ASSERT_EQ(layers_of<Lines>(axes).size(), 1u);
  EXPECT_GT(layers_of<Lines>(axes)[0]->polylines.size(), 100u);
  // The scale ends at the 97th percentile: the spike at the point obstacle lies beyond it.
  EXPECT_FALSE(axes.colorbar->clipped_low);
  EXPECT_TRUE(axes.colorbar->clipped_high);
  EXPECT_EQ(axes.colorbar->label.rfind("log₁₀ U (clipped above ", 0), 0u) << axes.colorbar->label;
}

TEST(BuildFigure, LeavesRoomForTheTriangleAtAClippedEndOfTheColourBar) {
  const Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::potential};
  const Figure figure = build_figure(spec, {{"", &scenario, &result}});
  const FigureLayout layout = layout_figure(figure, fake_measure);
  const AxesLayout& panel = layout.panels[0];
  ASSERT_TRUE(panel.colorbar.has_value());
  EXPECT_NEAR(panel.colorbar->y, panel.frame.y + panel.spacing.colorbar_triangle, 1e-9);
  EXPECT_NEAR(panel.colorbar->bottom(), panel.frame.bottom(), 1e-9);
}

TEST(BuildFigure, DrawsTheGoalToleranceToScaleAroundTheGoalsStar) {
  for (const double tolerance : {0.05, 0.5}) {
    Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
    scenario.simulation.settings.goal_tolerance = tolerance;
    const SimulationResult result = simulate(scenario.simulation);
    const Figure figure = build_figure(FigureSpec{}, {{"", &scenario, &result}});
    const Vec2 goal = scenario.simulation.field.environment.goal;
    const Lines* ring = nullptr;
    for (const Lines* lines : layers_of<Lines>(figure.panels[0])) {
      if (lines->label.rfind("goal tolerance", 0) == 0) ring = lines;
    }
    ASSERT_NE(ring, nullptr);
    EXPECT_EQ(ring->label,
              tolerance == 0.05 ? "goal tolerance (0.05 m)" : "goal tolerance (0.5 m)");
    const Markers& star = *layers_of<Markers>(figure.panels[0])[2];  // after start, before end
    EXPECT_EQ(star.label, "goal");
    EXPECT_EQ(star.shape, MarkerShape::star);
    EXPECT_EQ(star.positions, std::vector<Vec2>{goal});
    // On the page the ring's radius is the tolerance at the frame's scale, whatever its size.
    const AxesLayout panel = layout_figure(figure, fake_measure).panels[0];
    const Vec2 centre = panel.to_page(goal);
    for (const Vec2& point : ring->polylines.at(0)) {
      EXPECT_NEAR((panel.to_page(point) - centre).norm(),
                  tolerance * panel.frame.width / (panel.x_max - panel.x_min), 1e-9);
    }
  }
}

TEST(BuildFigure, CasesAPathOverAHeatMapInALightWiderStroke) {
  const Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::potential, FigureElement::path};
  const Figure on_heatmap = build_figure(spec, {{"", &scenario, &result}});
  const Path& cased = *layers_of<Path>(on_heatmap.panels[0])[0];
  ASSERT_TRUE(cased.casing.has_value());
  EXPECT_GT(cased.casing->width, cased.stroke.width + 2.0);
  const Color& light = cased.casing->color;
  EXPECT_GT(std::min({light.red, light.green, light.blue}), 0.9);
  spec.show = {FigureElement::field, FigureElement::path};
  const Figure on_white = build_figure(spec, {{"", &scenario, &result}});
  const Path& plain = *layers_of<Path>(on_white.panels[0])[0];
  EXPECT_FALSE(plain.casing.has_value());
}

TEST(ParameterLine, NamesTheModelWeightsAndStep) {
  EXPECT_EQ(parameter_line(lab_scenario(testing::lab_unicycle_two_disc_obstacles())),
            "unicycle (K₁ = 1, K₂ = 10) · α = 1 · β = 1 · dt = 0.01 s · 299 steps");
  EXPECT_EQ(parameter_line(lab_scenario(testing::lab_integrator_one_point_obstacle())),
            "single integrator · α = 1 · β = 1 · dt = 0.01 s · 299 steps");
}

/// Unsimulated runs of the scenarios: the parameter line needs no result.
std::vector<FigureRun> runs_of(const std::vector<Scenario>& scenarios) {
  std::vector<FigureRun> runs;
  for (const Scenario& scenario : scenarios) runs.push_back({"", &scenario, nullptr});
  return runs;
}

Scenario with_repulsion(PotentialTerm repulsion) {
  Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  scenario.simulation.field.terms[1] = std::move(repulsion);
  return scenario;
}

TEST(CommonParameterLine, ListsTheValuesOfTheNumberThatDiffersWithItsTermOnce) {
  const std::vector<Scenario> scenarios{with_repulsion(KhatibRepulsion{1, 2}),
                                        with_repulsion(KhatibRepulsion{5, 2}),
                                        with_repulsion(KhatibRepulsion{20, 2})};
  EXPECT_EQ(common_parameter_line(runs_of(scenarios)),
            "single integrator · α = 1 · η ∈ {1, 5, 20} (FIRAS, ρ₀ = 2 m) · dt = 0.01 s · 299 "
            "steps");
}

TEST(CommonParameterLine, ListsEachVersionOfAnItemTheRunsHaveInDifferentShapes) {
  const std::vector<Scenario> scenarios{with_repulsion(InverseRepulsion{20}),
                                        with_repulsion(KhatibRepulsion{20, 2})};
  EXPECT_EQ(common_parameter_line(runs_of(scenarios)),
            "single integrator · α = 1 · {β = 20 | η = 20 (FIRAS, ρ₀ = 2 m)} · dt = 0.01 s · 299 "
            "steps");
  std::vector<Scenario> integrators(2, lab_scenario(testing::lab_integrator_one_point_obstacle()));
  integrators[1].simulation.settings.integrator = Integrator::rk4;
  EXPECT_EQ(common_parameter_line(runs_of(integrators)),
            "single integrator · α = 1 · β = 1 · {none | RK4} · dt = 0.01 s · 299 steps");
}

TEST(CommonParameterLine, OfOneRunIsItsParameterLine) {
  Scenario scenario = lab_scenario(testing::lab_unicycle_two_disc_obstacles());
  scenario.simulation.field.terms.push_back(VortexTerm{2, 1.5});
  EXPECT_EQ(common_parameter_line(runs_of({scenario})), parameter_line(scenario));
}

}  // namespace
}  // namespace apfield
