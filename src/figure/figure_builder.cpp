#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>

#include "map_layers.h"

#include "apfield/contours.h"
#include "apfield/field_grid.h"
#include "apfield/figure_spec.h"

namespace apfield {
namespace {

const Color kArrow{0.50, 0.58, 0.70};
const Color kArrowOnHeatmap{1.0, 1.0, 1.0, 0.75};
const Color kObstacle{0.16, 0.16, 0.16};
const Color kGoal{0.17, 0.63, 0.17};
const Color kStart{0.84, 0.15, 0.16};
const Color kEnd{1.0, 0.50, 0.05};
const Color kPath{0.04, 0.24, 0.55};

constexpr int kHeatmapColumns = 240;

std::string number(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

/// A scale over the bulk of `values` (2nd to 98th percentile, or 0th to 97th for a potential whose
/// spikes at point obstacles would otherwise flatten everything else).
ColorScale bulk_scale(const std::vector<double>& values, double low, double high, ColorMap map,
                      std::string label) {
  ColorScale scale{map, detail::percentile(values, low), detail::percentile(values, high),
                   std::move(label)};
  if (!(scale.max > scale.min)) scale.max = scale.min + 1.0;
  return scale;
}

bool same_obstacles(const std::vector<FigureRun>& runs) {
  const auto& first = runs.front().scenario->simulation.field.environment.obstacles;
  return std::all_of(runs.begin(), runs.end(), [&first](const FigureRun& run) {
    const auto& other = run.scenario->simulation.field.environment.obstacles;
    return std::equal(
        first.begin(), first.end(), other.begin(), other.end(),
        [](const Disc& a, const Disc& b) { return a.center == b.center && a.radius == b.radius; });
  });
}

class FigureBuilder {
 public:
  FigureBuilder(const FigureSpec& spec, int columns) : spec_(spec), columns_(columns) {}

  Axes base_axes(const Scenario& scenario) const {
    Axes axes;
    axes.x = {scenario.workspace.x_min, scenario.workspace.x_max, "x [m]"};
    axes.y = {scenario.workspace.y_min, scenario.workspace.y_max, "y [m]"};
    return axes;
  }

  void add_background(Axes& axes, const Scenario& scenario) const {
    const bool heatmap = spec_.shows(FigureElement::potential);
    if (heatmap || spec_.shows(FigureElement::contours)) add_potential(axes, scenario, heatmap);
    if (spec_.shows(FigureElement::field)) add_field(axes, scenario, heatmap);
  }

  void add_obstacles(Axes& axes, const Scenario& scenario) const {
    if (!spec_.shows(FigureElement::obstacles)) return;
    Discs discs{.fill = kObstacle, .edge = {kObstacle, 0.0}, .label = "obstacle"};
    Markers points{.shape = MarkerShape::circle,
                   .size = 8.0,
                   .fill = kObstacle,
                   .edge = {{1, 1, 1}, 0.8},
                   .label = "point obstacle"};
    for (const Disc& disc : scenario.simulation.field.environment.obstacles) {
      if (disc.radius > 0) {
        discs.centers.push_back(disc.center);
        discs.radii.push_back(disc.radius);
      } else {
        points.positions.push_back(disc.center);
      }
    }
    if (!discs.centers.empty()) axes.layers.emplace_back(std::move(discs));
    if (!points.positions.empty()) axes.layers.emplace_back(std::move(points));
  }

  /// Obstacles that differ between overlaid runs: an outline per run in the run's colour.
  void add_obstacle_outlines(Axes& axes, const Scenario& scenario, const Color& color) const {
    if (!spec_.shows(FigureElement::obstacles)) return;
    // Dashed and unfilled: the runs' discs overlap, and every path must stay visible through them.
    Lines outlines{
        .stroke = {color, 1.4, {4.0, 2.5}}, .closed = true, .label = "obstacle (each run)"};
    for (const Disc& disc : scenario.simulation.field.environment.obstacles) {
      std::vector<Vec2> circle;
      const double radius = std::max(disc.radius, 0.03);
      for (int k = 0; k < 72; ++k) {
        const double angle = 2 * std::numbers::pi * k / 72;
        circle.push_back(disc.center + radius * Vec2(std::cos(angle), std::sin(angle)));
      }
      outlines.polylines.push_back(std::move(circle));
    }
    axes.layers.emplace_back(std::move(outlines));
  }

  void add_path(Axes& axes, const FigureRun& run, const Color& color, const std::string& label,
                bool colorbar) const {
    if (!spec_.shows(FigureElement::path)) return;
    Path path{.stroke = {color, 2.0}, .label = label};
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
      if (colorbar) axes.colorbar = path.scale;
    }
    axes.layers.emplace_back(std::move(path));
  }

  void add_start(Axes& axes, const Scenario& scenario) const {
    if (!spec_.shows(FigureElement::start)) return;
    axes.layers.emplace_back(Markers{.positions = {scenario.simulation.start.position},
                                     .shape = MarkerShape::circle,
                                     .size = 9.0,
                                     .fill = kStart,
                                     .edge = {{0.45, 0.05, 0.05}, 0.8},
                                     .label = "start"});
  }

  /// Drawn after everything else: a ring with a translucent fill, so that an end position or a
  /// pose on the goal shows through it and the goal itself is never hidden.
  void add_goal(Axes& axes, const Scenario& scenario) const {
    if (!spec_.shows(FigureElement::goal)) return;
    axes.layers.emplace_back(Markers{.positions = {scenario.simulation.field.environment.goal},
                                     .shape = MarkerShape::circle,
                                     .size = 16.0,
                                     .fill = {kGoal.red, kGoal.green, kGoal.blue, 0.2},
                                     .edge = {kGoal, 2.4},
                                     .label = "goal"});
  }

  void add_end(Axes& axes, const FigureRun& run, const Color& fill) const {
    if (!spec_.shows(FigureElement::end)) return;
    axes.layers.emplace_back(Markers{.positions = {run.result->trajectory.states.back().position},
                                     .shape = MarkerShape::square,
                                     .size = 7.0,
                                     .fill = fill,
                                     .edge = {{0.2, 0.1, 0.0}, 0.8},
                                     .label = "end"});
  }

  void add_poses(Axes& axes, const FigureRun& run) const {
    if (!spec_.shows(FigureElement::pose) ||
        !std::holds_alternative<UnicycleRobot>(run.scenario->simulation.robot)) {
      return;
    }
    const Workspace& w = run.scenario->workspace;
    const double size = 0.055 * std::min(w.x_max - w.x_min, w.y_max - w.y_min) * columns_;
    Lines glyphs{.stroke = {{0.05, 0.05, 0.05}, 1.1},
                 .closed = true,
                 .fill = {1, 1, 1, 0.85},
                 .label = "robot pose",
                 .legend_outline = OutlineKind::pose};
    const auto& states = run.result->trajectory.states;
    if (spec_.shows(FigureElement::start))
      glyphs.polylines.push_back(pose_outline(states.front(), size));
    if (spec_.shows(FigureElement::end))
      glyphs.polylines.push_back(pose_outline(states.back(), size));
    if (!glyphs.polylines.empty()) axes.layers.emplace_back(std::move(glyphs));
  }

 private:
  static double speed_at(const FigureRun& run, std::size_t k) {
    const auto& states = run.result->trajectory.states;
    if (std::holds_alternative<UnicycleRobot>(run.scenario->simulation.robot)) {
      return std::abs(states[k].speed);
    }
    const auto& controls = run.result->trajectory.controls;
    if (controls.empty()) return 0.0;
    return controls[std::min(k, controls.size() - 1)].norm();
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

  void add_field(Axes& axes, const Scenario& scenario, bool on_heatmap) const {
    const double spacing = field_spacing(spec_, scenario.workspace, columns_);
    // Arrows at cell centres: on the lab's grid the arrows along the frame are cut in half.
    const Workspace& w = scenario.workspace;
    const int columns = std::max(1, static_cast<int>(std::lround((w.x_max - w.x_min) / spacing)));
    const FieldGrid grid = sample_field_cells(scenario.simulation.field, w, columns);
    Quiver quiver{.length = 0.78 * grid.spacing,
                  .color = on_heatmap ? kArrowOnHeatmap : kArrow,
                  .label = "−∇U (direction)"};
    for (int j = 0; j < grid.rows; ++j) {
      for (int i = 0; i < grid.columns; ++i) {
        const auto& sample = grid.at(i, j);
        if (!sample) continue;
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
      Lines contours{
          .stroke = {heatmap ? Color{1, 1, 1, 0.55} : Color{0.35, 0.35, 0.35, 0.8}, 0.6}};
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

/// The outcome as a panel title says it.
std::string outcome_words(Outcome outcome) {
  switch (outcome) {
    case Outcome::reached:
      return "reached";
    case Outcome::stalled:
      return "stalled";
    case Outcome::oscillating:
      return "oscillating";
    case Outcome::max_steps:
      return "not reached";
    case Outcome::collided:
      return "collided";
    case Outcome::diverged:
      return "diverged";
  }
  return "";
}

Color run_color(std::size_t index, std::size_t count) {
  if (count <= 1) return kPath;
  return color_at(ColorMap::viridis,
                  0.82 * static_cast<double>(index) / static_cast<double>(count - 1));
}

Axes single_run_axes(const FigureBuilder& builder, const FigureRun& run) {
  Axes axes = builder.base_axes(*run.scenario);
  builder.add_background(axes, *run.scenario);
  builder.add_obstacles(axes, *run.scenario);
  builder.add_path(axes, run, kPath, "trajectory", true);
  builder.add_poses(axes, run);
  builder.add_start(axes, *run.scenario);
  builder.add_end(axes, run, kEnd);
  builder.add_goal(axes, *run.scenario);
  return axes;
}

Axes overlay_axes(const FigureBuilder& builder, const std::vector<FigureRun>& runs) {
  const Scenario& first = *runs.front().scenario;
  Axes axes = builder.base_axes(first);
  builder.add_background(axes, first);
  const bool shared_obstacles = same_obstacles(runs);
  if (shared_obstacles) builder.add_obstacles(axes, first);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Color color = run_color(i, runs.size());
    if (!shared_obstacles) builder.add_obstacle_outlines(axes, *runs[i].scenario, color);
    builder.add_path(axes, runs[i], color, runs[i].label, i == 0);
  }
  builder.add_start(axes, first);
  // Each run's end in its own colour, so that a reader can tell which path ended where.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    builder.add_end(axes, runs[i], run_color(i, runs.size()));
  }
  builder.add_goal(axes, first);
  return axes;
}

}  // namespace

namespace detail {

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

Axes workspace_axes(const FigureSpec& spec, const Scenario& scenario) {
  return FigureBuilder(spec, 1).base_axes(scenario);
}

void add_obstacle_layers(const FigureSpec& spec, Axes& axes, const Scenario& scenario) {
  FigureBuilder(spec, 1).add_obstacles(axes, scenario);
}

void add_goal_layer(const FigureSpec& spec, Axes& axes, const Scenario& scenario) {
  FigureBuilder(spec, 1).add_goal(axes, scenario);
}

Axes trajectories_axes(const FigureSpec& spec, const std::vector<FigureRun>& runs) {
  const FigureBuilder builder(spec, 1);
  return runs.size() == 1 ? single_run_axes(builder, runs.front()) : overlay_axes(builder, runs);
}

Color series_color(std::size_t index, std::size_t count) { return run_color(index, count); }

}  // namespace detail

bool FigureSpec::shows(FigureElement element) const {
  return std::find(show.begin(), show.end(), element) != show.end();
}

std::string parameter_line(const Scenario& scenario) {
  const SimulationInput& input = scenario.simulation;
  std::string line;
  if (const auto* unicycle = std::get_if<UnicycleRobot>(&input.robot)) {
    line = "unicycle (K₁ = " + number(unicycle->speed_gain) +
           ", K₂ = " + number(unicycle->heading_gain);
    if (unicycle->controller == UnicycleController::saturated) line += ", saturated";
    if (unicycle->controller == UnicycleController::offset_point) {
      line += ", offset point ℓ = " + number(unicycle->offset) + " m";
    }
    line += ")";
  } else {
    line = "single integrator";
  }
  for (const PotentialTerm& term : input.field.terms) {
    if (const auto* q = std::get_if<QuadraticAttraction>(&term))
      line += " · α = " + number(q->weight);
    if (const auto* c = std::get_if<ConicAttraction>(&term)) {
      line += " · α = " + number(c->weight) + " (conic)";
    }
    if (const auto* r = std::get_if<InverseRepulsion>(&term)) line += " · β = " + number(r->weight);
    if (const auto* h = std::get_if<HybridAttraction>(&term)) {
      line += " · ζ = " + number(h->weight) + " (hybrid, d* = " + number(h->threshold) + " m)";
    }
    if (const auto* f = std::get_if<KhatibRepulsion>(&term)) {
      line += " · η = " + number(f->weight) + " (FIRAS, ρ₀ = " + number(f->influence) + " m)";
    }
    if (const auto* g = std::get_if<GeCuiRepulsion>(&term)) {
      line += " · η = " + number(g->weight) + " (Ge–Cui, ρ₀ = " + number(g->influence) +
              " m, n = " + number(g->exponent) + ")";
    }
    if (const auto* v = std::get_if<VortexTerm>(&term)) {
      line += " · vortex η = " + number(v->weight) + " (ρ₀ = " + number(v->influence) + " m)";
    }
    if (const auto* nf = std::get_if<NavigationFunction>(&term)) {
      line += " · navigation function (k = " + number(nf->k) + ")";
    }
  }
  if (input.settings.integrator == Integrator::rk4) line += " · RK4";
  return line + " · dt = " + number(input.settings.dt) + " s · " +
         std::to_string(input.settings.steps) + " steps";
}

double field_spacing(const FigureSpec& spec, const Workspace& workspace, int columns) {
  if (spec.field_spacing) return *spec.field_spacing;
  return std::max(workspace.x_max - workspace.x_min, workspace.y_max - workspace.y_min) / 40.0 *
         std::max(columns, 1);
}

std::string common_parameter_line(const std::vector<FigureRun>& runs) {
  auto items = [](const std::string& line) {
    std::vector<std::string> parts;
    const std::string separator = " · ";
    std::size_t start = 0;
    while (true) {
      const std::size_t end = line.find(separator, start);
      parts.push_back(line.substr(start, end - start));
      if (end == std::string::npos) return parts;
      start = end + separator.size();
    }
  };
  std::vector<std::vector<std::string>> lines;
  for (const FigureRun& run : runs) lines.push_back(items(parameter_line(*run.scenario)));
  std::string line;
  for (std::size_t i = 0; i < lines.front().size(); ++i) {
    std::string item = lines.front()[i];
    const std::size_t equals = item.find(" = ");
    const bool differs = std::any_of(lines.begin(), lines.end(), [&](const auto& other) {
      return i >= other.size() || other[i] != lines.front()[i];
    });
    if (differs && equals != std::string::npos) {
      // "β = 1" in one run, "β = 5" in another: "β ∈ {1, 5}".
      std::vector<std::string> values;
      for (const auto& other : lines) {
        const std::string value = i < other.size() ? other[i].substr(equals + 3) : "?";
        if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
      }
      item = item.substr(0, equals) + " ∈ {";
      for (std::size_t v = 0; v < values.size(); ++v) item += (v ? ", " : "") + values[v];
      item += "}";
    }
    line += (line.empty() ? "" : " · ") + item;
  }
  return line;
}

Figure build_figure(const FigureSpec& spec, const std::vector<FigureRun>& runs) {
  assert(!runs.empty());
  const bool panels = runs.size() > 1 && spec.layout == VariationLayout::panels;
  const int columns = !panels            ? 1
                      : spec.columns > 0 ? spec.columns
                                         : static_cast<int>(std::ceil(std::sqrt(runs.size())));
  const FigureBuilder builder(spec, columns);
  Figure figure;
  figure.width = spec.width * 72.0 / spec.dpi;
  figure.height = spec.height * 72.0 / spec.dpi;
  figure.title = spec.title.empty() ? runs.front().scenario->title : spec.title;
  if (spec.parameters) figure.subtitle = common_parameter_line(runs);
  figure.legend = spec.legend;
  if (!panels) {
    figure.panels.push_back(runs.size() == 1 ? single_run_axes(builder, runs.front())
                                             : overlay_axes(builder, runs));
    return figure;
  }
  figure.columns = columns;
  figure.panel_letters = true;
  for (const FigureRun& run : runs) {
    Axes axes = single_run_axes(builder, run);
    axes.title = run.label + ": " + outcome_words(run.result->outcome);
    figure.panels.push_back(std::move(axes));
  }
  return figure;
}

}  // namespace apfield
