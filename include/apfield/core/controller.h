#pragma once

#include <optional>

#include "apfield/core/potential.h"
#include "apfield/core/robot.h"

namespace apfield {

/// What the robot commands in `state` in the field: -grad U for the integrator; for the unicycle
/// its controller's law (robot.h), within its limits, the field felt with the run's `memory`.
/// Empty when the robot is inside an obstacle.
std::optional<Control> command(const Robot& robot, const RobotState& state,
                               const PotentialField& field, const FieldMemory& memory = {});

}  // namespace apfield
