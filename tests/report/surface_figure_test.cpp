#include "surface_figure.h"

#include <cmath>

#include "render2d/png_pixels.h"
#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/figure/figure_layout.h"
#include "apfield/figure/marks.h"
#include "apfield/render2d/render2d.h"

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
  // As high as the projected surface needs at that width.
  EXPECT_EQ(picture->height, fitted_height(detail::surface_scene(spec, run.figure_run()), 600));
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

/// The figure's Markers layers that have a legend entry: the marks in front of the surface.
std::vector<const Markers*> named_marks(const Axes& axes) {
  std::vector<const Markers*> marks;
  for (const Layer& layer : axes.layers) {
    const auto* markers = std::get_if<Markers>(&layer);
    if (markers != nullptr && !markers->label.empty()) marks.push_back(markers);
  }
  return marks;
}

TEST(SurfaceFigure, DrawsStartGoalAndEndInTheirOwnShapes) {
  const SimulatedRun run = lab_unicycle();
  const auto figure = detail::build_surface_figure(surface_spec(), {run.figure_run()});
  ASSERT_TRUE(figure.ok()) << figure.error();
  const std::vector<const Markers*> marks = named_marks(figure.value().panels[0]);
  ASSERT_EQ(marks.size(), 3u);
  for (const Mark mark : {Mark::start, Mark::goal, Mark::end}) {
    const MarkStyle& style = mark_style(mark);
    const auto named = std::find_if(marks.begin(), marks.end(),
                                    [&](const Markers* m) { return m->label == style.label; });
    ASSERT_NE(named, marks.end()) << style.label;
    EXPECT_EQ((*named)->shape, style.shape) << style.label;
    EXPECT_EQ((*named)->fill, style.fill) << style.label;
  }
  EXPECT_NE(marks[0]->shape, marks[1]->shape);
  EXPECT_NE(marks[1]->shape, marks[2]->shape);
  EXPECT_NE(marks[0]->shape, marks[2]->shape);
}

/// The smallest box holding every pixel of the picture that is not its white background: its
/// width and height as fractions of the picture's.
Eigen::Vector2d drawn_fraction(const Picture& picture) {
  int left = picture.width, right = -1, top = picture.height, bottom = -1;
  for (int y = 0; y < picture.height; ++y) {
    for (int x = 0; x < picture.width; ++x) {
      const std::uint8_t* p =
          picture.rgba.data() + 4 * static_cast<std::size_t>(y * picture.width + x);
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
      left = std::min(left, x);
      right = std::max(right, x);
      top = std::min(top, y);
      bottom = std::max(bottom, y);
    }
  }
  return {static_cast<double>(right - left + 1) / picture.width,
          static_cast<double>(bottom - top + 1) / picture.height};
}

// The view is fitted to the projected surface: no quarter of the picture stays empty.
TEST(SurfaceFigure, FillsThePictureWithTheSurface) {
  const SimulatedRun run = lab_unicycle();
  FigureSpec spec = surface_spec();  // at the size of the figures of figures/
  spec.size = {Length{1200}, Length{900}};
  for (const auto& [azimuth, elevation] : {std::pair{-20.0, 38.0}, std::pair{125.0, 38.0}}) {
    spec.view.azimuth = azimuth;
    spec.view.elevation = elevation;
    const auto figure = detail::build_surface_figure(spec, {run.figure_run()});
    ASSERT_TRUE(figure.ok()) << figure.error();
    const Eigen::Vector2d drawn =
        drawn_fraction(std::get<Picture>(figure.value().panels[0].layers.front()));
    EXPECT_GE(drawn.x(), 0.9) << "azimuth " << azimuth;
    EXPECT_GE(drawn.y(), 0.9) << "azimuth " << azimuth;
  }
}

/// The surface figure's picture and marks alone, on a page of the picture's size, drawn at 72 dpi
/// (1 px a pt): where a mark lands on it can be found without the figure's text.
struct PictureOnly {
  Figure figure;
  AxesLayout layout;
};

PictureOnly picture_only(const Figure& surface_figure, bool with_marks) {
  Axes axes = surface_figure.panels[0];
  axes.colorbar.reset();
  std::erase_if(axes.layers, [&](const Layer& layer) {
    return std::holds_alternative<Texts>(layer) ||
           (!with_marks && std::holds_alternative<Markers>(layer));
  });
  Figure figure{.width = axes.x.max, .height = axes.y.max, .legend = LegendPlacement::none};
  figure.panels.push_back(std::move(axes));
  const FigureLayout layout =
      layout_figure(figure, [](const std::string&, double) { return TextSize{}; });
  return {figure, layout.panels[0]};
}

/// How much of the mark's fill the figure has at the mark's point over the surface alone: 0 none,
/// 1 the mark's colour, measured along the colour difference between the two.
double mark_strength(const Figure& surface_figure, const Vec2& at, const Color& fill) {
  const PictureOnly with = picture_only(surface_figure, true);
  const PictureOnly without = picture_only(surface_figure, false);
  const auto with_png = render_figure(with.figure, ImageFormat::png, 72.0);
  const auto without_png = render_figure(without.figure, ImageFormat::png, 72.0);
  EXPECT_TRUE(with_png.ok() && without_png.ok());
  const Vec2 page = with.layout.to_page(at);
  const testing::Rgb drawn = testing::decode_png(with_png.value()).at(page);
  const testing::Rgb surface = testing::decode_png(without_png.value()).at(page);
  const Eigen::Vector3d mark(255 * fill.red, 255 * fill.green, 255 * fill.blue);
  const Eigen::Vector3d under(surface[0], surface[1], surface[2]);
  const Eigen::Vector3d over(drawn[0], drawn[1], drawn[2]);
  return (over - under).dot(mark - under) / (mark - under).squaredNorm();
}

// Seen from the front (azimuth 0) at 45 degrees, the goal at (6, 6) lies behind the tower of the
// disc at (6, 4): its star is drawn at kHiddenOpacity, 30 %, so the pixel at its point holds at
// most 35 % of the star's colour over the tower's. The start, in front, is drawn whole.
TEST(SurfaceFigure, FadesTheGoalTheTowerHidesAndDrawsTheStartWhole) {
  const SimulatedRun run = lab_unicycle();
  FigureSpec spec = surface_spec();
  spec.view.azimuth = 0;
  spec.view.elevation = 45;
  const auto figure = detail::build_surface_figure(spec, {run.figure_run()});
  ASSERT_TRUE(figure.ok()) << figure.error();
  const Scene3d scene = detail::surface_scene(spec, run.figure_run());
  const auto& picture = std::get<Picture>(figure.value().panels[0].layers.front());
  auto at = [&](Mark mark) {
    const auto marker = std::find_if(scene.markers.begin(), scene.markers.end(),
                                     [&](const Marker3& m) { return m.mark == mark; });
    const Eigen::Vector2d pixel = project(scene, picture.width, picture.height, marker->position);
    return Vec2(pixel.x(), picture.height - pixel.y());
  };
  const double goal = mark_strength(figure.value(), at(Mark::goal), mark_style(Mark::goal).fill);
  EXPECT_LE(goal, 0.35);
  EXPECT_GE(goal, 0.2);  // faded, not gone
  EXPECT_GE(mark_strength(figure.value(), at(Mark::start), mark_style(Mark::start).fill), 0.9);
}

}  // namespace
}  // namespace apfield
