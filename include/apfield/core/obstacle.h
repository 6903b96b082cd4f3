#pragma once

#include <vector>

#include "apfield/core/vec2.h"

namespace apfield {

/// A circular obstacle. A radius of 0 is the lab's point obstacle.
struct Disc {
  Vec2 center = Vec2::Zero();  ///< centre, m
  double radius = 0.0;         ///< radius, m, >= 0
};

// The disc's functions are inline: every term takes them for every disc at every sample.

/// Signed distance from p to the disc's rim, m: positive outside, zero on the rim, negative inside.
inline double clearance(const Disc& disc, const Vec2& p) {
  return (p - disc.center).norm() - disc.radius;
}

/// True when p is inside the disc or on its rim, where the repulsive potential is infinite.
inline bool touches(const Disc& disc, const Vec2& p) {
  // Squared distances avoid a square root on the simulator's hot path.
  return (p - disc.center).squaredNorm() <= disc.radius * disc.radius;
}

/// The vector from the nearest point of the disc's rim to p, (p - c)/|p - c| * (|p - c| - R),
/// computed in the lab's order of operations. Precondition: p is not the centre.
inline Vec2 rim_offset(const Disc& disc, const Vec2& p) {
  const Vec2 from_center = p - disc.center;
  const double distance = from_center.norm();
  return from_center / distance * (distance - disc.radius);
}

/// The disc a robot of radius `robot_radius` (m, >= 0) cannot let its centre enter: the same
/// centre, the radius grown by the robot's. A robot of radius 0 gets the disc itself, to the bit.
inline Disc grown(const Disc& disc, double robot_radius) {
  return {disc.center, disc.radius + robot_radius};
}

/// A simple polygon obstacle: its edges meet only at shared vertices. The vertices go round it
/// in either orientation, the edge from the last vertex back to the first implied.
struct Polygon {
  std::vector<Vec2> vertices;  ///< m, at least 3, no two consecutive ones equal
};

/// The point of the polygon's boundary (its edges) nearest p; on a tie, the one on the edge that
/// starts at the lowest vertex index. Precondition: at least 3 vertices.
Vec2 nearest_boundary_point(const Polygon& polygon, const Vec2& p);

/// True when p is inside the polygon or on its boundary.
bool encloses(const Polygon& polygon, const Vec2& p);

/// Signed distance from p to the polygon's boundary, m: positive outside, zero on an edge,
/// negative inside.
double clearance(const Polygon& polygon, const Vec2& p);

}  // namespace apfield
