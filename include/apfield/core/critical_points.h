#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "apfield/core/potential.h"
#include "apfield/core/scenario.h"

namespace apfield {

// What artificial potential fields hide: the points other than the goal where grad U vanishes,
// where a robot following -grad U can come to rest (a minimum) or balance (a saddle).
//
// U here is the scalar potential: the sum of the terms that are gradients of a potential. A vortex
// term (VortexTerm) is not one; its value is 0 and its circulation is left out, so the critical
// points of a field with vortices are those of U without them, not the rest points of the field a
// robot with vortices follows.

/// What a critical point is, from the signs of the Hessian's eigenvalues.
enum class CriticalKind {
  minimum,  ///< both positive
  saddle,   ///< opposite signs
  maximum,  ///< both negative
};

/// A point of the free workspace where grad U = 0.
struct CriticalPoint {
  CriticalKind kind = CriticalKind::minimum;
  Vec2 position = Vec2::Zero();  ///< m
  double potential = 0.0;        ///< U there
};

/// The kind's name as JSON spells it: "minimum", "saddle", "maximum".
std::string_view to_string(CriticalKind kind);

/// The kind of a critical point with this (symmetric) Hessian; empty when it is degenerate: an
/// eigenvalue is zero or within 1e-6 of the larger one's magnitude, so that the second derivatives
/// do not decide (a flat region, a monkey saddle).
std::optional<CriticalKind> classify(const Eigen::Matrix2d& hessian);

/// The Hessian of U at p by central differences of the analytic gradient, symmetrised: no
/// potential term has an analytic Hessian. The step is 1e-6 of `length_scale` (m), shrunk to stay
/// off every obstacle (a quarter of least_clearance()); empty when U is not defined round p.
std::optional<Eigen::Matrix2d> potential_hessian(const PotentialField& field, const Vec2& p,
                                                 double length_scale);

/// The minima, saddles and maxima of U in the workspace where the robot touches no obstacle,
/// sorted by kind, then by U, then by position. Found by damped Newton steps on grad U = 0
/// (Levenberg–Marquardt, with the Hessian above) from seeds on a 24 x 24 grid over the
/// workspace, on rings round each disc, beside each polygon's edges and round the goal (a map
/// adds none: its critical points are found from the grid's); a converged point is kept when it
/// lies in the workspace, touching no obstacle, with |grad U| at most 1e-9 of the median |grad U|
/// of the grid seeds, and when
/// its Hessian is not degenerate and grad U changes at its eigenvalues' rates on both sides of the
/// point (U twice differentiable there: not at the end of a FIRAS's reach, where U turns flat).
/// Points closer than 1e-6 of the workspace's size are one. The goal is also a minimum when U rises
/// all round it without a gradient there (a conic attraction's kink). Deterministic: the same field
/// gives the same points, bit for bit.
std::vector<CriticalPoint> find_critical_points(const PotentialField& field,
                                                const Workspace& workspace);

}  // namespace apfield
