#include "apfield/core/obstacle.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace apfield {

namespace {

/// The point of the segment from a to b nearest p.
Vec2 nearest_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 along = b - a;
  const double t = std::clamp((p - a).dot(along) / along.squaredNorm(), 0.0, 1.0);
  return a + t * along;
}

/// The segment from a to b holds p (to the rounding of the cross product).
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return nearest_on_segment(a, b, p) == p;
}

}  // namespace

Vec2 nearest_boundary_point(const Polygon& polygon, const Vec2& p) {
  const std::vector<Vec2>& v = polygon.vertices;
  assert(v.size() >= 3);
  Vec2 best = v.front();
  double best_squared = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 q = nearest_on_segment(v[i], v[(i + 1) % v.size()], p);
    const double squared = (p - q).squaredNorm();
    if (squared < best_squared) {
      best_squared = squared;
      best = q;
    }
  }
  return best;
}

bool encloses(const Polygon& polygon, const Vec2& p) {
  // Crossings of the ray from p towards +x, each edge taken half-open in y so that a vertex on
  // the ray counts once; the boundary itself counts as inside.
  const std::vector<Vec2>& v = polygon.vertices;
  bool inside = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    if (on_segment(a, b, p)) return true;
    const bool straddles = (a.y() > p.y()) != (b.y() > p.y());
    if (straddles) {
      const double x_cross = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

double clearance(const Polygon& polygon, const Vec2& p) {
  const double distance = (p - nearest_boundary_point(polygon, p)).norm();
  return encloses(polygon, p) ? -distance : distance;
}

}  // namespace apfield
