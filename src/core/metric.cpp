#include "apfield/core/metric.h"

#include <array>
#include <cmath>

namespace apfield {
namespace {

struct MetricName {
  Metric metric;
  std::string_view name;
};

constexpr std::array<MetricName, 13> kMetrics{{
    {Metric::outcome_time, "outcome_time"},
    {Metric::steps, "steps"},
    {Metric::final_distance, "final_distance"},
    {Metric::final_gradient_norm, "final_gradient_norm"},
    {Metric::path_length, "path_length"},
    {Metric::path_ratio, "path_ratio"},
    {Metric::time_to_reach, "time_to_reach"},
    {Metric::time_to_settle, "time_to_settle"},
    {Metric::least_clearance, "least_clearance"},
    {Metric::time_near_obstacles, "time_near_obstacles"},
    {Metric::control_effort, "control_effort"},
    {Metric::turn_effort, "turn_effort"},
    {Metric::revolutions, "revolutions"},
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
