#pragma once

#include "apfield/core/potential.h"

namespace apfield::testing {

/// grad U at p by central differences of U with the step h, m; precondition: U is defined at
/// p ± h along both axes.
Vec2 central_difference_gradient(const PotentialField& field, const Vec2& p, double h = 1e-6);

/// Expects the field's analytic gradient at p within `tolerance` of central differences of U,
/// relative to max(1, |grad U|).
void expect_gradient_matches_central_differences(const PotentialField& field, const Vec2& p,
                                                 double tolerance);

}  // namespace apfield::testing
