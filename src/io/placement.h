#pragma once

#include <optional>
#include <string>

#include "apfield/core/potential.h"

namespace apfield::detail {

/// Why a robot centred at p (the start or the goal) cannot be there: inside or on a disc or
/// polygon, in an obstacle cell of the map (occupied, or unknown unless the map takes unknown
/// cells as free), or nearer an obstacle than the robot's radius, as touches_any() judges it. The
/// sentence starts with p and names the obstacle as the file numbers it ("obstacles[1]", "the
/// map") and how near it is; none when the robot fits.
std::optional<std::string> placement_problem(const Environment& environment, const Vec2& p);

}  // namespace apfield::detail
