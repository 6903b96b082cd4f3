#pragma once

#include <vector>

#include "apfield/core/robot.h"

namespace apfield {

/// The states of a run from the initial one, and the control applied at each step.
struct Trajectory {
  std::vector<RobotState> states;  ///< states[k] at t = k dt; never empty after a run
  std::vector<Control> controls;   ///< controls[k] took states[k] to states[k + 1]
};

/// Length of the polyline through the trajectory's positions, m.
double path_length(const Trajectory& trajectory);

}  // namespace apfield
