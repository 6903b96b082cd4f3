#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "map_layers.h"
#include "occupancy_layers.h"

#include "apfield/core/critical_points.h"
#include "apfield/core/field_grid.h"
#include "apfield/core/number_format.h"
#include "apfield/figure/contours.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/figure/marks.h"

namespace apfield::detail {

// How build_figure draws each part of a workspace map, shared with the animations built from the
// same parts (animation_builder.cpp), so that an animation's last frame is the static figure.
constexpr int kHeatmapColumns = 240;

/// The casing under a path drawn over a heat map: near-white reads on every colour of viridis.
constexpr Color kPathCasing{1.0, 1.0, 1.0, 0.85};

/// A scale over the bulk of `values` (2nd to 98th percentile, or 0th to 97th for a potential whose
/// spikes at point obstacles would otherwise flatten everything else), flagged and labelled as
/// clipped at the ends that some values lie beyond.
inline ColorScale bulk_scale(const std::vector<double>& values, double low, double high,
                             ColorMap map, std::string label) {
  ColorScale scale{map, detail::percentile(values, low), detail::percentile(values, high),
                   std::move(label)};
  if (!(scale.max > scale.min)) scale.max = scale.min + 1.0;
  const auto [least, most] = std::minmax_element(values.begin(), values.end());
  scale.clipped_low = least != values.end() && *least < scale.min;
  scale.clipped_high = most != values.end() && *most > scale.max;
  scale.label = clipped_label(scale);
  return scale;
}

/// Whether every run has the first run's discs, polygons and map.
inline bool same_obstacles(const std::vector<FigureRun>& runs) {
  const Environment& first = runs.front().scenario->simulation.field.environment;
  return std::all_of(runs.begin(), runs.end(), [&first](const FigureRun& run) {
    const Environment& other = run.scenario->simulation.field.environment;
    const bool same_discs = std::equal(
        first.obstacles.begin(), first.obstacles.end(), other.obstacles.begin(),
        other.obstacles.end(),
        [](const Disc& a, const Disc& b) { return a.center == b.center && a.radius == b.radius; });
    const bool same_polygons = std::equal(
        first.polygons.begin(), first.polygons.end(), other.polygons.begin(), other.polygons.end(),
        [](const Polygon& a, const Polygon& b) { return a.vertices == b.vertices; });
    return same_discs && same_polygons && first.map == other.map;
  });
}

class FigureBuilder {
 public:
  FigureBuilder(const FigureSpec& spec, int columns) : spec_(spec), columns_(columns) {}

  /// The style's stroke widths and marker sizes.
  const MarkSizes& marks() const { return spec_.look().marks; }

  Axes base_axes(const Scenario& scenario) const {
    Axes axes;
    axes.x = {scenario.workspace.x_min, scenario.workspace.x_max, "x [m]"};
    axes.y = {scenario.workspace.y_min, scenario.workspace.y_max, "y [m]"};
    return axes;
  }

  /// Whether a heat map lies under the arrows and paths: they are then drawn to read over it.
  bool on_heatmap() const {
    return spec_.shows(FigureElement::potential) || spec_.shows(FigureElement::distance);
  }

  void add_background(Axes& axes, const Scenario& scenario) const {
    const bool heatmap = spec_.shows(FigureElement::potential);
    if (heatmap || spec_.shows(FigureElement::contours)) add_potential(axes, scenario, heatmap);
    if (spec_.shows(FigureElement::distance)) add_clearance(axes, scenario);
    if (spec_.shows(FigureElement::field)) add_field(axes, scenario, on_heatmap());
  }

  /// The map's cells, the discs, the polygons and the point obstacles, in that order.
  void add_obstacles(Axes& axes, const Scenario& scenario) const {
    if (!spec_.shows(FigureElement::obstacles)) return;
    const Environment& environment = scenario.simulation.field.environment;
    if (environment.map) axes.layers.emplace_back(occupancy_layer(*environment.map));
    Discs discs{.fill = palette::kObstacle, .edge = {palette::kObstacle, 0.0}, .label = "obstacle"};
    Markers points{.shape = MarkerShape::circle,
                   .size = marks().point_obstacle,
                   .fill = palette::kObstacle,
                   .edge = {{1, 1, 1}, marks().marker_edge},
                   .label = "point obstacle"};
    for (const Disc& disc : scenario.simulation.field.environment.obstacles) {
      if (disc.radius > 0) {
        discs.centers.push_back(disc.center);
        discs.radii.push_back(disc.radius);
      } else {
        points.positions.push_back(disc.center);
      }
    }
    // Filled and edged as the discs are, so that the legend's one "obstacle" names both.
    Lines polygons{.stroke = discs.edge, .closed = true, .fill = discs.fill, .label = discs.label};
    for (const Polygon& polygon : environment.polygons)
      polygons.polylines.push_back(polygon.vertices);
    if (!discs.centers.empty()) axes.layers.emplace_back(std::move(discs));
    if (!polygons.polylines.empty()) axes.layers.emplace_back(std::move(polygons));
    if (!points.positions.empty()) axes.layers.emplace_back(std::move(points));
  }

  /// Obstacles that differ between overlaid runs: an outline per run in the run's colour.
  void add_obstacle_outlines(Axes& axes, const Scenario& scenario, const Color& color) const {
    if (!spec_.shows(FigureElement::obstacles)) return;
    // Dashed and unfilled: the runs' discs overlap, and every path must stay visible through them.
    const auto [on, off] = marks().outline_dash;
    Lines outlines{.stroke = {color, marks().outline, {on, off}},
                   .closed = true,
                   .label = "obstacle (each run)"};
    const Environment& environment = scenario.simulation.field.environment;
    for (const Disc& disc : environment.obstacles) {
      outlines.polylines.push_back(circle_outline(disc.center, std::max(disc.radius, 0.03), 72));
    }
    for (const Polygon& polygon : environment.polygons)
      outlines.polylines.push_back(polygon.vertices);
    axes.layers.emplace_back(std::move(outlines));
  }

  /// The run's trajectory as build_figure draws it, with its scale when coloured by time or speed.
  Path path_layer(const FigureRun& run, const Color& color, const std::string& label) const {
    Path path{.stroke = {color, marks().path}, .label = label};
    if (on_heatmap()) path.casing = Stroke{kPathCasing, marks().path_casing};
    const auto& states = run.result->trajectory.states;
    for (const RobotState& state : states) path.points.push_back(state.position);
    if (spec_.path_coloring != PathColoring::uniform) {
      const bool by_time = spec_.path_coloring == PathColoring::time;
      const double dt = run.scenario->simulation.settings.dt;
      for (std::size_t k = 0; k < states.size(); ++k) {
        path.values.push_back(by_time ? static_cast<double>(k) * dt : speed_at(run, k));
      }
      const auto [low, high] = std::minmax_element(path.values.begin(), path.values.end());
      path.scale = ColorScale{ColorMap::viridis, *low, *high > *low ? *high : *low + 1,
                              by_time ? "t [s]" : "speed [m/s]"};
    }
    return path;
  }

  void add_path(Axes& axes, const FigureRun& run, const Color& color, const std::string& label,
                bool colorbar) const {
    if (!spec_.shows(FigureElement::path)) return;
    Path path = path_layer(run, color, label);
    if (colorbar && path.scale) axes.colorbar = path.scale;
    axes.layers.emplace_back(std::move(path));
  }

  /// The band the robot's disc sweeps along the run's path, under the path's line.
  void add_footprint(Axes& axes, const FigureRun& run) const {
    const double radius = run.scenario->simulation.field.environment.robot_radius;
    if (!spec_.shows(FigureElement::footprint) || !(radius > 0)) return;
    Band band{.width = 2 * radius,
              .color = on_heatmap() ? palette::kFootprintOnHeatmap : palette::kFootprint,
              .label = "footprint"};
    for (const RobotState& state : run.result->trajectory.states)
      band.points.push_back(state.position);
    axes.layers.emplace_back(std::move(band));
  }

  /// The robot's disc to scale where the run starts and where it ends, under their marks, when
  /// the robot has a size.
  void add_robot_bodies(Axes& axes, const FigureRun& run) const {
    const double radius = run.scenario->simulation.field.environment.robot_radius;
    if (!(radius > 0)) return;
    Discs bodies{.fill = palette::kRobotBodyFill,
                 .edge = {palette::kRobotBodyEdge, marks().pose_edge},
                 .label = "robot, r = " + readable(radius) + " m"};
    const auto& states = run.result->trajectory.states;
    if (spec_.shows(FigureElement::start)) bodies.centers.push_back(states.front().position);
    if (spec_.shows(FigureElement::end)) bodies.centers.push_back(states.back().position);
    bodies.radii.assign(bodies.centers.size(), radius);
    if (!bodies.centers.empty()) axes.layers.emplace_back(std::move(bodies));
  }

  void add_start(Axes& axes, const Scenario& scenario) const {
    if (!spec_.shows(FigureElement::start)) return;
    axes.layers.emplace_back(
        mark_layer(Mark::start, scenario.simulation.start.position, marks().start));
  }

  /// The goal's star, drawn over the paths and under the ends: an end on the goal covers its
  /// middle, and its points still show.
  void add_goal(Axes& axes, const Scenario& scenario) const {
    if (!spec_.shows(FigureElement::goal)) return;
    axes.layers.emplace_back(
        mark_layer(Mark::goal, scenario.simulation.field.environment.goal, marks().goal));
  }

  /// Drawn after everything else: the goal's tolerance to scale, a ring of radius goal_tolerance
  /// about the goal, so that every end shows whether it lies inside, as a run reported reached
  /// does.
  void add_goal_tolerance(Axes& axes, const Scenario& scenario) const {
    if (!spec_.shows(FigureElement::goal)) return;
    const double tolerance = scenario.simulation.settings.goal_tolerance;
    Lines ring{.stroke = {mark_style(Mark::goal).fill, marks().goal_tolerance},
               .closed = true,
               .label = "goal tolerance (" + readable(tolerance) + " m)"};
    ring.polylines.push_back(
        circle_outline(scenario.simulation.field.environment.goal, tolerance, 96));
    axes.layers.emplace_back(std::move(ring));
  }

  /// The minima, saddles and maxima of U, one layer per kind present, each with its mark and
  /// legend entry. Drawn over the end marker: a robot that stalls does so at a minimum, and the
  /// minimum is what explains it.
  void add_critical_points(Axes& axes, const FigureRun& run) const {
    if (!spec_.shows(FigureElement::critical_points)) return;
    const std::vector<CriticalPoint> points = critical_points_of(run);
    for (CriticalKind kind : {CriticalKind::minimum, CriticalKind::saddle, CriticalKind::maximum}) {
      const MarkStyle& style = mark_style(critical_point_mark(kind));
      Markers markers{.shape = style.shape,
                      .size = marks().critical_point,
                      .fill = style.fill,
                      .edge = {style.edge, marks().marker_edge},
                      .label = std::string(style.label)};
      for (const CriticalPoint& point : points) {
        if (point.kind == kind) markers.positions.push_back(point.position);
      }
      if (!markers.positions.empty()) axes.layers.emplace_back(std::move(markers));
    }
  }

  /// Where the run ended: the end mark, in `fill` (the end's own colour, or an overlaid run's).
  void add_end(Axes& axes, const FigureRun& run, const Color& fill) const {
    if (!spec_.shows(FigureElement::end)) return;
    Markers end = mark_layer(Mark::end, run.result->trajectory.states.back().position, marks().end);
    end.fill = fill;
    axes.layers.emplace_back(std::move(end));
  }

  /// A closed polygon of `corners` points on the circle about `center`, m.
  static std::vector<Vec2> circle_outline(const Vec2& center, double radius, int corners) {
    std::vector<Vec2> outline;
    for (int k = 0; k < corners; ++k) {
      const double angle = 2 * std::numbers::pi * k / corners;
      outline.push_back(center + radius * Vec2(std::cos(angle), std::sin(angle)));
    }
    return outline;
  }

  void add_poses(Axes& axes, const FigureRun& run) const { add_pose_glyphs(axes, run, true); }

  /// The pose at the start only, as add_poses draws it: what an animation keeps in view.
  void add_start_pose(Axes& axes, const FigureRun& run) const { add_pose_glyphs(axes, run, false); }

  /// The pose glyph's size, m: 5.5 % of the workspace in a panel 576 pt (8 in) wide, the lab's
  /// figure, and the same size on the page in narrower or wider panels, scaled as the style
  /// scales its markers.
  double pose_size(const Scenario& scenario) const {
    const Workspace& w = scenario.workspace;
    const double panel_width =
        figure_page(spec_, columns_ > 1 ? PageShape::spread : PageShape::square).width / columns_;
    const double marker_scale = marks().start / figure_style(StyleName::screen).marks.start;
    return 0.055 * std::min(w.x_max - w.x_min, w.y_max - w.y_min) * 576.0 / panel_width *
           marker_scale;
  }

  /// The lab's draw_robot: an outline pointing along the heading, nose ahead of the axle.
  static std::vector<Vec2> pose_outline(const RobotState& state, double size) {
    const std::array<Vec2, 5> body{Vec2{0.65, 0.0}, Vec2{0.15, 0.38}, Vec2{-0.45, 0.38},
                                   Vec2{-0.45, -0.38}, Vec2{0.15, -0.38}};
    const double c = std::cos(state.heading);
    const double s = std::sin(state.heading);
    std::vector<Vec2> outline;
    for (const Vec2& corner : body) {
      outline.push_back(state.position + size * Vec2(c * corner.x() - s * corner.y(),
                                                     s * corner.x() + c * corner.y()));
    }
    return outline;
  }

 private:
  /// One mark at `position`, as the table of marks draws it, `size` pt across.
  Markers mark_layer(Mark mark, const Vec2& position, double size) const {
    const MarkStyle& style = mark_style(mark);
    return Markers{.positions = {position},
                   .shape = style.shape,
                   .size = size,
                   .fill = style.fill,
                   .edge = {style.edge, marks().marker_edge},
                   .label = std::string(style.label)};
  }

  void add_pose_glyphs(Axes& axes, const FigureRun& run, bool end) const {
    if (!spec_.shows(FigureElement::pose) ||
        !std::holds_alternative<UnicycleRobot>(run.scenario->simulation.robot)) {
      return;
    }
    const double size = pose_size(*run.scenario);
    Lines glyphs{.stroke = {palette::kPoseEdge, marks().pose_edge},
                 .closed = true,
                 .fill = palette::kPoseFill,
                 .label = "robot pose",
                 .legend_outline = OutlineKind::pose};
    const auto& states = run.result->trajectory.states;
    if (spec_.shows(FigureElement::start)) {
      glyphs.polylines.push_back(pose_outline(states.front(), size));
      glyphs.pivots.push_back(states.front().position);
    }
    if (end && spec_.shows(FigureElement::end)) {
      glyphs.polylines.push_back(pose_outline(states.back(), size));
      glyphs.pivots.push_back(states.back().position);
    }
    if (!glyphs.polylines.empty()) axes.layers.emplace_back(std::move(glyphs));
  }

  static double speed_at(const FigureRun& run, std::size_t k) {
    const auto& states = run.result->trajectory.states;
    if (std::holds_alternative<UnicycleRobot>(run.scenario->simulation.robot)) {
      return std::abs(states[k].speed);
    }
    const auto& controls = run.result->trajectory.controls;
    if (controls.empty()) return 0.0;
    return controls[std::min(k, controls.size() - 1)].norm();
  }

  void add_field(Axes& axes, const Scenario& scenario, bool on_heatmap) const {
    const double spacing = field_spacing(spec_, scenario.workspace, columns_);
    // Arrows at cell centres: on the lab's grid the arrows along the frame are cut in half.
    const Workspace& w = scenario.workspace;
    const int columns = std::max(1, static_cast<int>(std::lround((w.x_max - w.x_min) / spacing)));
    const FieldGrid grid = sample_field_cells(scenario.simulation.field, w, columns);
    Quiver quiver{.length = 0.78 * grid.spacing,
                  .color = on_heatmap ? palette::kArrowOnHeatmap : palette::kArrow,
                  .label = "−∇U (direction)"};
    for (int j = 0; j < grid.rows; ++j) {
      for (int i = 0; i < grid.columns; ++i) {
        const auto& sample = grid.at(i, j);
        // Arrows only in free space: not where the field is undefined, nor in a map's occupied
        // or unknown cells, even where unknown cells count as free.
        if (!sample || !in_free_cell(scenario.simulation.field.environment, grid.point(i, j))) {
          continue;
        }
        // An arrow under the goal's ring would only clutter it.
        const Vec2 goal = scenario.simulation.field.environment.goal;
        if (spec_.shows(FigureElement::goal) && (grid.point(i, j) - goal).norm() < 0.4 * spacing) {
          continue;
        }
        const double magnitude = sample->gradient.norm();
        if (!(magnitude > 0) || !std::isfinite(magnitude)) continue;
        quiver.positions.push_back(grid.point(i, j));
        quiver.directions.push_back(-sample->gradient / magnitude);
        quiver.values.push_back(std::log10(magnitude));
      }
    }
    if (spec_.field_coloring == FieldColoring::magnitude) {
      quiver.scale = bulk_scale(quiver.values, 0.02, 0.98, ColorMap::viridis, "log₁₀ |∇U|");
      axes.colorbar = quiver.scale;
    } else {
      quiver.values.clear();
    }
    axes.layers.emplace_back(std::move(quiver));
  }

  /// The clearance as a heat map at the map's resolution (else the potential's cells), with its
  /// contours and colour bar.
  void add_clearance(Axes& axes, const Scenario& scenario) const {
    Heatmap clearance = clearance_heatmap(scenario.simulation.field.environment, scenario.workspace,
                                          kHeatmapColumns);
    Lines contours = clearance_contours(clearance, {Color{1, 1, 1, 0.7}, marks().contour});
    axes.colorbar = clearance.scale;
    axes.layers.emplace_back(std::move(clearance));
    if (!contours.polylines.empty()) axes.layers.emplace_back(std::move(contours));
  }

  void add_potential(Axes& axes, const Scenario& scenario, bool heatmap) const {
    const FieldGrid cells =
        sample_field_cells(scenario.simulation.field, scenario.workspace, kHeatmapColumns);
    ScalarGrid log_potential{cells.origin, cells.spacing, cells.columns, cells.rows, {}};
    std::vector<double> finite;
    for (const auto& sample : cells.samples) {
      const double value = sample ? std::log10(std::max(sample->value, 1e-6)) : std::nan("");
      log_potential.values.push_back(value);
      if (std::isfinite(value)) finite.push_back(value);
    }
    const ColorScale scale = bulk_scale(finite, 0.0, 0.97, ColorMap::viridis, "log₁₀ U");
    if (heatmap) {
      axes.layers.emplace_back(Heatmap{cells.origin, cells.spacing, cells.columns, cells.rows,
                                       log_potential.values, scale});
      axes.colorbar = scale;
    }
    if (spec_.shows(FigureElement::contours) && spec_.contour_levels > 0) {
      Lines contours{.stroke = {heatmap ? Color{1, 1, 1, 0.55} : Color{0.35, 0.35, 0.35, 0.8},
                                marks().contour}};
      for (int k = 1; k <= spec_.contour_levels; ++k) {
        const double level = scale.min + (scale.max - scale.min) * k / (spec_.contour_levels + 1.0);
        for (auto& segment : contour_segments(log_potential, level)) {
          contours.polylines.push_back(std::move(segment));
        }
      }
      axes.layers.emplace_back(std::move(contours));
    }
  }

  const FigureSpec& spec_;
  int columns_ = 1;
};

/// The panel grid's columns for `runs` runs: 1 unless the spec lays them out in panels.
int panel_columns(const FigureSpec& spec, std::size_t runs);

}  // namespace apfield::detail
