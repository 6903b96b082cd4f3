#include "surface_figure.h"

#include <cmath>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

struct SimulatedRun {
  Scenario scenario;
  SimulationResult result;
  FigureRun figure_run() const { return {"", &scenario, &result}; }
};

SimulatedRun lab_unicycle() {
  SimulatedRun run{{.title = "Two discs",
                    .workspace = {},
                    .simulation = testing::lab_unicycle_two_disc_obstacles()},
                   {}};
  run.result = simulate(run.scenario.simulation);
  return run;
}

FigureSpec surface_spec() {
  FigureSpec spec;
  spec.kind = FigureKind::surface;
  spec.show = {FigureElement::contours, FigureElement::obstacles, FigureElement::goal,
               FigureElement::start,    FigureElement::end,       FigureElement::path};
  spec.view.resolution = 60;
  return spec;
}

TEST(SurfaceScene, ClampsTheSpikesAndKeepsThePathAboveTheSurface) {
  const SimulatedRun run = lab_unicycle();
  const Scene3d scene = detail::surface_scene(surface_spec(), run.figure_run());
  const SurfaceMesh& mesh = scene.surface;
  ASSERT_EQ(mesh.heights.size(), 60u * 60u);
  for (double h : mesh.heights) {
    EXPECT_LE(h, mesh.z_max);
    EXPECT_GE(h, mesh.z_min);
  }
  // The highest ground away from the discs is the cap; only the discs reach it inside.
  EXPECT_NEAR(mesh.z_max, *std::max_element(mesh.heights.begin(), mesh.heights.end()), 1e-12);
  const PotentialField& field = run.scenario.simulation.field;
  ASSERT_GE(scene.lines.size(), 3u);  // the path and two rims
  const Polyline3& path = scene.lines.front();
  ASSERT_EQ(path.points.size(), run.result.trajectory.states.size());
  for (const Vec3& p : path.points) {
    const double ground = std::min(std::log10(sample(field, {p.x(), p.y()})->value), mesh.z_max);
    EXPECT_GT(p.z(), ground);
  }
  EXPECT_EQ(scene.markers.size(), 3u);  // start, end, goal
  EXPECT_EQ(mesh.contour_levels, 12);
}

TEST(SurfaceFigure, PlacesTheViewInAFigureWithColourBarAndLegend) {
  const SimulatedRun run = lab_unicycle();
  FigureSpec spec = surface_spec();
  spec.size = {Length{600}, Length{450}};
  const auto figure = detail::build_surface_figure(spec, {run.figure_run()});
  ASSERT_TRUE(figure.ok()) << figure.error();
  ASSERT_EQ(figure.value().panels.size(), 1u);
  const Axes& axes = figure.value().panels[0];
  EXPECT_FALSE(axes.decorations);
  const auto* picture = std::get_if<Picture>(&axes.layers.front());
  ASSERT_NE(picture, nullptr);
  EXPECT_EQ(picture->width, 600);
  EXPECT_EQ(picture->height, 400);
  // Tick labels and titles along two rim edges, inside the picture.
  const auto* labels = std::get_if<Texts>(&axes.layers[1]);
  ASSERT_NE(labels, nullptr);
  EXPECT_GE(labels->texts.size(), 10u);
  EXPECT_NE(std::find(labels->texts.begin(), labels->texts.end(), "x [m]"), labels->texts.end());
  EXPECT_NE(std::find(labels->texts.begin(), labels->texts.end(), "y [m]"), labels->texts.end());
  for (const Vec2& p : labels->positions) {
    EXPECT_GE(p.x(), 0.0);
    EXPECT_LE(p.x(), 600.0);
    EXPECT_GE(p.y(), 0.0);
    EXPECT_LE(p.y(), 400.0);
  }
  ASSERT_TRUE(axes.colorbar.has_value());
  EXPECT_NE(axes.colorbar->label.find("clamped at"), std::string::npos);
  EXPECT_EQ(figure.value().title, "Two discs");
}

}  // namespace
}  // namespace apfield
