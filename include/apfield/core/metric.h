#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "apfield/core/simulation.h"

namespace apfield {

/// One number a run is measured by: a column of sweep and basin CSV files, and what a sweep's
/// metric plot can show.
enum class Metric {
  outcome_time,         ///< when the outcome happened, s
  steps,                ///< steps taken
  final_distance,       ///< m
  final_gradient_norm,  ///< |grad U| at the end
  path_length,          ///< m
  path_ratio,           ///< path length over the straight-line distance
  time_to_reach,        ///< s
  time_to_settle,       ///< s
  least_clearance,      ///< m
  time_near_obstacles,  ///< s
  control_effort,       ///< integral of |u|^2 dt
  turn_effort,          ///< integral of |omega| dt, rad
  revolutions,          ///< turns around the goal
};

/// Every metric, in column order.
std::span<const Metric> all_metrics();

/// The metric's name as CSV headers and scenario files spell it ("path_length").
std::string_view to_string(Metric metric);

/// The metric named `name`, or empty if none is.
std::optional<Metric> metric_from_string(std::string_view name);

/// The run's value of the metric; empty when the run has none (never reached, not a unicycle, no
/// obstacles).
std::optional<double> metric_value(const RunSummary& run, double dt, Metric metric);

}  // namespace apfield
