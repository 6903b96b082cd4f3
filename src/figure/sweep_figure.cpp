#include "apfield/figure/sweep_figure.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "map_layers.h"

#include "apfield/core/outcome.h"
#include "apfield/figure/metric_label.h"

namespace apfield {
namespace {

const Color kSeries{0.04, 0.24, 0.55};

/// "path length [m]" without its " [m]".
std::string without_unit(const std::string& label) {
  const std::size_t bracket = label.rfind(" [");
  return bracket == std::string::npos ? label : label.substr(0, bracket);
}

/// [low, high] with a margin, never empty.
std::pair<double, double> padded(double low, double high, bool from_zero) {
  if (!(low <= high)) return {0.0, 1.0};
  if (from_zero && low >= 0.0) low = 0.0;
  if (high == low) {
    const double half = low == 0.0 ? 1.0 : 0.1 * std::abs(low);
    return {from_zero && low >= 0.0 ? 0.0 : low - half, high + half};
  }
  const double margin = 0.05 * (high - low);
  return {from_zero && low == 0.0 ? 0.0 : low - margin, high + margin};
}

/// The runs that share every key's value but the first, in the first key's order.
std::vector<std::vector<std::size_t>> series_of(const SweepPlan& plan) {
  const std::size_t per_series = plan.axes.front().values.size();
  std::vector<std::vector<std::size_t>> series(plan.runs.size() / per_series);
  for (std::size_t r = 0; r < plan.runs.size(); ++r) series[r / per_series].push_back(r);
  return series;
}

std::string series_label(const SweepPlan& plan, const SweepRun& run) {
  std::string label;
  for (std::size_t a = 1; a < plan.axes.size(); ++a) {
    label += (label.empty() ? "" : ", ") + plan.axes[a].label + " = " +
             plan.axes[a].values[run.value_index[a]];
  }
  return label;
}

/// Whether a run's metric says nothing about the method: the robot hit an obstacle or the
/// numbers overflowed. The metric plot draws no line through such a run.
bool failed(const SimulationResult& result) {
  switch (result.outcome) {
    case Outcome::collided:
    case Outcome::diverged:
      return true;
    case Outcome::reached:
    case Outcome::stalled:
    case Outcome::oscillating:
    case Outcome::max_steps:
      return false;
  }
  return false;
}

/// The runs' colours where the trajectories are drawn: by series_color, or, for more runs than a
/// legend should list, viridis by the swept value, explained by `scale`.
struct RunColors {
  std::vector<Color> colors;
  std::optional<ColorScale> scale;
};

RunColors run_colors(const SweepPlan& plan) {
  if (plan.runs.size() <= kMaxLegendRuns) return {detail::series_colors(plan.runs.size()), {}};
  const SweepAxis& axis = plan.axes.front();
  const auto [low, high] = std::minmax_element(axis.positions.begin(), axis.positions.end());
  const ColorScale scale{ColorMap::viridis, *low, *high > *low ? *high : *low + 1.0,
                         axis.position_label};
  RunColors result{{}, scale};
  for (const SweepRun& run : plan.runs) {
    const double t =
        (axis.positions[run.value_index.front()] - scale.min) / (scale.max - scale.min);
    result.colors.push_back(color_at(ColorMap::viridis, t));
  }
  return result;
}

/// A failed run's point, when it has a value: a cross, its outcome in the legend.
Markers failed_point(const Vec2& point, const Color& color, Outcome outcome) {
  return {.positions = {point},
          .shape = MarkerShape::cross,
          .size = 8.0,
          .fill = color,
          .edge = {color, 1.6},
          .label = std::string(outcome_label(outcome)) + " (point not joined)"};
}

/// The metric against the first key, one series per combination of the other keys; with
/// `point_colors` (the trajectories drawn beside it), each point in its run's colour there.
Axes metric_axes(const SweepPlan& plan, const std::vector<SimulationResult>& results,
                 const std::optional<std::vector<Color>>& point_colors, const MarkSizes& marks) {
  const SweepAxis& axis = plan.axes.front();
  Axes axes;
  axes.equal_aspect = false;
  axes.title = without_unit(std::string(metric_axis_label(plan.metric))) + " against " + axis.label;
  const auto [x_low, x_high] = std::minmax_element(axis.positions.begin(), axis.positions.end());
  const auto [x_min, x_max] = padded(*x_low, *x_high, false);
  axes.x = {x_min, x_max, axis.position_label};
  double y_low = std::numeric_limits<double>::infinity();
  double y_high = -y_low;
  const auto all_series = series_of(plan);
  const double missing = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t s = 0; s < all_series.size(); ++s) {
    const Color color =
        all_series.size() == 1 ? kSeries : detail::series_color(s, all_series.size());
    Series series{.stroke = {color, marks.series},
                  .marker_size = point_colors ? 0.0 : marks.series_marker};
    std::vector<Markers> points;
    for (std::size_t r : all_series[s]) {
      const SweepRun& run = plan.runs[r];
      const double x = axis.positions[run.value_index.front()];
      const std::optional<double> y =
          metric_value(results[r], run.scenario.simulation.settings.dt, plan.metric);
      const bool broken = failed(results[r]);
      series.points.push_back({x, y && !broken ? *y : missing});
      if (!y) continue;
      y_low = std::min(y_low, *y);
      y_high = std::max(y_high, *y);
      const Color point_color = point_colors ? (*point_colors)[r] : color;
      if (broken) {
        points.push_back(failed_point({x, *y}, point_color, results[r].outcome));
      } else if (point_colors) {
        points.push_back({.positions = {{x, *y}},
                          .shape = MarkerShape::circle,
                          .size = marks.run_marker,
                          .fill = point_color,
                          .edge = {{0.1, 0.1, 0.1}, marks.run_marker_edge}});
      }
    }
    if (all_series.size() > 1) series.label = series_label(plan, plan.runs[all_series[s].front()]);
    axes.layers.emplace_back(std::move(series));
    for (Markers& point : points) axes.layers.emplace_back(std::move(point));
  }
  const auto [y_min, y_max] = padded(y_low, y_high, true);
  axes.y = {y_min, y_max, std::string(metric_axis_label(plan.metric))};
  return axes;
}

}  // namespace

bool sweep_draws_trajectories(const SweepPlan& plan) {
  return plan.axes.size() == 1 && plan.runs.size() <= kMaxSweepTrajectories;
}

Figure build_sweep_figure(const FigureSpec& figure, const SweepPlan& plan,
                          const std::vector<SimulationResult>& results) {
  assert(!plan.runs.empty() && results.size() == plan.runs.size());
  const bool trajectories = sweep_draws_trajectories(plan);
  Figure result;
  const FigurePage page = figure_page(figure, trajectories ? PageShape::wide : PageShape::square);
  result.width = page.width;
  result.height = page.height;
  result.typography = figure.look().typography;
  const Scenario& first = plan.runs.front().scenario;
  result.title = figure.title.empty() ? first.title : figure.title;
  result.legend = figure.legend;
  const RunColors colors = run_colors(plan);
  std::vector<FigureRun> runs;
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    // Runs coloured by value are told apart by the colour bar, not by a legend entry each.
    const std::string label = colors.scale ? std::string() : plan.runs[r].label;
    runs.push_back({label, &plan.runs[r].scenario, &results[r]});
  }
  if (figure.parameters) result.subtitle = common_parameter_line(runs);
  if (trajectories) {
    result.columns = 2;
    result.panel_letters = true;
    Axes map = detail::trajectories_axes(figure, runs, colors.colors);
    map.title = "trajectories";
    if (colors.scale) map.colorbar = colors.scale;
    result.panels.push_back(std::move(map));
  }
  result.panels.push_back(metric_axes(plan, results,
                                      trajectories ? std::optional(colors.colors) : std::nullopt,
                                      figure.look().marks));
  return result;
}

}  // namespace apfield
