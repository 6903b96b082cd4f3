#include "apfield/core/potential.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "apfield/core/obstacle_index.h"

namespace apfield {
namespace {

/// Calls visit(i, disc) for the obstacles that may be within `reach` of p in ascending order of i:
/// through `index` for the ones it holds and then every later one, or every obstacle without it.
template <typename Visit>
void for_each_obstacle_within(const Environment& environment, const ObstacleIndex* index,
                              const Vec2& p, double reach, Visit visit) {
  const std::vector<Disc>& obstacles = environment.obstacles;
  std::size_t first_unindexed = 0;
  if (index) {
    std::vector<std::uint32_t> near;
    index->near(p, reach, near);
    for (const std::uint32_t i : near) visit(std::size_t{i}, obstacles[i]);
    first_unindexed = index->size();
  }
  for (std::size_t i = first_unindexed; i < obstacles.size(); ++i) visit(i, obstacles[i]);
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
                                          const Environment& environment, const Vec2& p) {
  FieldSample sum;
  for (const Disc& disc : environment.obstacles) {
    if (touches(disc, p)) return std::nullopt;
    const Vec2 offset = rim_offset(disc, p);
    const double distance = offset.norm();
    sum.value += 1.0 / distance;
    sum.gradient += -offset / (distance * distance * distance);
  }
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
                         const ObstacleIndex* index, const Vec2& p, double factor,
                         const Vec2& factor_gradient) {
  FieldSample sum;
  for_each_obstacle_within(environment, index, p, influence, [&](std::size_t, const Disc& disc) {
    const RimDistance d = rim_distance(disc, p);
    if (d.rho > influence) return;
    const double excess = 1.0 / d.rho - 1.0 / influence;
    const double firas = 0.5 * eta * excess * excess;
    const Vec2 firas_gradient = -eta * excess / (d.rho * d.rho) * d.direction;
    sum.value += firas * factor;
    sum.gradient += firas_gradient * factor + firas * factor_gradient;
  });
  return sum;
}

FieldSample sample_vortex(const VortexTerm& term, const Environment& environment,
                          const ObstacleIndex* index, const Vec2& p, std::span<const int> senses) {
  FieldSample sum;
  for_each_obstacle_within(
      environment, index, p, term.influence, [&](std::size_t i, const Disc& disc) {
        const RimDistance d = rim_distance(disc, p);
        if (d.rho > term.influence) return;
        const double excess = 1.0 / d.rho - 1.0 / term.influence;
        const Vec2 firas_gradient = -term.weight * excess / (d.rho * d.rho) * d.direction;
        const int recorded = i < senses.size() ? senses[i] : 0;
        const int sense = recorded != 0 ? recorded : vortex_sense(disc, environment.goal, p);
        // The gradient turned by -90 degrees sends the robot (along minus
        // it) clockwise.
        const Vec2 turned = sense > 0 ? Vec2(firas_gradient.y(), -firas_gradient.x())
                                      : Vec2(-firas_gradient.y(), firas_gradient.x());
        sum.gradient += turned;
      });
  return sum;
}

FieldSample sample_ge_cui(const GeCuiRepulsion& term, const Environment& environment,
                          const ObstacleIndex* index, const Vec2& p) {
  const Vec2 to_goal = p - environment.goal;
  const double distance = to_goal.norm();
  const double n = term.exponent;
  const double factor = std::pow(distance, n);
  // d/dp |p - g|^n = n |p - g|^(n - 2) (p - g), zero at the goal for n > 1 and taken as zero there
  // for any n (the robot has arrived).
  const Vec2 factor_gradient =
      distance > 0.0 ? Vec2(n * std::pow(distance, n - 2.0) * to_goal) : Vec2::Zero();
  return sample_firas(term.weight, term.influence, environment, index, p, factor, factor_gradient);
}

std::optional<FieldSample> sample_navigation(const NavigationFunction& term,
                                             const Environment& environment, const Vec2& p) {
  const Vec2 to_goal = p - environment.goal;
  const double gamma = to_goal.squaredNorm();
  const Vec2 gamma_gradient = 2.0 * to_goal;
  const Vec2 from_bound = p - term.bound.center;
  const double beta_0 = term.bound.radius * term.bound.radius - from_bound.squaredNorm();
  if (beta_0 <= 0.0) return std::nullopt;
  // beta and its gradient as a running product: (f g)' = f' g + f g'.
  double beta = beta_0;
  Vec2 beta_gradient = -2.0 * from_bound;
  for (const Disc& disc : environment.obstacles) {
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

int vortex_sense(const Disc& disc, const Vec2& goal, const Vec2& p) {
  const Vec2 to_goal = goal - disc.center;
  const Vec2 to_robot = p - disc.center;
  // A robot counterclockwise of the line to the goal gets there going clockwise round the
  // obstacle, and the other way round.
  return to_goal.x() * to_robot.y() - to_goal.y() * to_robot.x() >= 0.0 ? 1 : -1;
}

bool touches_any(std::span<const Disc> obstacles, const Vec2& p) {
  return std::any_of(obstacles.begin(), obstacles.end(),
                     [&p](const Disc& disc) { return touches(disc, p); });
}

bool touches_any(const Environment& environment, const Vec2& p) {
  const double r = environment.robot_radius;
  const auto touches_grown = [&](const Disc& disc) { return touches(grown(disc, r), p); };
  const auto touches_polygon = [&](const Polygon& polygon) { return clearance(polygon, p) <= r; };
  return std::any_of(environment.obstacles.begin(), environment.obstacles.end(), touches_grown) ||
         std::any_of(environment.polygons.begin(), environment.polygons.end(), touches_polygon) ||
         (environment.map && environment.map->distances.clearance(p) <= r);
}

double least_clearance(const Environment& environment, const Vec2& p) {
  const double r = environment.robot_radius;
  double least = std::numeric_limits<double>::infinity();
  for (const Disc& disc : environment.obstacles)
    least = std::min(least, clearance(grown(disc, r), p));
  for (const Polygon& polygon : environment.polygons)
    least = std::min(least, clearance(polygon, p) - r);
  if (environment.map) least = std::min(least, environment.map->distances.clearance(p) - r);
  return least;
}

namespace {

/// sample_term() through `index` (null: every obstacle).
std::optional<FieldSample> sample_indexed_term(const PotentialTerm& term,
                                               const Environment& environment,
                                               const ObstacleIndex* index, const Vec2& p,
                                               std::span<const int> vortex_senses) {
  struct Visitor {
    const Environment& environment;
    const ObstacleIndex* index;
    const Vec2& p;
    std::span<const int> vortex_senses;
    std::optional<FieldSample> operator()(const QuadraticAttraction& t) const {
      return sample_quadratic(t, environment, p);
    }
    std::optional<FieldSample> operator()(const ConicAttraction& t) const {
      return sample_conic(t, environment, p);
    }
    std::optional<FieldSample> operator()(const InverseRepulsion& t) const {
      return sample_inverse(t, environment, p);
    }
    std::optional<FieldSample> operator()(const HybridAttraction& t) const {
      return sample_hybrid(t, environment, p);
    }
    std::optional<FieldSample> operator()(const KhatibRepulsion& t) const {
      return sample_firas(t.weight, t.influence, environment, index, p, 1.0, Vec2::Zero());
    }
    std::optional<FieldSample> operator()(const GeCuiRepulsion& t) const {
      return sample_ge_cui(t, environment, index, p);
    }
    std::optional<FieldSample> operator()(const VortexTerm& t) const {
      return sample_vortex(t, environment, index, p, vortex_senses);
    }
    std::optional<FieldSample> operator()(const NavigationFunction& t) const {
      return sample_navigation(t, environment, p);
    }
  };
  return std::visit(Visitor{environment, index, p, vortex_senses}, term);
}

}  // namespace

std::optional<FieldSample> sample_term(const PotentialTerm& term, const Environment& environment,
                                       const Vec2& p, std::span<const int> vortex_senses) {
  return sample_indexed_term(term, environment, nullptr, p, vortex_senses);
}

std::optional<FieldSample> sample(const PotentialField& field, const Vec2& p,
                                  const FieldMemory& memory) {
  const std::vector<Disc>& obstacles = field.environment.obstacles;
  if (memory.index ? touches_any(*memory.index, obstacles, p) : touches_any(obstacles, p)) {
    return std::nullopt;
  }
  FieldSample total;
  for (std::size_t i = 0; i < field.terms.size(); ++i) {
    const std::span<const int> senses = i < memory.vortex_senses.size()
                                            ? std::span<const int>(memory.vortex_senses[i])
                                            : std::span<const int>();
    const std::optional<FieldSample> part =
        sample_indexed_term(field.terms[i], field.environment, memory.index, p, senses);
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
