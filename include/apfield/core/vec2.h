#pragma once

#include <Eigen/Core>

namespace apfield {

/// A point or vector in the plane, in metres (or metres per second for velocities).
using Vec2 = Eigen::Vector2d;

}  // namespace apfield
