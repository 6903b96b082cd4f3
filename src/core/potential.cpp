#include "apfield/core/potential.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>

#include "apfield/core/obstacle_index.h"

namespace apfield {
namespace {

/// The polygons and the map as the repulsive terms see them from p: per polygon, then the map
/// (left out when it has no obstacle cell), the disc of the robot's radius round its nearest
/// point, whose rim_offset() is the obstacle's rim vector and whose centre a vortex turns round.
using SeenObstacles = std::vector<Disc>;

/// Fills `seen` (empty on entry) with the polygons and the map seen from p; false when p touches
/// one of them. Inline, so that an environment of discs alone pays one test for them.
inline bool look_from(const Environment& environment, const Vec2& p, SeenObstacles& seen);

/// look_from() for an environment with polygons or a map.
bool look_at_polygons_and_map(const Environment& environment, const Vec2& p, SeenObstacles& seen) {
  const double r = environment.robot_radius;
  seen.reserve(environment.polygons.size() + 1);
  for (const Polygon& polygon : environment.polygons) {
    const Vec2 nearest = nearest_boundary_point(polygon, p);
    if (encloses(polygon, p) || (p - nearest).norm() <= r) return false;
    seen.push_back({nearest, r});
  }
  if (environment.map) {
    const std::optional<NearestOccupied> nearest = environment.map->distances.nearest(p);
    if (nearest && nearest->clearance <= r) return false;
    if (nearest) seen.push_back({nearest->point, r});
  }
  return true;
}

inline bool look_from(const Environment& environment, const Vec2& p, SeenObstacles& seen) {
  return (environment.polygons.empty() && !environment.map) ||
         look_at_polygons_and_map(environment, p, seen);
}

/// Calls visit(i, disc) for the obstacles that may be within `reach` of p in ascending order of i,
/// each disc grown by the robot's radius and each polygon and the map as `seen` has them: the
/// discs through `index` for the ones it holds and then every later one, or every disc without
/// it, then every one of `seen`.
template <typename Visit>
void for_each_obstacle_within(const Environment& environment, const ObstacleIndex* index,
                              const SeenObstacles& seen, const Vec2& p, double reach, Visit visit) {
  const std::vector<Disc>& obstacles = environment.obstacles;
  const double r = environment.robot_radius;
  std::size_t first_unindexed = 0;
  if (index) {
    std::vector<std::uint32_t> near;
    index->near(p, reach, near);
    for (const std::uint32_t i : near) visit(std::size_t{i}, grown(obstacles[i], r));
    first_unindexed = index->size();
  }
  for (std::size_t i = first_unindexed; i < obstacles.size(); ++i) {
    visit(i, grown(obstacles[i], r));
  }
  for (std::size_t k = 0; k < seen.size(); ++k) visit(obstacles.size() + k, seen[k]);
}

FieldSample sample_quadratic(const QuadraticAttraction& term, const Environment& environment,
                             const Vec2& p) {
  const Vec2 to_goal = p - environment.goal;
  return {term.weight * to_goal.squaredNorm(), term.weight * (2.0 * to_goal)};
}

FieldSample sample_conic(const ConicAttraction& term, const Environment& environment,
                         const Vec2& p) {
  const Vec2 to_goal = p - environment.goal;
  const double distance = to_goal.norm();
  if (distance == 0.0) return {0.0, Vec2::Zero()};
  return {term.weight * distance, term.weight * (to_goal / distance)};
}

std::optional<FieldSample> sample_inverse(const InverseRepulsion& term,
                                          const Environment& environment, const SeenObstacles& seen,
                                          const Vec2& p) {
  FieldSample sum;
  const auto add = [&](const Disc& disc) {
    const Vec2 offset = rim_offset(disc, p);
    const double distance = offset.norm();
    sum.value += 1.0 / distance;
    sum.gradient += -offset / (distance * distance * distance);
  };
  for (const Disc& disc : environment.obstacles) {
    const Disc solid = grown(disc, environment.robot_radius);
    if (touches(solid, p)) return std::nullopt;
    add(solid);
  }
  for (const Disc& disc : seen) add(disc);
  return FieldSample{term.weight * sum.value, term.weight * sum.gradient};
}

FieldSample sample_hybrid(const HybridAttraction& term, const Environment& environment,
                          const Vec2& p) {
  const Vec2 to_goal = p - environment.goal;
  const double distance = to_goal.norm();
  const double zeta = term.weight;
  const double d_star = term.threshold;
  if (distance <= d_star) return {0.5 * zeta * distance * distance, zeta * to_goal};
  return {d_star * zeta * distance - 0.5 * zeta * d_star * d_star,
          d_star * zeta * (to_goal / distance)};
}

/// The distance to a disc's rim and its gradient, the unit vector away from the centre.
struct RimDistance {
  double rho = 0.0;
  Vec2 direction = Vec2::Zero();
};

RimDistance rim_distance(const Disc& disc, const Vec2& p) {
  const Vec2 from_center = p - disc.center;
  const double n = from_center.norm();
  return {n - disc.radius, from_center / n};
}

/// FIRAS of every obstacle, each times `factor` with its gradient `factor_gradient`: Khatib's
/// with factor 1, Ge and Cui's with |p - g|^n.
FieldSample sample_firas(double eta, double influence, const Environment& environment,
                         const ObstacleIndex* index, const SeenObstacles& seen, const Vec2& p,
                         double factor, const Vec2& factor_gradient) {
  FieldSample sum;
  const auto add = [&](std::size_t, const Disc& disc) {
    const RimDistance d = rim_distance(disc, p);
    if (d.rho > influence) return;
    const double excess = 1.0 / d.rho - 1.0 / influence;
    const double firas = 0.5 * eta * excess * excess;
    const Vec2 firas_gradient = -eta * excess / (d.rho * d.rho) * d.direction;
    sum.value += firas * factor;
    sum.gradient += firas_gradient * factor + firas * factor_gradient;
  };
  for_each_obstacle_within(environment, index, seen, p, influence, add);
  return sum;
}

FieldSample sample_vortex(const VortexTerm& term, const Environment& environment,
                          const ObstacleIndex* index, const SeenObstacles& seen, const Vec2& p,
                          std::span<const int> senses) {
  FieldSample sum;
  const auto add = [&](std::size_t i, const Disc& disc) {
    const RimDistance d = rim_distance(disc, p);
    if (d.rho > term.influence) return;
    const double excess = 1.0 / d.rho - 1.0 / term.influence;
    const Vec2 firas_gradient = -term.weight * excess / (d.rho * d.rho) * d.direction;
    const int recorded = i < senses.size() ? senses[i] : 0;
    const int sense = recorded != 0 ? recorded : vortex_sense(disc, environment.goal, p);
    // The gradient turned by -90 degrees sends the robot (along minus it) clockwise.
    const Vec2 turned = sense > 0 ? Vec2(firas_gradient.y(), -firas_gradient.x())
                                  : Vec2(-firas_gradient.y(), firas_gradient.x());
    sum.gradient += turned;
  };
  for_each_obstacle_within(environment, index, seen, p, term.influence, add);
  return sum;
}

FieldSample sample_ge_cui(const GeCuiRepulsion& term, const Environment& environment,
                          const ObstacleIndex* index, const SeenObstacles& seen, const Vec2& p) {
  const Vec2 to_goal = p - environment.goal;
  const double distance = to_goal.norm();
  const double n = term.exponent;
  const double factor = std::pow(distance, n);
  // d/dp |p - g|^n = n |p - g|^(n - 2) (p - g), zero at the goal for n > 1 and taken as zero there
  // for any n (the robot has arrived).
  const Vec2 factor_gradient =
      distance > 0.0 ? Vec2(n * std::pow(distance, n - 2.0) * to_goal) : Vec2::Zero();
  return sample_firas(term.weight, term.influence, environment, index, seen, p, factor,
                      factor_gradient);
}

std::optional<FieldSample> sample_navigation(const NavigationFunction& term,
                                             const Environment& environment, const Vec2& p) {
  assert(environment.polygons.empty() && !environment.map);
  const Vec2 to_goal = p - environment.goal;
  const double gamma = to_goal.squaredNorm();
  const Vec2 gamma_gradient = 2.0 * to_goal;
  const Vec2 from_bound = p - term.bound.center;
  const double beta_0 = term.bound.radius * term.bound.radius - from_bound.squaredNorm();
  if (beta_0 <= 0.0) return std::nullopt;
  // beta and its gradient as a running product: (f g)' = f' g + f g'.
  double beta = beta_0;
  Vec2 beta_gradient = -2.0 * from_bound;
  for (const Disc& obstacle : environment.obstacles) {
    const Disc disc = grown(obstacle, environment.robot_radius);
    const Vec2 from_center = p - disc.center;
    const double beta_i = from_center.squaredNorm() - disc.radius * disc.radius;
    beta_gradient = beta_gradient * beta_i + beta * (2.0 * from_center);
    beta *= beta_i;
  }
  const double k = term.k;
  const double s = std::pow(gamma, k) + beta;
  const double root = std::pow(s, 1.0 / k);
  const Vec2 s_gradient = k * std::pow(gamma, k - 1.0) * gamma_gradient + beta_gradient;
  const double phi = gamma / root;
  return FieldSample{phi, gamma_gradient / root - phi / (k * s) * s_gradient};
}

}  // namespace

int vortex_sense(const Vec2& anchor, const Vec2& goal, const Vec2& p) {
  const Vec2 to_goal = goal - anchor;
  const Vec2 to_robot = p - anchor;
  // A robot counterclockwise of the line to the goal gets there going clockwise round the
  // obstacle, and the other way round.
  return to_goal.x() * to_robot.y() - to_goal.y() * to_robot.x() >= 0.0 ? 1 : -1;
}

int vortex_sense(const Disc& disc, const Vec2& goal, const Vec2& p) {
  return vortex_sense(disc.center, goal, p);
}

bool touches_any(std::span<const Disc> obstacles, const Vec2& p) {
  return std::any_of(obstacles.begin(), obstacles.end(),
                     [&p](const Disc& disc) { return touches(disc, p); });
}

std::vector<Disc> grown_obstacles(const Environment& environment) {
  std::vector<Disc> discs;
  discs.reserve(environment.obstacles.size());
  for (const Disc& disc : environment.obstacles) {
    discs.push_back(grown(disc, environment.robot_radius));
  }
  return discs;
}

namespace {

/// True when p touches a disc grown by the robot's radius; `index` as touches_any()'s.
bool touches_any_disc(const Environment& environment, const Vec2& p, const ObstacleIndex* index) {
  const std::span<const Disc> obstacles = environment.obstacles;
  const std::span<const Disc> unindexed = index ? obstacles.subspan(index->size()) : obstacles;
  if (index && index->touches_any(p)) return true;
  return std::any_of(unindexed.begin(), unindexed.end(), [&](const Disc& disc) {
    return touches(grown(disc, environment.robot_radius), p);
  });
}

}  // namespace

bool touches_any(const Environment& environment, const Vec2& p, const ObstacleIndex* index) {
  SeenObstacles seen;
  return touches_any_disc(environment, p, index) || !look_from(environment, p, seen);
}

double least_clearance(const Environment& environment, const Vec2& p, const ObstacleIndex* index) {
  const double r = environment.robot_radius;
  const std::span<const Disc> obstacles = environment.obstacles;
  double least = index ? index->least_clearance(p) : std::numeric_limits<double>::infinity();
  for (const Disc& disc : index ? obstacles.subspan(index->size()) : obstacles) {
    least = std::min(least, clearance(grown(disc, r), p));
  }
  for (const Polygon& polygon : environment.polygons) {
    least = std::min(least, clearance(polygon, p) - r);
  }
  if (environment.map) least = std::min(least, environment.map->distances.clearance(p) - r);
  return least;
}

namespace {

/// sample_term() through `index` (null: every obstacle).
std::optional<FieldSample> sample_indexed_term(const PotentialTerm& term,
                                               const Environment& environment,
                                               const ObstacleIndex* index,
                                               const SeenObstacles& seen, const Vec2& p,
                                               std::span<const int> vortex_senses) {
  struct Visitor {
    const Environment& environment;
    const ObstacleIndex* index;
    const SeenObstacles& seen;
    const Vec2& p;
    std::span<const int> vortex_senses;
    std::optional<FieldSample> operator()(const QuadraticAttraction& t) const {
      return sample_quadratic(t, environment, p);
    }
    std::optional<FieldSample> operator()(const ConicAttraction& t) const {
      return sample_conic(t, environment, p);
    }
    std::optional<FieldSample> operator()(const InverseRepulsion& t) const {
      return sample_inverse(t, environment, seen, p);
    }
    std::optional<FieldSample> operator()(const HybridAttraction& t) const {
      return sample_hybrid(t, environment, p);
    }
    std::optional<FieldSample> operator()(const KhatibRepulsion& t) const {
      return sample_firas(t.weight, t.influence, environment, index, seen, p, 1.0, Vec2::Zero());
    }
    std::optional<FieldSample> operator()(const GeCuiRepulsion& t) const {
      return sample_ge_cui(t, environment, index, seen, p);
    }
    std::optional<FieldSample> operator()(const VortexTerm& t) const {
      return sample_vortex(t, environment, index, seen, p, vortex_senses);
    }
    std::optional<FieldSample> operator()(const NavigationFunction& t) const {
      return sample_navigation(t, environment, p);
    }
  };
  return std::visit(Visitor{environment, index, seen, p, vortex_senses}, term);
}

}  // namespace

std::optional<FieldSample> sample_term(const PotentialTerm& term, const Environment& environment,
                                       const Vec2& p, std::span<const int> vortex_senses) {
  SeenObstacles seen;
  if (!look_from(environment, p, seen)) return std::nullopt;
  return sample_indexed_term(term, environment, nullptr, seen, p, vortex_senses);
}

std::optional<FieldSample> sample(const PotentialField& field, const Vec2& p,
                                  const FieldMemory& memory) {
  if (touches_any_disc(field.environment, p, memory.index)) return std::nullopt;
  SeenObstacles seen;
  if (!look_from(field.environment, p, seen)) return std::nullopt;
  FieldSample total;
  for (std::size_t i = 0; i < field.terms.size(); ++i) {
    const std::span<const int> senses = i < memory.vortex_senses.size()
                                            ? std::span<const int>(memory.vortex_senses[i])
                                            : std::span<const int>();
    const std::optional<FieldSample> part =
        sample_indexed_term(field.terms[i], field.environment, memory.index, seen, p, senses);
    if (!part) return std::nullopt;
    total.value += part->value;
    total.gradient += part->gradient;
  }
  return total;
}

std::optional<Vec2> gradient(const PotentialField& field, const Vec2& p,
                             const FieldMemory& memory) {
  const std::optional<FieldSample> total = sample(field, p, memory);
  if (!total) return std::nullopt;
  return total->gradient;
}

}  // namespace apfield
