#include "apfield/core/metric.h"

#include <array>
#include <cmath>

namespace apfield {
namespace {

struct MetricName {
  Metric metric;
  std::string_view name;
  std::string_view label;
};

constexpr std::array<MetricName, 13> kMetrics{{
    {Metric::outcome_time, "outcome_time", "time of the outcome [s]"},
    {Metric::steps, "steps", "steps"},
    {Metric::final_distance, "final_distance", "final distance to the goal [m]"},
    {Metric::final_gradient_norm, "final_gradient_norm", "final |∇U|"},
    {Metric::path_length, "path_length", "path length [m]"},
    {Metric::path_ratio, "path_ratio", "path length / straight line"},
    {Metric::time_to_reach, "time_to_reach", "time to reach the goal [s]"},
    {Metric::time_to_settle, "time_to_settle", "time to settle at the goal [s]"},
    {Metric::least_clearance, "least_clearance", "least clearance [m]"},
    {Metric::time_near_obstacles, "time_near_obstacles", "time near obstacles [s]"},
    {Metric::control_effort, "control_effort", "control effort ∫|u|² dt"},
    {Metric::turn_effort, "turn_effort", "turning ∫|ω| dt [rad]"},
    {Metric::revolutions, "revolutions", "revolutions around the goal"},
}};

constexpr std::array<Metric, kMetrics.size()> kOrder = [] {
  std::array<Metric, kMetrics.size()> order{};
  for (std::size_t i = 0; i < kMetrics.size(); ++i) order[i] = kMetrics[i].metric;
  return order;
}();

const MetricName& entry(Metric metric) { return kMetrics[static_cast<std::size_t>(metric)]; }

std::optional<double> finite(double x) {
  if (!std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace

std::span<const Metric> all_metrics() { return kOrder; }

std::string_view to_string(Metric metric) { return entry(metric).name; }

std::string_view axis_label(Metric metric) { return entry(metric).label; }

std::optional<Metric> metric_from_string(std::string_view name) {
  for (const MetricName& candidate : kMetrics) {
    if (candidate.name == name) return candidate.metric;
  }
  return std::nullopt;
}

std::optional<double> metric_value(const RunSummary& run, double dt, Metric metric) {
  const RunMetrics& m = run.metrics;
  switch (metric) {
    case Metric::outcome_time:
      return run.outcome_step * dt;
    case Metric::steps:
      return m.steps;
    case Metric::final_distance:
      return finite(m.final_distance);
    case Metric::final_gradient_norm:
      return finite(m.final_gradient_norm);
    case Metric::path_length:
      return finite(m.path_length);
    case Metric::path_ratio:
      return m.path_ratio;
    case Metric::time_to_reach:
      return m.time_to_reach;
    case Metric::time_to_settle:
      return m.time_to_settle;
    case Metric::least_clearance:
      return finite(m.least_clearance);
    case Metric::time_near_obstacles:
      return m.time_near_obstacles;
    case Metric::control_effort:
      return finite(m.control_effort);
    case Metric::turn_effort:
      return m.turn_effort;
    case Metric::revolutions:
      return m.revolutions;
  }
  return std::nullopt;
}

}  // namespace apfield
