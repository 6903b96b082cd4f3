#pragma once

#include "apfield/core/vec2.h"

namespace apfield {

/// A circular obstacle. A radius of 0 is the lab's point obstacle.
struct Disc {
  Vec2 center = Vec2::Zero();  ///< centre, m
  double radius = 0.0;         ///< radius, m, >= 0
};

/// Signed distance from p to the disc's rim, m: positive outside, zero on the rim, negative inside.
double clearance(const Disc& disc, const Vec2& p);

/// True when p is inside the disc or on its rim, where the repulsive potential is infinite.
bool touches(const Disc& disc, const Vec2& p);

/// The vector from the nearest point of the disc's rim to p, (p - c)/|p - c| * (|p - c| - R),
/// computed in the lab's order of operations. Precondition: p is not the centre.
Vec2 rim_offset(const Disc& disc, const Vec2& p);

}  // namespace apfield
