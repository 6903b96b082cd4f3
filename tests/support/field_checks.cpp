#include "support/field_checks.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace apfield::testing {

Vec2 central_difference_gradient(const PotentialField& field, const Vec2& p, double h) {
  Vec2 gradient;
  for (int axis = 0; axis < 2; ++axis) {
    Vec2 step = Vec2::Zero();
    step[axis] = h;
    gradient[axis] = (sample(field, p + step)->value - sample(field, p - step)->value) / (2 * h);
  }
  return gradient;
}

void expect_gradient_matches_central_differences(const PotentialField& field, const Vec2& p,
                                                 double tolerance) {
  const Vec2 analytic = gradient(field, p).value();
  const Vec2 numeric = central_difference_gradient(field, p);
  EXPECT_LE((analytic - numeric).norm(), tolerance * std::max(1.0, analytic.norm()))
      << "at (" << p.x() << ", " << p.y() << ")";
}

}  // namespace apfield::testing
