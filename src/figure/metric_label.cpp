#include "apfield/figure/metric_label.h"

namespace apfield {

std::string_view metric_axis_label(Metric metric) {
  switch (metric) {
    case Metric::outcome_time:
      return "time of the outcome [s]";
    case Metric::steps:
      return "steps";
    case Metric::final_distance:
      return "final distance to the goal [m]";
    case Metric::final_gradient_norm:
      return "final |∇U|";
    case Metric::path_length:
      return "path length [m]";
    case Metric::path_ratio:
      return "path length / straight line";
    case Metric::time_to_reach:
      return "time to reach the goal [s]";
    case Metric::time_to_settle:
      return "time to settle at the goal [s]";
    case Metric::least_clearance:
      return "least clearance [m]";
    case Metric::time_near_obstacles:
      return "time near obstacles [s]";
    case Metric::control_effort:
      return "control effort ∫|u|² dt";
    case Metric::turn_effort:
      return "turning ∫|ω| dt [rad]";
    case Metric::revolutions:
      return "revolutions around the goal";
  }
  return {};
}

}  // namespace apfield
