#include "apfield/core/obstacle.h"

namespace apfield {

double clearance(const Disc& disc, const Vec2& p) { return (p - disc.center).norm() - disc.radius; }

bool touches(const Disc& disc, const Vec2& p) {
  // Squared distances avoid a square root on the simulator's hot path.
  return (p - disc.center).squaredNorm() <= disc.radius * disc.radius;
}

Vec2 rim_offset(const Disc& disc, const Vec2& p) {
  const Vec2 from_center = p - disc.center;
  const double distance = from_center.norm();
  return from_center / distance * (distance - disc.radius);
}

}  // namespace apfield
