#pragma once

#include <memory>
#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "apfield/core/obstacle.h"
#include "apfield/core/obstacle_map.h"
#include "apfield/core/vec2.h"

namespace apfield {

class ObstacleIndex;

/// Attraction alpha * |p - g|^2 (the lab's); gradient 2 alpha (p - g).
struct QuadraticAttraction {
  double weight = 1.0;  ///< alpha, >= 0
};

/// Attraction alpha * |p - g|; gradient alpha (p - g)/|p - g|, taken as zero at the goal.
struct ConicAttraction {
  double weight = 1.0;  ///< alpha, >= 0
};

/// Repulsion beta * sum over obstacles of 1/|d|, d the rim vector of each (Environment: from the
/// nearest point of the obstacle to the robot's rim; the lab's for a point robot among discs);
/// gradient -beta * sum d/|d|^3. A map is one obstacle and adds one term, that of its nearest
/// occupied point, not one per occupied cell: a sum over cells would count a wall once per cell
/// and grow with the resolution.
struct InverseRepulsion {
  double weight = 1.0;  ///< beta, >= 0
};

/// Choset et al., Principles of Robot Motion, ch. 4: quadratic within d* of the goal, conic
/// beyond, so that the pull stops growing far away. U = zeta d^2 / 2 for d <= d*,
/// d* zeta d - zeta d*^2 / 2 beyond; continuous with its gradient at d*.
struct HybridAttraction {
  double weight = 1.0;     ///< zeta, >= 0
  double threshold = 1.0;  ///< d*, m, > 0
};

/// Khatib's FIRAS: per obstacle U = eta (1/rho - 1/rho0)^2 / 2 within the influence distance
/// rho0 of its rim and 0 beyond, rho = |d| the length of its rim vector (Environment).
struct KhatibRepulsion {
  double weight = 1.0;     ///< eta, >= 0
  double influence = 1.0;  ///< rho0, m, > 0
};

/// Ge and Cui (IEEE Trans. Robotics and Automation, 2000): FIRAS times |p - g|^n, which vanishes
/// at the goal, so that the goal is the minimum however close an obstacle is (no GNRON). Its
/// gradient has a part towards the goal.
struct GeCuiRepulsion {
  double weight = 1.0;     ///< eta, >= 0
  double influence = 1.0;  ///< rho0, m, > 0
  double exponent = 2.0;   ///< n, > 0
};

/// A circulation round each obstacle: Khatib's FIRAS gradient within the influence distance,
/// turned by 90 degrees, so that -grad U slides the robot round the obstacle instead of holding it
/// in front. The sense is the one that takes the robot round towards the goal on its own side of
/// the line from the obstacle to the goal (clockwise on the line itself), the line drawn from a
/// disc's centre, or from the nearest point of a polygon or of the map. A simulator chooses it
/// once per encounter, when the robot comes within the influence distance, and keeps it in its
/// `FieldMemory` until the robot leaves. Not the gradient of a potential: its value is 0.
struct VortexTerm {
  double weight = 1.0;     ///< eta, >= 0
  double influence = 1.0;  ///< rho0, m, > 0
};

/// The sense a vortex sends a robot at p round an obstacle seen from `anchor` (a disc's centre,
/// the nearest point of a polygon or of the map): +1 clockwise, when cross(goal - anchor,
/// p - anchor) >= 0, -1 counterclockwise.
int vortex_sense(const Vec2& anchor, const Vec2& goal, const Vec2& p);

/// The sense a vortex sends a robot at p round `disc`, seen from its centre.
int vortex_sense(const Disc& disc, const Vec2& goal, const Vec2& p);

/// Rimon and Koditschek's navigation function for a world of discs inside a bounding disc:
/// phi = gamma / (gamma^k + beta)^(1/k), gamma = |p - g|^2, beta the product of
/// beta_0 = R0^2 - |p - c0|^2 and beta_i = |p - c_i|^2 - r_i^2. For k large enough its only
/// minimum is the goal. It is a whole potential: it takes no other terms. U is infinite (no
/// sample) outside the bounding disc. Defined for discs only, each grown by the robot's radius:
/// precondition, an environment without polygons and without a map (the scenario reader refuses
/// the others).
struct NavigationFunction {
  double k = 4.0;  ///< > 0; larger flattens the basins of the obstacles
  Disc bound;      ///< the world's boundary, containing the goal and every obstacle
};

/// One additive term of the potential. New shapes are new alternatives here; the simulator only
/// ever asks for the summed sample.
using PotentialTerm =
    std::variant<QuadraticAttraction, ConicAttraction, InverseRepulsion, HybridAttraction,
                 KhatibRepulsion, GeCuiRepulsion, VortexTerm, NavigationFunction>;

/// Where the robot is going and what it must avoid: what every potential term is evaluated against.
///
/// Its obstacles are numbered discs first, then polygons, then the map (one obstacle, when there
/// is one): the order of the per-obstacle clearances and of a vortex's senses. Every distance to
/// an obstacle is measured from the robot's rim, and each obstacle has a rim vector d that the
/// repulsive terms take, as they take a disc's in the lab:
/// - a disc: grown(disc, robot_radius)'s rim_offset(); a robot of radius 0 gets the lab's bits;
/// - a polygon: d = (p - q)/|p - q| (|p - q| - r), q its nearest_boundary_point(), r the robot's
///   radius; p inside the polygon or |p - q| <= r touches it;
/// - the map: the same with q the nearest occupied point, DistanceMap::nearest(p).point; a
///   clearance <= r touches it (a centre in an obstacle cell has clearance 0).
/// Seen from p, a polygon and the map are thus the disc of radius r round q. Where p touches an
/// obstacle U is infinite and sample() is empty.
struct Environment {
  Vec2 goal = Vec2::Zero();                ///< goal position, m
  std::vector<Disc> obstacles;             ///< discs, any number, possibly none
  std::vector<Polygon> polygons;           ///< any number, possibly none
  std::shared_ptr<const ObstacleMap> map;  ///< null without a map
  double robot_radius = 0.0;               ///< m, >= 0; 0 is the lab's point robot
};

/// The potential U as a sum of weighted terms over one environment.
struct PotentialField {
  Environment environment;
  std::vector<PotentialTerm> terms;  ///< summed in this order
};

/// What a simulator remembers of its run that changes the field the robot feels: the sense each
/// vortex chose round each obstacle on the robot's current encounter with it. A field sampled
/// without memory (a figure's arrows) takes each vortex's sense from the side of the line the point
/// is on.
struct FieldMemory {
  /// per term of the field, in its order (empty for all but vortices), per obstacle: +1 clockwise,
  /// -1 counterclockwise, 0 (or missing) none chosen yet
  std::vector<std::vector<int>> vortex_senses;
  /// The first index->size() discs, grown by the robot's radius (grown_obstacles()), bucketed
  /// (obstacle_index.h), built once per scenario: the terms of finite range and the touch test
  /// then visit only the discs within reach, the same ones in the same order, so the sample is the
  /// same to the bit. Null: every disc is visited. Polygons and the map are always visited.
  const ObstacleIndex* index = nullptr;
};

/// The value of U and its gradient at one point.
struct FieldSample {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
};

/// U and grad U of one term at p; empty when p touches a polygon or the map (U is infinite there),
/// and for the inverse repulsion a disc too.
/// `vortex_senses`: a vortex's chosen senses per obstacle (FieldMemory); other terms ignore it.
std::optional<FieldSample> sample_term(const PotentialTerm& term, const Environment& environment,
                                       const Vec2& p, std::span<const int> vortex_senses = {});

/// U and grad U summed over all terms at p, as a robot with `memory` feels it; empty when p is
/// inside or on an obstacle.
std::optional<FieldSample> sample(const PotentialField& field, const Vec2& p,
                                  const FieldMemory& memory = {});

/// grad U at p alone (what the robots follow); empty when p is inside or on an obstacle.
std::optional<Vec2> gradient(const PotentialField& field, const Vec2& p,
                             const FieldMemory& memory = {});

/// True when p is inside or on the rim of any of the obstacles.
bool touches_any(std::span<const Disc> obstacles, const Vec2& p);

/// The environment's discs grown by its robot's radius, in order: what an ObstacleIndex for it
/// holds (FieldMemory::index, simulate()).
std::vector<Disc> grown_obstacles(const Environment& environment);

/// True when a robot centred at p overlaps or touches any obstacle of the environment (its discs,
/// polygons and map), its rim included, as the Environment's comment says. `index`, when given,
/// holds the first index->size() of grown_obstacles(environment): the same answer, faster.
bool touches_any(const Environment& environment, const Vec2& p,
                 const ObstacleIndex* index = nullptr);

/// The least distance from the rim of a robot centred at p to any obstacle of the environment, m:
/// negative where the robot overlaps a disc or a polygon, at most 0 where its centre is in an
/// obstacle cell of the map; infinite without obstacles. `index` as for touches_any(); the same
/// bits with it or without.
double least_clearance(const Environment& environment, const Vec2& p,
                       const ObstacleIndex* index = nullptr);

}  // namespace apfield
