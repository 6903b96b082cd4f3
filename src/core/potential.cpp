#include "apfield/potential.h"

#include <algorithm>

namespace apfield {
namespace {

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

}  // namespace

bool touches_any(std::span<const Disc> obstacles, const Vec2& p) {
  return std::any_of(obstacles.begin(), obstacles.end(),
                     [&p](const Disc& disc) { return touches(disc, p); });
}

std::optional<FieldSample> sample_term(const PotentialTerm& term, const Environment& environment,
                                       const Vec2& p) {
  struct Visitor {
    const Environment& environment;
    const Vec2& p;
    std::optional<FieldSample> operator()(const QuadraticAttraction& t) const {
      return sample_quadratic(t, environment, p);
    }
    std::optional<FieldSample> operator()(const ConicAttraction& t) const {
      return sample_conic(t, environment, p);
    }
    std::optional<FieldSample> operator()(const InverseRepulsion& t) const {
      return sample_inverse(t, environment, p);
    }
  };
  return std::visit(Visitor{environment, p}, term);
}

std::optional<FieldSample> sample(const PotentialField& field, const Vec2& p) {
  if (touches_any(field.environment.obstacles, p)) return std::nullopt;
  FieldSample total;
  for (const PotentialTerm& term : field.terms) {
    const std::optional<FieldSample> part = sample_term(term, field.environment, p);
    if (!part) return std::nullopt;
    total.value += part->value;
    total.gradient += part->gradient;
  }
  return total;
}

std::optional<Vec2> gradient(const PotentialField& field, const Vec2& p) {
  const std::optional<FieldSample> total = sample(field, p);
  if (!total) return std::nullopt;
  return total->gradient;
}

}  // namespace apfield
