#include "apfield/core/critical_points.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "apfield/core/overloaded.h"

namespace apfield {
namespace {

constexpr int kGridSeeds = 24;               // seeds a side of the workspace's grid
constexpr int kRingSeeds = 12;               // seeds on each ring round an obstacle or the goal
constexpr int kMaxIterations = 100;          // Newton steps, accepted or not, from one seed
constexpr double kDifferenceStep = 1e-6;     // the Hessian's step, of the length scale
constexpr double kMaxStep = 0.1;             // the longest Newton step, of the length scale
constexpr double kGradientTolerance = 1e-9;  // of the grid seeds' median |grad U|
constexpr double kMergeDistance = 1e-6;      // of the length scale
constexpr double kDegenerateRatio = 1e-6;    // smaller over larger eigenvalue magnitude
constexpr double kMaxDamping = 1e8;          // a Newton run that needs more has converged or stuck

/// Whether a term's gradient is the gradient of its value: every term but the vortex, whose
/// circulation has no potential.
bool has_potential(const PotentialTerm& term) {
  return std::visit(overloaded{
                        [](const QuadraticAttraction&) { return true; },
                        [](const ConicAttraction&) { return true; },
                        [](const InverseRepulsion&) { return true; },
                        [](const HybridAttraction&) { return true; },
                        [](const KhatibRepulsion&) { return true; },
                        [](const GeCuiRepulsion&) { return true; },
                        [](const VortexTerm&) { return false; },
                        [](const NavigationFunction&) { return true; },
                    },
                    term);
}

/// The field's scalar potential U: its terms that have one.
PotentialField scalar_potential(const PotentialField& field) {
  PotentialField potential{field.environment, {}};
  for (const PotentialTerm& term : field.terms) {
    if (has_potential(term)) potential.terms.push_back(term);
  }
  return potential;
}

double length_scale(const Workspace& workspace) {
  return std::max(workspace.x_max - workspace.x_min, workspace.y_max - workspace.y_min);
}

/// The step of the differences at p: kDifferenceStep of the length scale, or a quarter of the
/// clearance from the robot's rim to the nearest obstacle where that is less; not positive where
/// the robot touches one.
double difference_step(const Environment& environment, const Vec2& p, double scale) {
  return std::min(kDifferenceStep * scale, 0.25 * least_clearance(environment, p));
}

/// A symmetric 2 x 2 matrix's eigenvalues, the smaller first, and their unit eigenvectors.
Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(const Eigen::Matrix2d& symmetric) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver;
  solver.computeDirect(symmetric);
  return solver;
}

/// A Levenberg–Marquardt step towards grad U = 0: Newton's -H^-1 g for small damping, a short
/// step down |grad U|^2 for large, and never longer than kMaxStep of the length scale.
Vec2 damped_step(const Eigen::Matrix2d& hessian, const Vec2& gradient, double damping,
                 double scale) {
  const Eigen::Matrix2d normal = hessian.transpose() * hessian;
  const double level = 0.5 * normal.trace();
  const Eigen::Matrix2d damped = normal + damping * level * Eigen::Matrix2d::Identity();
  const Vec2 step = -damped.inverse() * (hessian.transpose() * gradient);
  const double limit = kMaxStep * scale;
  return step.norm() > limit ? Vec2(step * (limit / step.norm())) : step;
}

/// Where damped Newton steps from a seed end, with |grad U| there.
struct Converged {
  Vec2 position;
  double gradient_norm = 0.0;
};

/// Damped Newton steps from `position` until they stop reducing |grad U|; empty where U or its
/// Hessian has no value, or in a flat region (a zero Hessian), which has no isolated critical
/// point.
std::optional<Converged> converge(const PotentialField& potential, Vec2 position, double scale) {
  std::optional<Vec2> gradient_there = gradient(potential, position);
  std::optional<Eigen::Matrix2d> hessian = potential_hessian(potential, position, scale);
  double damping = 1e-3;
  for (int iteration = 0; iteration < kMaxIterations && damping < kMaxDamping; ++iteration) {
    if (!gradient_there || !hessian || !(hessian->squaredNorm() > 0.0)) return std::nullopt;
    if (!(gradient_there->squaredNorm() > 0.0)) break;
    const Vec2 trial = position + damped_step(*hessian, *gradient_there, damping, scale);
    const std::optional<Vec2> trial_gradient = gradient(potential, trial);
    if (trial_gradient && trial_gradient->norm() < gradient_there->norm()) {
      position = trial;
      gradient_there = trial_gradient;
      hessian = potential_hessian(potential, position, scale);
      damping = std::max(damping / 10.0, 1e-12);
    } else {
      damping *= 10.0;
    }
  }
  return Converged{position, gradient_there->norm()};
}

void add_ring(std::vector<Vec2>& seeds, const Vec2& center, double radius) {
  for (int k = 0; k < kRingSeeds; ++k) {
    const double angle = 2.0 * std::numbers::pi * (k + 0.5) / kRingSeeds;
    seeds.push_back(center + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
}

/// The centres of a kGridSeeds x kGridSeeds grid of cells over the workspace.
std::vector<Vec2> grid_seeds(const Workspace& workspace) {
  const double dx = (workspace.x_max - workspace.x_min) / kGridSeeds;
  const double dy = (workspace.y_max - workspace.y_min) / kGridSeeds;
  std::vector<Vec2> seeds;
  for (int j = 0; j < kGridSeeds; ++j) {
    for (int i = 0; i < kGridSeeds; ++i) {
      seeds.emplace_back(workspace.x_min + (i + 0.5) * dx, workspace.y_min + (j + 0.5) * dy);
    }
  }
  return seeds;
}

/// Seeds beside each edge's middle, on both sides (the outer one is the one kept) at `distance`
/// from the edge.
void add_edge_seeds(std::vector<Vec2>& seeds, const Polygon& polygon, double distance) {
  const std::vector<Vec2>& v = polygon.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 along = v[(i + 1) % v.size()] - v[i];
    const Vec2 normal = Vec2(-along.y(), along.x()).normalized();
    const Vec2 middle = v[i] + 0.5 * along;
    seeds.push_back(middle + distance * normal);
    seeds.push_back(middle - distance * normal);
  }
}

/// The grid's seeds, then rings close to and a little away from each disc's rim (grown by the
/// robot's radius), and seeds as far off each polygon's edges, where the repulsion meets the
/// attraction, then the goal and a ring round it. The map has the grid's seeds only.
std::vector<Vec2> seeds(const Environment& environment, const Workspace& workspace, double scale) {
  std::vector<Vec2> seeds = grid_seeds(workspace);
  for (const Disc& obstacle : environment.obstacles) {
    const Disc disc = grown(obstacle, environment.robot_radius);
    add_ring(seeds, disc.center, disc.radius + 0.02 * scale);
    add_ring(seeds, disc.center, disc.radius + 0.1 * scale);
  }
  for (const Polygon& polygon : environment.polygons) {
    add_edge_seeds(seeds, polygon, environment.robot_radius + 0.02 * scale);
    add_edge_seeds(seeds, polygon, environment.robot_radius + 0.1 * scale);
  }
  seeds.push_back(environment.goal);
  add_ring(seeds, environment.goal, 0.02 * scale);
  return seeds;
}

/// The median |grad U| over the grid's seeds: what "grad U is small" is measured against.
std::optional<double> typical_gradient(const PotentialField& potential,
                                       const Workspace& workspace) {
  std::vector<double> norms;
  for (const Vec2& seed : grid_seeds(workspace)) {
    if (const std::optional<Vec2> g = gradient(potential, seed)) norms.push_back(g->norm());
  }
  if (norms.empty()) return std::nullopt;
  const auto middle = norms.begin() + static_cast<std::ptrdiff_t>(norms.size() / 2);
  std::nth_element(norms.begin(), middle, norms.end());
  return *middle;
}

/// A candidate kept while merging: the point and how small grad U is there.
struct Candidate {
  CriticalPoint point;
  double gradient_norm = 0.0;
};

/// Adds the candidate, or lets it replace one within kMergeDistance if grad U is smaller there.
void merge(std::vector<Candidate>& kept, const Candidate& candidate, double scale) {
  const auto near = std::find_if(kept.begin(), kept.end(), [&](const Candidate& other) {
    return (other.point.position - candidate.point.position).norm() <= kMergeDistance * scale;
  });
  if (near == kept.end()) {
    kept.push_back(candidate);
  } else if (candidate.gradient_norm < near->gradient_norm) {
    *near = candidate;
  }
}

/// Whether U is larger at every point of a small ring round p than at p: a minimum even where U
/// has a kink and no gradient.
bool rises_all_round(const PotentialField& potential, const Vec2& p, double scale) {
  const std::optional<FieldSample> center = sample(potential, p);
  if (!center) return false;
  for (int k = 0; k < 2 * kRingSeeds; ++k) {
    const double angle = std::numbers::pi * k / kRingSeeds;
    const Vec2 q = p + kMergeDistance * scale * Vec2(std::cos(angle), std::sin(angle));
    const std::optional<FieldSample> around = sample(potential, q);
    if (!around || !(around->value > center->value)) return false;
  }
  return true;
}

bool in_free_workspace(const PotentialField& potential, const Workspace& workspace, const Vec2& p) {
  return contains(workspace, p) && !touches_any(potential.environment, p);
}

/// Whether U is twice differentiable at a critical point p, as far as the difference step shows:
/// along each eigenvector of the Hessian, grad U changes at the eigenvalue's rate on both sides of
/// p. Where a term's second derivative jumps (FIRAS at the end of its reach, beyond which U is
/// flat) the central differences average a kink into a Hessian that means nothing.
bool smooth_at(const PotentialField& potential, const Vec2& p, const Eigen::Matrix2d& hessian,
               double scale) {
  const double step = difference_step(potential.environment, p, scale);
  const std::optional<Vec2> center = gradient(potential, p);
  if (!center) return false;
  const auto solver = eigen(hessian);
  for (int i = 0; i < 2; ++i) {
    const Vec2 direction = solver.eigenvectors().col(i);
    const double curvature = solver.eigenvalues()[i];
    for (double side : {-1.0, 1.0}) {
      const std::optional<Vec2> there = gradient(potential, p + side * step * direction);
      if (!there) return false;
      const double rate = side * (*there - *center).dot(direction) / step;
      if (!(std::abs(rate - curvature) <= 0.5 * std::abs(curvature))) return false;
    }
  }
  return true;
}

/// The critical point a Newton run converged to, if it is one this search reports.
std::optional<Candidate> candidate_at(const PotentialField& potential, const Workspace& workspace,
                                      const Converged& converged, double tolerance, double scale) {
  if (!in_free_workspace(potential, workspace, converged.position) ||
      !(converged.gradient_norm <= tolerance)) {
    return std::nullopt;
  }
  const std::optional<Eigen::Matrix2d> hessian =
      potential_hessian(potential, converged.position, scale);
  if (!hessian) return std::nullopt;
  const std::optional<CriticalKind> kind = classify(*hessian);
  if (!kind || !smooth_at(potential, converged.position, *hessian, scale)) {
    return std::nullopt;
  }
  const double value = sample(potential, converged.position)->value;
  return Candidate{{*kind, converged.position, value}, converged.gradient_norm};
}

/// The goal as a minimum at a kink of U, when no smooth critical point was found on it.
void add_kinked_goal(const PotentialField& potential, const Workspace& workspace, double scale,
                     std::vector<Candidate>& kept) {
  const Vec2 goal = potential.environment.goal;
  const bool found = std::any_of(kept.begin(), kept.end(), [&](const Candidate& candidate) {
    return (candidate.point.position - goal).norm() <= kMergeDistance * scale;
  });
  if (found || !in_free_workspace(potential, workspace, goal) ||
      !rises_all_round(potential, goal, scale)) {
    return;
  }
  kept.push_back({{CriticalKind::minimum, goal, sample(potential, goal)->value}, 0.0});
}

}  // namespace

std::string_view to_string(CriticalKind kind) {
  switch (kind) {
    case CriticalKind::minimum:
      return "minimum";
    case CriticalKind::saddle:
      return "saddle";
    case CriticalKind::maximum:
      return "maximum";
  }
  return "";
}

std::optional<CriticalKind> classify(const Eigen::Matrix2d& hessian) {
  const Eigen::Vector2d values = eigen(0.5 * (hessian + hessian.transpose())).eigenvalues();
  const double low = values[0];
  const double high = values[1];
  const double larger = std::max(std::abs(low), std::abs(high));
  if (!(std::min(std::abs(low), std::abs(high)) > kDegenerateRatio * larger)) return std::nullopt;
  if (low > 0.0) return CriticalKind::minimum;
  if (high < 0.0) return CriticalKind::maximum;
  return CriticalKind::saddle;
}

std::optional<Eigen::Matrix2d> potential_hessian(const PotentialField& field, const Vec2& p,
                                                 double length_scale) {
  const double step = difference_step(field.environment, p, length_scale);
  if (!(step > 0.0)) return std::nullopt;
  Eigen::Matrix2d hessian;
  for (int axis = 0; axis < 2; ++axis) {
    Vec2 offset = Vec2::Zero();
    offset[axis] = step;
    const std::optional<Vec2> ahead = gradient(field, p + offset);
    const std::optional<Vec2> behind = gradient(field, p - offset);
    if (!ahead || !behind) return std::nullopt;
    hessian.col(axis) = (*ahead - *behind) / (2.0 * step);
  }
  return Eigen::Matrix2d(0.5 * (hessian + hessian.transpose()));
}

std::vector<CriticalPoint> find_critical_points(const PotentialField& field,
                                                const Workspace& workspace) {
  const PotentialField potential = scalar_potential(field);
  const double scale = length_scale(workspace);
  const std::optional<double> typical = typical_gradient(potential, workspace);
  if (!typical) return {};
  const double tolerance = kGradientTolerance * *typical;
  std::vector<Candidate> kept;
  for (const Vec2& seed : seeds(potential.environment, workspace, scale)) {
    const std::optional<Converged> converged = converge(potential, seed, scale);
    if (!converged) continue;
    if (const auto candidate = candidate_at(potential, workspace, *converged, tolerance, scale)) {
      merge(kept, *candidate, scale);
    }
  }
  add_kinked_goal(potential, workspace, scale, kept);
  std::vector<CriticalPoint> points;
  for (const Candidate& candidate : kept) points.push_back(candidate.point);
  std::sort(points.begin(), points.end(), [](const CriticalPoint& a, const CriticalPoint& b) {
    return std::tuple(a.kind, a.potential, a.position.x(), a.position.y()) <
           std::tuple(b.kind, b.potential, b.position.x(), b.position.y());
  });
  return points;
}

}  // namespace apfield
