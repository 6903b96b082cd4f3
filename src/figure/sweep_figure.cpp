#include "apfield/figure/sweep_figure.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "map_layers.h"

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

Axes metric_axes(const SweepPlan& plan, const std::vector<SimulationResult>& results,
                 bool colour_points, const MarkSizes& marks) {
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
  for (std::size_t s = 0; s < all_series.size(); ++s) {
    const Color color =
        all_series.size() == 1 ? kSeries : detail::series_color(s, all_series.size());
    Series series{.stroke = {color, marks.series},
                  .marker_size = colour_points ? 0.0 : marks.series_marker};
    // With the trajectories beside it, each point takes its run's colour there.
    std::vector<Markers> points;
    for (std::size_t r : all_series[s]) {
      const SweepRun& run = plan.runs[r];
      const double x = axis.positions[run.value_index.front()];
      const std::optional<double> y =
          metric_value(results[r], run.scenario.simulation.settings.dt, plan.metric);
      series.points.push_back({x, y.value_or(std::numeric_limits<double>::quiet_NaN())});
      if (!y) continue;
      y_low = std::min(y_low, *y);
      y_high = std::max(y_high, *y);
      if (colour_points) {
        points.push_back({.positions = {{x, *y}},
                          .shape = MarkerShape::circle,
                          .size = marks.run_marker,
                          .fill = detail::series_color(r, plan.runs.size()),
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
  std::vector<FigureRun> runs;
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    runs.push_back({plan.runs[r].label, &plan.runs[r].scenario, &results[r]});
  }
  if (figure.parameters) result.subtitle = common_parameter_line(runs);
  if (trajectories) {
    result.columns = 2;
    result.panel_letters = true;
    Axes map = detail::trajectories_axes(figure, runs);
    map.title = "trajectories";
    result.panels.push_back(std::move(map));
  }
  result.panels.push_back(metric_axes(plan, results, trajectories, figure.look().marks));
  return result;
}

}  // namespace apfield
