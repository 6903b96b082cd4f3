#include "surface_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "apfield/core/critical_points.h"
#include "apfield/core/field_grid.h"
#include "apfield/figure/marks.h"
#include "apfield/figure/ticks.h"

namespace apfield::detail {
namespace {

double log_potential(const PotentialField& field, const Vec2& p, double cap) {
  const std::optional<FieldSample> at = sample(field, p);
  if (!at) return cap;  // inside an obstacle U is infinite: the clamp is all there is to draw
  return std::min(std::log10(std::max(at->value, 1e-6)), cap);
}

/// Labels an edge of the surface's rim with ticks, on its outer side as seen in the image.
class RimLabeller {
 public:
  RimLabeller(const Scene3d& scene, const PotentialField& field, int width, int height,
              double text_size)
      : scene_(scene), field_(field), width_(width), height_(height), text_size_(text_size) {
    const SurfaceMesh& s = scene.surface;
    centre_ = screen({(s.x_min + s.x_max) / 2, (s.y_min + s.y_max) / 2, (s.z_min + s.z_max) / 2});
  }

  /// Ticks along x at the y edge nearer the viewer, and along y at the nearer x edge.
  Texts labels() const {
    const SurfaceMesh& s = scene_.surface;
    Texts texts{.size = text_size_};
    const double y_edge = nearer(Vec2(s.x_min, s.y_min), Vec2(s.x_max, s.y_min),
                                 Vec2(s.x_min, s.y_max), Vec2(s.x_max, s.y_max))
                              ? s.y_min
                              : s.y_max;
    const double x_edge = nearer(Vec2(s.x_min, s.y_min), Vec2(s.x_min, s.y_max),
                                 Vec2(s.x_max, s.y_min), Vec2(s.x_max, s.y_max))
                              ? s.x_min
                              : s.x_max;
    label_edge(texts, Vec2(s.x_min, y_edge), Vec2(s.x_max, y_edge), s.x_min, s.x_max, "x [m]",
               [y_edge](double v) { return Vec2(v, y_edge); });
    label_edge(texts, Vec2(x_edge, s.y_min), Vec2(x_edge, s.y_max), s.y_min, s.y_max, "y [m]",
               [x_edge](double v) { return Vec2(x_edge, v); });
    return texts;
  }

 private:
  Eigen::Vector2d screen(const Vec3& p) const { return project(scene_, width_, height_, p); }
  Vec3 on_rim(const Vec2& p) const {
    return {p.x(), p.y(), log_potential(field_, p, scene_.surface.z_max)};
  }
  /// Whether edge a-b lies lower in the image (nearer an elevated viewer) than edge c-d.
  bool nearer(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) const {
    return screen(on_rim(a)).y() + screen(on_rim(b)).y() >
           screen(on_rim(c)).y() + screen(on_rim(d)).y();
  }

  template <class PointAt>
  void label_edge(Texts& texts, const Vec2& from, const Vec2& to, double min, double max,
                  const std::string& title, PointAt point_at) const {
    const Eigen::Vector2d a = screen(on_rim(from));
    const Eigen::Vector2d b = screen(on_rim(to));
    Eigen::Vector2d normal(-(b - a).y(), (b - a).x());
    normal.normalize();
    if (normal.dot((a + b) / 2 - centre_) < 0) normal = -normal;  // away from the surface
    const TextAnchor anchor = normal.x() > 0.35    ? TextAnchor::left
                              : normal.x() < -0.35 ? TextAnchor::right
                                                   : TextAnchor::center;
    const Ticks ticks = nice_ticks(min, max, 6);
    for (std::size_t i = 0; i < ticks.values.size(); ++i) {
      add(texts, screen(on_rim(point_at(ticks.values[i]))) + 12.0 * normal, ticks.labels[i],
          anchor);
    }
    add(texts, screen(on_rim(point_at((min + max) / 2))) + 30.0 * normal, title, anchor);
  }

  /// Adds a label at an image pixel (y down), in the picture axes' data coordinates (y up),
  /// unless it would crowd one already placed (the two axes meet at a corner).
  void add(Texts& texts, const Eigen::Vector2d& pixel, const std::string& text,
           TextAnchor anchor) const {
    const Vec2 position(pixel.x(), height_ - pixel.y());
    for (const Vec2& placed : texts.positions) {
      if ((placed - position).norm() < 16.0) return;
    }
    texts.positions.push_back(position);
    texts.texts.push_back(text);
    texts.anchors.push_back(anchor);
  }

  const Scene3d& scene_;
  const PotentialField& field_;
  int width_;
  int height_;
  double text_size_;  ///< pt
  Eigen::Vector2d centre_;
};

/// The glyph's size, pt, of each mark drawn over a 3D view.
double mark_size(Mark mark) {
  switch (mark) {
    case Mark::start:
      return 9.0;
    case Mark::goal:
      return 14.0;
    case Mark::end:
      return 8.0;
    case Mark::robot:
      return 10.0;
    case Mark::local_minimum:
      return 10.0;
    case Mark::saddle:
      return 10.0;
    case Mark::local_maximum:
      return 10.0;
  }
  return 10.0;
}

/// A mark's glyphs at picture pixels, faded to kHiddenOpacity when the surface hides them, `scale`
/// times the screen's size.
Markers mark_layer(Mark mark, bool hidden, double scale) {
  const MarkStyle& style = mark_style(mark);
  const double opacity = hidden ? kHiddenOpacity : 1.0;
  auto faded = [opacity](Color c) {
    c.alpha *= opacity;
    return c;
  };
  // The legend names each mark once, by its layer in front.
  return Markers{.shape = style.shape,
                 .size = mark_size(mark) * scale,
                 .fill = faded(style.fill),
                 .edge = {faded(style.edge), scale},
                 .label = hidden ? "" : std::string(style.label)};
}

/// The scene's markers as 2D marks over the picture, in the scene's order: every hidden one,
/// faded, under every one in front; one legend entry per kind of mark. Glyphs are `scale` times
/// the screen's size.
void add_marks(Axes& axes, const Scene3d& scene, const std::vector<MarkerView>& views, int height,
               double scale) {
  std::vector<Markers> hidden, in_front;
  std::vector<Mark> kinds;
  for (std::size_t k = 0; k < scene.markers.size(); ++k) {
    const Mark mark = scene.markers[k].mark;
    const auto at =
        static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), mark) - kinds.begin());
    if (at == kinds.size()) {
      kinds.push_back(mark);
      hidden.push_back(mark_layer(mark, true, scale));
      in_front.push_back(mark_layer(mark, false, scale));
    }
    // Picture pixels run down from the top; the axes' y runs up.
    const Vec2 position(views[k].pixel.x(), height - views[k].pixel.y());
    (views[k].hidden ? hidden : in_front)[at].positions.push_back(position);
  }
  for (Markers& layer : hidden) {
    if (!layer.positions.empty()) axes.layers.emplace_back(std::move(layer));
  }
  for (Markers& layer : in_front) axes.layers.emplace_back(std::move(layer));
}

}  // namespace

namespace {

/// The 3D view's width, px: about the size it is shown at, so that the figure scales it little.
int raster_width(const FigureSpec& spec) {
  const double page_width = figure_page(spec, PageShape::spread).width_px();
  return std::clamp(static_cast<int>(std::lround(page_width)), 200, kMaxImage3dSide);
}

/// How many times the screen's `size` the spec's style draws it.
double style_ratio(const FigureSpec& spec, double MarkSizes::*size) {
  return spec.look().marks.*size / figure_style(StyleName::screen).marks.*size;
}

}  // namespace

Scene3d surface_scene(const FigureSpec& spec, const FigureRun& run) {
  const Workspace& w = run.scenario->workspace;
  const PotentialField& field = run.scenario->simulation.field;
  const int n = spec.view.resolution;
  Scene3d scene;
  scene.camera = {spec.view.azimuth, spec.view.elevation, spec.view.perspective};
  SurfaceMesh& mesh = scene.surface;
  mesh = {.x_min = w.x_min,
          .x_max = w.x_max,
          .y_min = w.y_min,
          .y_max = w.y_max,
          .columns = n,
          .rows = n};
  // The cap clamps the obstacles' spikes (U is infinite at a point obstacle) and nothing else:
  // the highest log U at least a twentieth of the workspace from every obstacle's rim.
  const double margin = 0.05 * std::max(w.x_max - w.x_min, w.y_max - w.y_min);
  std::vector<double> log_values;  // +inf inside an obstacle, where U has no value
  log_values.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  double highest_clear = -1e300;
  double lowest = 1e300;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec2 p{w.x_min + (w.x_max - w.x_min) * i / (n - 1),
                   w.y_min + (w.y_max - w.y_min) * j / (n - 1)};
      const auto at = sample(field, p);
      if (!at) {
        log_values.push_back(std::numeric_limits<double>::infinity());
        continue;
      }
      const double value = std::log10(std::max(at->value, 1e-6));
      log_values.push_back(value);
      lowest = std::min(lowest, value);
      const bool clear =
          std::all_of(field.environment.obstacles.begin(), field.environment.obstacles.end(),
                      [&](const Disc& disc) { return clearance(disc, p) > margin; });
      if (clear) highest_clear = std::max(highest_clear, value);
    }
  }
  if (lowest > 1e299) lowest = 0.0;
  const double cap = spec.view.cap.value_or(highest_clear > lowest ? highest_clear : lowest + 1.0);
  mesh.z_min = std::min(lowest, cap - 1e-6);
  mesh.z_max = cap;
  for (double value : log_values) mesh.heights.push_back(std::min(value, cap));
  if (spec.shows(FigureElement::contours)) mesh.contour_levels = spec.contour_levels;

  const double lift = 0.015 * (mesh.z_max - mesh.z_min);
  auto on_surface = [&](const Vec2& p) {
    return Vec3(p.x(), p.y(), log_potential(field, p, cap) + lift);
  };
  const auto& states = run.result->trajectory.states;
  // The screen's widths and sizes in px, scaled to the style and to the view's pixels per inch.
  const FigurePage page = figure_page(spec, PageShape::spread);
  const double pixels =
      page.dpi / figure_style(StyleName::screen).dpi * raster_width(spec) / page.width_px();
  const double line = pixels * style_ratio(spec, &MarkSizes::path);
  if (spec.shows(FigureElement::path)) {
    Polyline3 path{.color = palette::kPathOnSurface, .width = 3.5 * line};
    for (const RobotState& state : states) path.points.push_back(on_surface(state.position));
    scene.lines.push_back(std::move(path));
  }
  if (spec.shows(FigureElement::obstacles)) {
    for (const Disc& disc : field.environment.obstacles) {
      Polyline3 rim{.color = palette::kObstacleRim, .width = 2.0 * line};
      const double radius = std::max(disc.radius, 0.004 * (w.x_max - w.x_min));
      for (int k = 0; k <= 48; ++k) {
        const double angle = 2 * std::numbers::pi * k / 48;
        rim.points.push_back({disc.center.x() + radius * std::cos(angle),
                              disc.center.y() + radius * std::sin(angle), cap + lift});
      }
      scene.lines.push_back(std::move(rim));
    }
  }
  // In drawing order: the end over the goal it often lies on, as in the 2D figures, and the
  // critical points over the end, since a stalled robot ends at a minimum.
  if (spec.shows(FigureElement::start)) {
    scene.markers.push_back({on_surface(run.scenario->simulation.start.position), Mark::start});
  }
  if (spec.shows(FigureElement::goal)) {
    scene.markers.push_back({on_surface(field.environment.goal), Mark::goal});
  }
  if (spec.shows(FigureElement::end)) {
    scene.markers.push_back({on_surface(states.back().position), Mark::end});
  }
  if (spec.shows(FigureElement::critical_points)) {
    for (const CriticalPoint& point : critical_points_of(run)) {
      scene.markers.push_back({on_surface(point.position), critical_point_mark(point.kind)});
    }
  }
  return scene;
}

Result<Figure, std::string> build_surface_figure(const FigureSpec& spec,
                                                 const std::vector<FigureRun>& runs) {
  const FigureRun& run = runs.front();
  const Scene3d scene = surface_scene(spec, run);
  // Rendered at about the size it is shown, in the projected scene's own aspect, so that the
  // figure scales it little and the surface fills it.
  const int width = raster_width(spec);
  const int height = fitted_height(scene, width);
  auto view = render_scene(scene, width, height);
  if (!view) return "the 3D view: " + view.error().message;
  SceneImage image = std::move(view).value();

  Figure figure;
  const FigurePage page = figure_page(spec, PageShape::spread);
  figure.width = page.width;
  figure.height = page.height;
  figure.typography = spec.look().typography;
  const MarkSizes& marks = spec.look().marks;
  const double line = style_ratio(spec, &MarkSizes::path);
  figure.title = spec.title.empty() ? run.scenario->title : spec.title;
  if (spec.parameters) {
    figure.subtitle = parameter_line(*run.scenario) + " · view " +
                      format_tick(spec.view.azimuth, 1) + "°, " +
                      format_tick(spec.view.elevation, 1) + "°";
  }
  figure.legend =
      spec.legend == LegendPlacement::automatic ? LegendPlacement::outside : spec.legend;
  Axes axes;
  axes.decorations = false;
  axes.x = {0, static_cast<double>(width), ""};
  axes.y = {0, static_cast<double>(height), ""};
  axes.layers.emplace_back(
      Picture{image.image.width, image.image.height, std::move(image.image.pixels)});
  axes.layers.emplace_back(
      RimLabeller(scene, run.scenario->simulation.field, width, height, marks.text).labels());
  axes.colorbar = ColorScale{ColorMap::viridis, scene.surface.z_min, scene.surface.z_max,
                             "log₁₀ U, clamped at " + format_tick(scene.surface.z_max, 2)};
  // The lines are drawn in the 3D image; this layer only names the path in the legend.
  if (spec.shows(FigureElement::path)) {
    axes.layers.emplace_back(
        Path{.stroke = {palette::kPathOnSurface, 2.5 * line}, .label = "trajectory"});
  }
  add_marks(axes, scene, image.markers, height, style_ratio(spec, &MarkSizes::start));
  if (spec.shows(FigureElement::obstacles)) {
    axes.layers.emplace_back(Lines{.stroke = {palette::kObstacleRim, 1.5 * line},
                                   .closed = true,
                                   .label = "obstacle rim (at the cap)"});
  }
  figure.panels.push_back(std::move(axes));
  return figure;
}

}  // namespace apfield::detail
