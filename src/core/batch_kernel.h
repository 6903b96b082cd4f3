#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "apfield/core/simulation.h"

namespace apfield::detail {

/// Robots simulated side by side in one block: a multiple of every vector width, so that each robot
/// always goes through the same vector code whatever block it lands in and however many threads
/// share the work (which keeps batch results independent of the thread count).
inline constexpr std::size_t kLanes = 64;

/// One potential term as the kernel sees it: its kind and its parameters (potential.h), the ones
/// its kind does not use left at 0.
struct KernelTerm {
  enum class Kind { quadratic, conic, hybrid, inverse, khatib, ge_cui, vortex, navigation };
  Kind kind = Kind::quadratic;
  double weight = 1.0;        ///< alpha, beta, zeta or eta
  double threshold = 0.0;     ///< hybrid: d*, m
  double influence = 0.0;     ///< khatib, ge_cui, vortex: rho0, m
  double exponent = 0.0;      ///< ge_cui: n; navigation: k
  double bound_x = 0.0;       ///< navigation: the bounding disc's centre, m
  double bound_y = 0.0;       ///< navigation: the bounding disc's centre, m
  double bound_radius = 0.0;  ///< navigation: the bounding disc's radius, m
  std::size_t vortex = 0;     ///< vortex: which of the kernel's sense memories is this term's
};

/// A polygon as its edges, each from (from_x, from_y) to (to_x, to_y), in the polygon's order.
struct KernelPolygon {
  std::vector<double> from_x, from_y, to_x, to_y;
};

/// The bits of a packed cell (kernel_cell()) that hold its column; its row is above.
inline constexpr int kCellColumnBits = 16;

/// A cell of a map as the kernel stores it: column | row << kCellColumnBits, both below 2^15
/// (kMaxDistanceTransformSide).
inline std::int32_t kernel_cell(std::int32_t column, std::int32_t row) {
  return column | row << kCellColumnBits;
}

/// The bits of one neighbour in KernelMap::candidates: (column step + 1) | (row step + 1) << 2.
inline constexpr int kNeighbourBits = 4;

/// A map's distance map flattened for looking up every lane at once: what DistanceMap::nearest()
/// needs, and the sides of every column's and row's squares as nearest() computes them (so the
/// same to the bit). Per cell, its candidates: the distinct nearest occupied cells of its 3 × 3
/// neighbourhood (clamped into the grid) in the order nearest() meets them (rows, then columns,
/// ascending), the first of each kept, as the neighbours they are the nearest of. Usually 1 to 3
/// of nearest()'s 9; the others are repeats, which never change what it finds. 12 bytes per cell
/// whatever the map (a list of cells would take 4 per candidate, 36 in a solid wall's inside).
struct KernelMap {
  int width = 0;
  int height = 0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 1.0;
  std::vector<std::int32_t> nearest;  ///< per cell (row-major), its nearest, by kernel_cell()
  /// Per cell (row-major): how many candidates it has, in the lowest kNeighbourBits, then their
  /// neighbours, kNeighbourBits each, the last repeated up to the ninth.
  std::vector<std::uint64_t> candidates;
  std::vector<double> column_low, column_high;  ///< per column: its squares' x range, m
  std::vector<double> row_low, row_high;        ///< per row: its squares' y range, m
};

/// The scenario the whole batch shares, flattened into plain arrays.
struct KernelProblem {
  double goal_x = 0.0;
  double goal_y = 0.0;
  std::vector<KernelTerm> terms;
  std::size_t vortices = 0;  ///< how many of the terms are vortices
  std::vector<double> disc_x, disc_y;
  std::vector<double> disc_radius;  ///< grown by the robot's radius
  /// The obstacles measured from their nearest point, which each lane looks up where it is: the
  /// polygons, then the map (the environment's order). Their "outlines", in the kernel's words.
  std::vector<KernelPolygon> polygons;
  std::optional<KernelMap> map;  ///< empty without a map or without an occupied cell in it
  double robot_radius = 0.0;     ///< m: the distance to an outline's nearest point less this
  /// The polygons and the map themselves, for the swept check, which asks swept_collision.h
  /// lane by lane, as simulate() does.
  const Environment* environment = nullptr;
  /// The discs bucketed, when there are enough of them for it to pay: each step then looks at the
  /// discs within reach of the block only, except for the terms of infinite range. Null: at all.
  const ObstacleIndex* index = nullptr;
  /// With the index, its cell lists for the reach the lanes mostly ask at, when built. Null: none.
  const ObstacleIndex::CellLists* cell_lists = nullptr;
  double finite_reach = 0.0;  ///< the largest influence distance of the terms of finite range, m
  std::optional<UnicycleRobot> unicycle;  ///< the unicycle, its controller and limits; empty for
                                          ///< the integrator
  bool escapes = false;  ///< the settings may escape a stall: lanes that would are left to
                         ///< simulate() (LaneBlock::needs_exact)
  SimulationSettings settings;
};

/// How much farther than it needs a lane asks the index for the discs near its state, as a share
/// of the reach: more keeps an answer longer, and puts more discs in every step's sums.
inline constexpr double kListMargin = 0.25;

/// A block of robots as structure of arrays: their states on entry, and on return their final
/// states with everything the outcome and metrics are made from.
struct LaneBlock {
  using Lanes = std::array<double, kLanes>;
  // State: the start on entry, the last state on return.
  Lanes x{}, y{}, speed{}, heading{};
  // Filled by the kernel.
  Lanes status{};  ///< 0 ran every step, 1 collided, 2 diverged, 3 stopped at the goal
  Lanes steps{};   ///< steps taken
  Lanes path_length{}, control_effort{}, turn_effort{};
  Lanes start_angle{}, crossings{};  ///< for the winding around the goal (outcome_detection.h)
  Lanes least_clearance{}, time_near{};
  Lanes first_inside{};  ///< first state index within tolerance, or -1
  Lanes settled_from{}, still_from{};
  Lanes oscillating_from{};  ///< -1 when the trailing windows show progress
  Lanes final_distance{}, final_gradient_norm{};
  Lanes still_steps{};  ///< still steps away from the goal in a row, as simulate() counts them
  Lanes needs_exact{};  ///< 1 where the run would escape a stall: the lane stopped there, and
                        ///< its start must be run by simulate()
};

/// Runs the block's robots through every step, each lane exactly as simulate() would (up to
/// floating-point rounding). Up to three builds of the same code, each with glibc's vector maths
/// for its instruction set where glibc has them: the compiler's default target, and on x86-64
/// with APFIELD_SIMD (src/CMakeLists.txt) AVX2 and AVX-512 (x86-64-v4) too.
void run_lanes_baseline(const KernelProblem& problem, LaneBlock& block);
/// The AVX2 build; defined only when APFIELD_SIMD is on.
void run_lanes_avx2(const KernelProblem& problem, LaneBlock& block);
/// The x86-64-v4 build; defined only when APFIELD_SIMD is on.
void run_lanes_avx512(const KernelProblem& problem, LaneBlock& block);

}  // namespace apfield::detail
