#pragma once

#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "apfield/obstacle.h"
#include "apfield/vec2.h"

namespace apfield {

/// Attraction alpha * |p - g|^2 (the lab's); gradient 2 alpha (p - g).
struct QuadraticAttraction {
  double weight = 1.0;  ///< alpha, >= 0
};

/// Attraction alpha * |p - g|; gradient alpha (p - g)/|p - g|, taken as zero at the goal.
struct ConicAttraction {
  double weight = 1.0;  ///< alpha, >= 0
};

/// Repulsion beta * sum over obstacles of 1/|d|, d the vector from the nearest point of the rim
/// to the robot (the lab's); gradient -beta * sum d/|d|^3.
struct InverseRepulsion {
  double weight = 1.0;  ///< beta, >= 0
};

/// One additive term of the potential. New shapes (influence distances, goal-distance factors)
/// are new alternatives here; the simulator only ever asks for the summed sample.
using PotentialTerm = std::variant<QuadraticAttraction, ConicAttraction, InverseRepulsion>;

/// Where the robot is going and what it must avoid: what every potential term is evaluated against.
struct Environment {
  Vec2 goal = Vec2::Zero();     ///< goal position, m
  std::vector<Disc> obstacles;  ///< any number, possibly none
};

/// The potential U as a sum of weighted terms over one environment.
struct PotentialField {
  Environment environment;
  std::vector<PotentialTerm> terms;  ///< summed in this order
};

/// The value of U and its gradient at one point.
struct FieldSample {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
};

/// U and grad U of one term at p; empty when p is inside or on an obstacle (U is infinite there).
std::optional<FieldSample> sample_term(const PotentialTerm& term, const Environment& environment,
                                       const Vec2& p);

/// U and grad U summed over all terms at p; empty when p is inside or on an obstacle.
std::optional<FieldSample> sample(const PotentialField& field, const Vec2& p);

/// grad U at p alone (what the robots follow); empty when p is inside or on an obstacle.
std::optional<Vec2> gradient(const PotentialField& field, const Vec2& p);

/// True when p is inside or on the rim of any of the obstacles.
bool touches_any(std::span<const Disc> obstacles, const Vec2& p);

}  // namespace apfield
