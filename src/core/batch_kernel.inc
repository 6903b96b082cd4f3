// The batch kernel's body, compiled once per instruction set: batch_kernel_baseline.cpp and
// batch_kernel_avx2.cpp define APFIELD_KERNEL_NAME and include this file. Each loop over lanes is
// kept simple enough for GCC to vectorise, calling glibc's vector cos, sin and atan2 (libmvec).
// The formulas follow potential.cpp, robot.cpp and simulation.cpp operation for operation; only
// the compiler's fast-math reassociation tells the two apart, in the last bits.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

#include "batch_kernel.h"

#include "apfield/core/outcome_detection.h"
#include "apfield/core/swept_collision.h"

namespace apfield::detail {
namespace {

using Lanes = LaneBlock::Lanes;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// 1.0 in every lane: every lane counts.
constexpr Lanes kEveryLane = [] {
  Lanes every{};
  every.fill(1.0);
  return every;
}();

/// |p - g| as Eigen's norm computes it.
inline double distance_between(double x, double y, double gx, double gy) {
  const double dx = x - gx;
  const double dy = y - gy;
  return std::sqrt(dx * dx + dy * dy);
}

/// 1 when `value` is neither NaN nor infinite, else 0. Fast-math may assume away NaN and infinity
/// in arithmetic tests; the bits cannot lie.
inline unsigned finite_bit(double value) {
  constexpr std::uint64_t exponent = 0x7ff0000000000000ULL;
  return (std::bit_cast<std::uint64_t>(value) & exponent) != exponent ? 1u : 0u;
}

/// Whether every one of `values` is finite, their bits joined with a bitwise & (see below).
template <typename... Doubles>
inline bool all_finite_bits(Doubles... values) {
  return (... & finite_bit(values)) != 0u;
}

/// The lanes in groups of this many neighbours (the starts are in Z order), a vector register's
/// worth with AVX-512: a disc near a few lanes is summed over their groups only.
constexpr std::size_t kGroup = 8;
constexpr std::size_t kGroups = kLanes / kGroup;
static_assert(kGroups <= 8, "a group mask is one byte");
/// Every group.
constexpr std::uint8_t kEveryGroup = 0xff;

/// The group of lane i, as a bit of a group mask.
inline std::uint8_t group_bit(std::size_t i) {
  return static_cast<std::uint8_t>(1u << (i / kGroup));
}

/// Calls visit(count, span) for the spans of lanes the groups of `groups` cover, lanes span * count
/// to (span + 1) * count, `count` a std::integral_constant: the whole block in one span when every
/// group is near (one loop over 64 lanes is faster than eight over eight, as a map without an index
/// always has it), else each group near. Written so, GCC knows each span's loop is whole vectors.
template <typename Visit>
inline void for_each_lane_span(std::uint8_t groups, Visit visit) {
  if (groups == kEveryGroup) {
    visit(std::integral_constant<std::size_t, kLanes>{}, std::size_t{0});
    return;
  }
  for (std::size_t g = 0; g < kGroups; ++g) {
    if ((groups >> g & 1u) != 0) visit(std::integral_constant<std::size_t, kGroup>{}, g);
  }
}

/// The discs that the clearances and the terms of finite range look at this step, in ascending
/// order of their index in the problem, gathered into arrays of their own, with the groups of
/// lanes each may be within reach of: a disc is farther than the reach from every lane of the
/// other groups, so there it changes no sum and no least clearance that is kept.
struct NearDiscs {
  std::vector<std::uint32_t> index;
  std::vector<double> x, y, radius;
  std::vector<std::uint8_t> groups;

  /// The discs of `problem` that `index` lists, with their groups, or all of them, near every
  /// group, without `index`.
  void gather(const KernelProblem& problem, const std::vector<std::uint32_t>* listed,
              const std::vector<std::uint8_t>* listed_groups) {
    if (listed) {
      index = *listed;
    } else {
      index.clear();
      for (std::size_t d = 0; d < problem.disc_x.size(); ++d) {
        index.push_back(static_cast<std::uint32_t>(d));
      }
    }
    if (listed_groups) {
      groups = *listed_groups;
    } else {
      groups.assign(index.size(), kEveryGroup);
    }
    x.resize(index.size());
    y.resize(index.size());
    radius.resize(index.size());
    for (std::size_t d = 0; d < index.size(); ++d) {
      x[d] = problem.disc_x[index[d]];
      y[d] = problem.disc_y[index[d]];
      radius[d] = problem.disc_radius[index[d]];
    }
  }

  /// Puts disc `disc` of `problem` at position `at`, near no group yet.
  void insert(const KernelProblem& problem, std::size_t at, std::uint32_t disc) {
    const auto offset = static_cast<std::ptrdiff_t>(at);
    index.insert(index.begin() + offset, disc);
    x.insert(x.begin() + offset, problem.disc_x[disc]);
    y.insert(y.begin() + offset, problem.disc_y[disc]);
    radius.insert(radius.begin() + offset, problem.disc_radius[disc]);
    groups.insert(groups.begin() + offset, std::uint8_t{0});
  }

  /// Takes out the disc at position `at`.
  void erase(std::size_t at) {
    const auto offset = static_cast<std::ptrdiff_t>(at);
    index.erase(index.begin() + offset);
    x.erase(x.begin() + offset);
    y.erase(y.begin() + offset);
    radius.erase(radius.begin() + offset);
    groups.erase(groups.begin() + offset);
  }

  /// The position of disc `disc`, or of the first disc after it: a binary search without branches
  /// (a select per halving), since which half holds the disc is a coin toss.
  std::size_t position(std::uint32_t disc) const {
    if (index.empty()) return 0;
    const std::uint32_t* base = index.data();
    for (std::size_t n = index.size(); n > 1; n -= n / 2) {
      base = base[n / 2] < disc ? base + n / 2 : base;
    }
    return static_cast<std::size_t>(base - index.data()) + (*base < disc ? 1u : 0u);
  }
};

/// Each lane's sense round each near disc on its current encounter, for one vortex term: +1
/// clockwise, -1 counterclockwise, 0 none chosen (simulation.cpp's FieldMemory). `discs` lists
/// the discs near the lanes' states when the senses were recorded, in ascending order, `senses`
/// holds their lanes: a disc that is not listed has no sense chosen on any lane.
struct VortexMemory {
  std::vector<std::uint32_t> discs;
  std::vector<std::array<std::int8_t, kLanes>> senses;
  std::vector<std::array<std::int8_t, kLanes>> outline_senses;  ///< per outline, every lane's
};

/// Where every lane's position lies from each outline (the polygons, then the map: the obstacles
/// whose distance is measured from their nearest point, which each lane looks up where it is):
/// that point, and whether the position is inside (a polygon; a map's cells give a distance of 0).
struct OutlinesAtLanes {
  std::vector<Lanes> x, y, inside;

  explicit OutlinesAtLanes(const KernelProblem& problem)
      : x(outline_count(problem)), y(x.size()), inside(x.size()) {}

  static std::size_t outline_count(const KernelProblem& problem) {
    return problem.polygons.size() + (problem.map ? 1 : 0);
  }
};

/// The nearest point of the polygon's boundary to every lane, as nearest_boundary_point() finds
/// it (the first edge of the least distance), and whether the lane is inside: encloses()'s
/// crossings of the ray towards +x. A point on the boundary may count as outside here, where
/// encloses() says inside: its distance is 0 either way, which touches the robot's rim.
void locate_on_polygon(const KernelPolygon& polygon, const Lanes& x, const Lanes& y, Lanes& qx,
                       Lanes& qy, Lanes& inside) {
  Lanes best;
  best.fill(kInfinity);
  inside.fill(0.0);
  for (std::size_t e = 0; e < polygon.from_x.size(); ++e) {
    const double ax = polygon.from_x[e];
    const double ay = polygon.from_y[e];
    const double bx = polygon.to_x[e];
    const double by = polygon.to_y[e];
    const double along_x = bx - ax;
    const double along_y = by - ay;
    const double length_squared = along_x * along_x + along_y * along_y;
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double projection = ((x[i] - ax) * along_x + (y[i] - ay) * along_y) / length_squared;
      const double t = std::clamp(projection, 0.0, 1.0);
      const double px = ax + t * along_x;
      const double py = ay + t * along_y;
      const double dx = x[i] - px;
      const double dy = y[i] - py;
      const double squared = dx * dx + dy * dy;
      const bool nearer = squared < best[i];
      best[i] = nearer ? squared : best[i];
      qx[i] = nearer ? px : qx[i];
      qy[i] = nearer ? py : qy[i];
      const bool straddles = (ay > y[i]) != (by > y[i]);
      const double x_cross = ax + (y[i] - ay) / (by - ay) * along_x;
      const bool crosses = straddles & (x[i] < x_cross);
      inside[i] = crosses ? 1.0 - inside[i] : inside[i];
    }
  }
}

/// The cell of the map's grid that `coordinate` lies in along one axis, clamped into the grid, as
/// DistanceMap::cell_of() finds it.
inline std::int32_t cell_along(double coordinate, double origin, double resolution,
                               std::int32_t cells) {
  const double position = std::floor((coordinate - origin) / resolution);
  const double last = static_cast<double>(cells - 1);
  return position >= 0.0 ? static_cast<std::int32_t>(std::min(position, last)) : 0;
}

/// std::clamp(value, low, high) on values: std::clamp selects between references, a select of
/// addresses that GCC does not vectorise when they are gathered.
inline double clamped(double value, double low, double high) {
  return value < low ? low : high < value ? high : value;
}

/// One candidate of DistanceMap::nearest(): the point of an occupied cell's square nearest
/// (x, y), its distance, and the cell's index (as a double, exactly).
struct MapCandidate {
  double x, y, clearance, cell;
};

/// The candidate of the occupied cell in `column` and `row` of `map` seen from (x, y).
inline MapCandidate map_candidate(const KernelMap& map, double x, double y, std::int64_t column,
                                  std::int64_t row) {
  const double px = clamped(x, map.column_low.data()[column], map.column_high.data()[column]);
  const double py = clamped(y, map.row_low.data()[row], map.row_high.data()[row]);
  const double dx = x - px;
  const double dy = y - py;
  return {.x = px,
          .y = py,
          .clearance = std::sqrt(dx * dx + dy * dy),
          .cell = static_cast<double>(row * map.width + column)};
}

/// The nearest occupied point of the map to every lane, as DistanceMap::nearest() finds it: of
/// the nearest occupied cells of the lane's cell and its eight neighbours, the one whose square is
/// nearest, on a tie the least index. A neighbour off the grid is taken as the edge cell it is
/// clamped to, which nearest() looks at anyway. It looks at the cell's candidates (KernelMap), the
/// distinct ones of those nine in nearest()'s order, as many rounds as the lane with the most of
/// the `counted` lanes (nonzero) has; a lane with fewer repeats its last, which changes nothing.
/// The other lanes, whose points are not used, may get a candidate that is not the nearest: those
/// stopped inside a wall, whose neighbourhoods are nine occupied cells, then cost no more rounds.
/// Each loop does one thing and the first candidate is taken as it is (as nearest() takes it, NaN
/// included), so that GCC vectorises the look-ups into gathers.
void locate_on_map(const KernelMap& map, const Lanes& x, const Lanes& y, const Lanes& counted,
                   Lanes& qx, Lanes& qy) {
  using Indices = std::array<std::int64_t, kLanes>;
  constexpr std::uint64_t neighbour_mask = (1u << kNeighbourBits) - 1;
  const std::int32_t width = map.width;
  const std::int32_t height = map.height;
  std::array<std::int32_t, kLanes> home_column, home_row;
  std::array<std::uint64_t, kLanes> candidates;
  std::uint64_t rounds = 0;
  for (std::size_t i = 0; i < kLanes; ++i) {
    home_column[i] = cell_along(x[i], map.origin_x, map.resolution, width);
    home_row[i] = cell_along(y[i], map.origin_y, map.resolution, height);
    candidates[i] =
        map.candidates.data()[static_cast<std::size_t>(home_row[i] * width + home_column[i])];
    const bool counts = counted[i] != 0.0;
    rounds = counts ? std::max(rounds, candidates[i] & neighbour_mask) : rounds;
  }
  Indices column, row;
  const auto candidate_of_lanes = [&](std::uint64_t round) {
    const std::uint64_t shift = std::uint64_t{kNeighbourBits} * (round + 1);
    for (std::size_t i = 0; i < kLanes; ++i) {
      const auto neighbour = static_cast<std::int32_t>((candidates[i] >> shift) & neighbour_mask);
      const std::int32_t r = std::clamp(home_row[i] + (neighbour >> 2) - 1, 0, height - 1);
      const std::int32_t c = std::clamp(home_column[i] + (neighbour & 3) - 1, 0, width - 1);
      const std::int32_t packed = map.nearest.data()[static_cast<std::size_t>(r * width + c)];
      column[i] = packed & ((1 << kCellColumnBits) - 1);
      row[i] = packed >> kCellColumnBits;
    }
  };
  // Held here, not in qx and qy, which might alias the tables: GCC vectorises no gather then.
  Lanes best, best_cell, best_x, best_y;
  candidate_of_lanes(0);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const MapCandidate candidate = map_candidate(map, x[i], y[i], column[i], row[i]);
    best[i] = candidate.clearance;
    best_cell[i] = candidate.cell;
    best_x[i] = candidate.x;
    best_y[i] = candidate.y;
  }
  for (std::uint64_t round = 1; round < rounds; ++round) {
    candidate_of_lanes(round);
    for (std::size_t i = 0; i < kLanes; ++i) {
      const MapCandidate candidate = map_candidate(map, x[i], y[i], column[i], row[i]);
      const bool nearer = candidate.clearance < best[i];
      const bool tied = candidate.clearance == best[i];
      const bool lower = candidate.cell < best_cell[i];
      const bool tied_lower = tied & lower;
      const bool taken = nearer | tied_lower;
      best[i] = taken ? candidate.clearance : best[i];
      best_cell[i] = taken ? candidate.cell : best_cell[i];
      best_x[i] = taken ? candidate.x : best_x[i];
      best_y[i] = taken ? candidate.y : best_y[i];
    }
  }
  qx = best_x;
  qy = best_y;
}

/// Every outline's nearest point to the position (x, y) of every lane that is `counted` (nonzero):
/// the others get a point of the outline that need not be the nearest.
void locate_outlines(const KernelProblem& problem, const Lanes& x, const Lanes& y,
                     const Lanes& counted, OutlinesAtLanes& outlines) {
  for (std::size_t o = 0; o < problem.polygons.size(); ++o) {
    locate_on_polygon(problem.polygons[o], x, y, outlines.x[o], outlines.y[o], outlines.inside[o]);
  }
  if (problem.map) {
    const std::size_t o = problem.polygons.size();
    locate_on_map(*problem.map, x, y, counted, outlines.x[o], outlines.y[o]);
    outlines.inside[o].fill(0.0);
  }
}

/// grad U, the least clearance and whether the point touches a disc, at every lane's position;
/// `infinite` where U is: the point touches a disc, or lies outside a navigation function's bound.
struct FieldAtLanes {
  Lanes gradient_x, gradient_y, least_clearance, touching, infinite;
};

/// The clearances of the lanes of span `span` of `kCount` lanes to the disc at (cx, cy) of radius r
/// joined to those in `out`.
template <std::size_t kCount>
void add_clearances_to(double cx, double cy, double r, const Lanes& x, const Lanes& y,
                       std::size_t span, FieldAtLanes& out) {
  for (std::size_t i = span * kCount; i < (span + 1) * kCount; ++i) {
    const double vx = x[i] - cx;
    const double vy = y[i] - cy;
    const double squared = vx * vx + vy * vy;
    out.least_clearance[i] = std::min(out.least_clearance[i], std::sqrt(squared) - r);
    out.touching[i] = squared <= r * r ? 1.0 : out.touching[i];
  }
}

/// The clearance of every lane to every near disc: the least of them, and whether one is touched.
void clearances_at_lanes(const NearDiscs& near, const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    out.least_clearance[i] = kInfinity;
    out.touching[i] = 0.0;
  }
  for (std::size_t d = 0; d < near.index.size(); ++d) {
    for_each_lane_span(near.groups[d], [&](auto count, std::size_t span) {
      add_clearances_to<decltype(count)::value>(near.x[d], near.y[d], near.radius[d], x, y, span,
                                                out);
    });
  }
}

/// The lanes' clearances to every outline joined to those in `out`: the distance to its nearest
/// point, negative inside a polygon, less the robot's radius; touching where that is <= 0.
void outline_clearances(const KernelProblem& problem, const OutlinesAtLanes& outlines,
                        const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  const double r = problem.robot_radius;
  for (std::size_t o = 0; o < outlines.x.size(); ++o) {
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = x[i] - outlines.x[o][i];
      const double vy = y[i] - outlines.y[o][i];
      const double distance = std::sqrt(vx * vx + vy * vy);
      const bool inside = outlines.inside[o][i] != 0.0;
      const double clearance = (inside ? -distance : distance) - r;
      out.least_clearance[i] = std::min(out.least_clearance[i], clearance);
      const bool within_radius = distance <= r;
      const bool touches = inside | within_radius;
      out.touching[i] = touches ? 1.0 : out.touching[i];
    }
  }
}

/// The box round the lanes of `lanes` (nonzero), or an empty (NaN) box when there are none.
Box lanes_box(const Lanes& x, const Lanes& y, const Lanes& lanes) {
  double x_min = kInfinity, y_min = kInfinity, x_max = -kInfinity, y_max = -kInfinity;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool in = lanes[i] != 0.0;
    const bool left = x[i] < x_min;
    const bool below = y[i] < y_min;
    const bool right = x[i] > x_max;
    const bool above = y[i] > y_max;
    x_min = (in & left) ? x[i] : x_min;
    y_min = (in & below) ? y[i] : y_min;
    x_max = (in & right) ? x[i] : x_max;
    y_max = (in & above) ? y[i] : y_max;
  }
  if (!(x_min <= x_max && y_min <= y_max)) {
    const double none = std::numeric_limits<double>::quiet_NaN();
    return {.x_min = none, .y_min = none, .x_max = none, .y_max = none};
  }
  return {.x_min = x_min, .y_min = y_min, .x_max = x_max, .y_max = y_max};
}

/// The box round both boxes, either of which may be empty (NaN).
Box joined(const Box& a, const Box& b) {
  if (!(a.x_min <= a.x_max)) return b;
  if (!(b.x_min <= b.x_max)) return a;
  return {.x_min = std::min(a.x_min, b.x_min),
          .y_min = std::min(a.y_min, b.y_min),
          .x_max = std::max(a.x_max, b.x_max),
          .y_max = std::max(a.y_max, b.y_max)};
}

/// What gather_near() and reachable_discs() work in, kept from one gathering to the next.
struct GatherScratch {
  std::vector<std::uint32_t> candidates;       ///< the index's answers for each lane, joined
  std::vector<std::uint8_t> candidate_groups;  ///< the group of the lane that got each
  std::vector<std::uint32_t> found;            ///< each disc once, ascending
  std::vector<std::uint8_t> found_groups;      ///< the groups each disc of `found` is near
  std::vector<std::uint8_t> groups_of;         ///< per disc of the problem; 0 between gatherings

  /// Joins to `candidates` the discs `index` finds within `reach` of the box from (x0, y0) to
  /// (x1, y1), for lane i.
  void ask(const ObstacleIndex& index, double x0, double y0, double x1, double y1, double reach,
           std::size_t i) {
    const Box box{.x_min = std::min(x0, x1),
                  .y_min = std::min(y0, y1),
                  .x_max = std::max(x0, x1),
                  .y_max = std::max(y0, y1)};
    index.append_near(box, reach, candidates);
    candidate_groups.resize(candidates.size(), group_bit(i));
  }

  /// Sets `found` to the discs of `candidates`, each once, ascending, with the groups that got
  /// them: a disc is kept the first time it comes, and only those few are sorted, where the lanes'
  /// answers, which mostly repeat one another, would take most of a sort's time.
  void keep_each_once(std::size_t discs) {
    groups_of.resize(discs);
    found.clear();
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      std::uint8_t& groups = groups_of[candidates[k]];
      if (groups == 0) found.push_back(candidates[k]);
      groups |= candidate_groups[k];
    }
    std::sort(found.begin(), found.end());
    found_groups.resize(found.size());
    for (std::size_t j = 0; j < found.size(); ++j) {
      found_groups[j] = groups_of[found[j]];
      groups_of[found[j]] = 0;
    }
  }
};

/// Gathers into `near` the discs that may be within `reach` of the lanes of `lanes` (nonzero), each
/// lane the box from (x0, y0) to (x1, y1): a segment's, or a point's where the two are the same;
/// every disc without an index. Lanes close together ask the index once, for the box round them
/// all; lanes spread wide (some flung far off by a steep field) ask once each, or the box would
/// hold most of the discs.
void gather_near(const KernelProblem& problem, const Lanes& x0, const Lanes& y0, const Lanes& x1,
                 const Lanes& y1, const Lanes& lanes, double reach, GatherScratch& scratch,
                 NearDiscs& near) {
  if (!problem.index) {
    if (near.index.size() != problem.disc_x.size()) near.gather(problem, nullptr, nullptr);
    return;
  }
  const ObstacleIndex& index = *problem.index;
  const Box box = joined(lanes_box(x0, y0, lanes), lanes_box(x1, y1, lanes));
  if (index.cells_near(box, reach) <= kLanes) {
    index.near(box, reach, scratch.found);
    near.gather(problem, &scratch.found, nullptr);
    return;
  }
  scratch.candidates.clear();
  scratch.candidate_groups.clear();
  for (std::size_t i = 0; i < kLanes; ++i) {
    if (lanes[i] != 0.0) scratch.ask(index, x0[i], y0[i], x1[i], y1[i], reach, i);
  }
  scratch.keep_each_once(index.size());
  near.gather(problem, &scratch.found, &scratch.found_groups);
}

/// The same for the points (x, y) of the lanes.
void gather_near(const KernelProblem& problem, const Lanes& x, const Lanes& y, const Lanes& lanes,
                 double reach, GatherScratch& scratch, NearDiscs& near) {
  gather_near(problem, x, y, x, y, lanes, reach, scratch, near);
}

/// Each lane's answer from the index when it last asked alone, for the lanes' states, and their
/// union, kept as lanes ask again: a disc within `reach` of a point within `reach[i]` - `reach` of
/// where lane i asked is within `reach[i]` of where it asked, so the answer holds it (the index's
/// slack covers the rounding). Lanes move a centimetre or so a step: asking for a little more than
/// they need, they ask again only every few steps, and the union changes by their answers only.
struct LaneLists {
  Lanes x{}, y{};                                        ///< where each lane asked
  Lanes reach{};                                         ///< how far: -1 until it asks
  std::array<std::vector<std::uint32_t>, kLanes> discs;  ///< each lane's answer, ascending, once
  std::array<bool, kLanes> counted{};                    ///< whether the union holds lane i's
  /// Per disc of the union, position by position, how many counted lanes of each group hold it.
  std::vector<std::array<std::uint8_t, kGroups>> holders;
  std::vector<std::uint32_t> answer;  ///< a lane's new answer, before replace() swaps it in
  /// Whether forget() was called since the union last held the lanes' answers.
  bool forgotten = false;

  LaneLists() { reach.fill(-1.0); }

  /// Makes the union hold no lane's answer, for `near` filled otherwise: the answers themselves
  /// are kept, and count again when the lanes next ask alone.
  void forget() {
    counted.fill(false);
    holders.clear();
    forgotten = true;
  }

  /// Adds lane i's answer to the union `near`.
  void count(const KernelProblem& problem, std::size_t i, NearDiscs& near) {
    for (const std::uint32_t disc : discs[i]) hold(problem, i, disc, near);
    counted[i] = true;
  }

  /// Takes lane i's answer out of the union `near`.
  void uncount(std::size_t i, NearDiscs& near) {
    for (const std::uint32_t disc : discs[i]) release(i, disc, near);
    counted[i] = false;
  }

  /// Makes `answer` lane i's (and leaves its old one there): only the discs that come or go change
  /// the union, since a lane asking again mostly gets the same few discs.
  void replace(const KernelProblem& problem, std::size_t i, NearDiscs& near) {
    if (counted[i]) {
      const std::vector<std::uint32_t>& old = discs[i];
      std::size_t a = 0;
      std::size_t b = 0;
      while (a < old.size() || b < answer.size()) {
        const bool gone = b == answer.size() || (a < old.size() && old[a] < answer[b]);
        const bool come = a == old.size() || (b < answer.size() && answer[b] < old[a]);
        if (gone) {
          release(i, old[a++], near);
        } else if (come) {
          hold(problem, i, answer[b++], near);
        } else {
          ++a;
          ++b;
        }
      }
    }
    discs[i].swap(answer);
    if (!counted[i]) count(problem, i, near);
  }

 private:
  /// One more lane of lane i's group holds `disc`.
  void hold(const KernelProblem& problem, std::size_t i, std::uint32_t disc, NearDiscs& near) {
    const std::size_t at = near.position(disc);
    if (at == near.index.size() || near.index[at] != disc) {
      near.insert(problem, at, disc);
      holders.insert(holders.begin() + static_cast<std::ptrdiff_t>(at),
                     std::array<std::uint8_t, kGroups>{});
    }
    ++holders[at][i / kGroup];
    near.groups[at] |= group_bit(i);
  }

  /// One lane fewer of lane i's group holds `disc`.
  void release(std::size_t i, std::uint32_t disc, NearDiscs& near) {
    const std::size_t at = near.position(disc);
    if (--holders[at][i / kGroup] == 0) {
      near.groups[at] = static_cast<std::uint8_t>(near.groups[at] & ~group_bit(i));
    }
    if (near.groups[at] == 0) {
      near.erase(at);
      holders.erase(holders.begin() + static_cast<std::ptrdiff_t>(at));
    }
  }
};

/// Makes `near` the union of the lists of the lanes of `lanes` (nonzero), which hold the discs that
/// may be within `reach[i]` of lane i's state (x, y): the lanes that have moved out of their lists
/// or need much less ask the index again. Every lane asks on its own: a block's lanes are spread
/// over metres, each needing a few discs; the box round them would hold tens. `near` holds what
/// `lists` put in it, or after lists.forget() what was gathered instead, which is dropped first.
void gather_state_discs(const KernelProblem& problem, const Lanes& x, const Lanes& y,
                        const Lanes& lanes, const Lanes& reach, NearDiscs& near, LaneLists& lists) {
  const ObstacleIndex& index = *problem.index;
  if (lists.forgotten) {  // `near` holds other discs: empty it for the lanes' answers
    lists.answer.clear();
    near.gather(problem, &lists.answer, nullptr);
    lists.forgotten = false;
  }
  std::vector<std::uint32_t>& answer = lists.answer;  // filled for replace()
  Lanes asks;  // in a loop of its own, which GCC vectorises: most lanes keep their lists
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double moved = distance_between(x[i], y[i], lists.x[i], lists.y[i]);
    const bool holds = moved + reach[i] <= lists.reach[i];
    const bool wide = lists.reach[i] > reach[i] * (1.0 + 2.0 * kListMargin);
    asks[i] = (!holds | wide) ? 1.0 : 0.0;
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    if (lanes[i] == 0.0) {
      if (lists.counted[i]) lists.uncount(i, near);
      continue;
    }
    if (asks[i] != 0.0) {
      lists.x[i] = x[i];
      lists.y[i] = y[i];
      lists.reach[i] = reach[i] * (1.0 + kListMargin);
      if (problem.cell_lists) {
        index.near(*problem.cell_lists, Vec2(x[i], y[i]), lists.reach[i], answer);
      } else {
        index.near(Vec2(x[i], y[i]), lists.reach[i], answer);
      }
      lists.replace(problem, i, near);
    } else if (!lists.counted[i]) {
      lists.count(problem, i, near);
    }
  }
}

/// gather_field_discs() where some lane of `lanes` has no least clearance yet (its first state, or
/// every state with the step cap, which needs each lane's nearest disc): the reach doubles from
/// `terms` until each lane has a disc within it or its least clearance is within it. The block
/// asks together, at one reach, where the lanes' lists would each ask again at every doubling;
/// `lists` forget their union, which `near` no longer holds. Returns the reach gathered.
double gather_first_discs(const KernelProblem& problem, const Lanes& x, const Lanes& y,
                          const Lanes& lanes, const Lanes& least, double terms,
                          GatherScratch& scratch, NearDiscs& near, LaneLists& lists) {
  lists.forget();
  for (double reach = terms;; reach = 2.0 * reach + 1.0) {
    gather_near(problem, x, y, lanes, reach, scratch, near);
    if (near.index.size() == problem.disc_x.size()) return reach;
    FieldAtLanes field;
    clearances_at_lanes(near, x, y, field);
    bool resolved = true;
    for (std::size_t i = 0; i < kLanes; ++i) {
      const bool in = lanes[i] != 0.0;
      const bool unknown = least[i] > reach;
      const bool found = field.least_clearance[i] <= reach;
      resolved = resolved & !(in & unknown & !found);
    }
    if (resolved) return reach;
  }
}

/// Gathers into `near` every disc that the field at the lanes of `lanes` (nonzero) needs: those
/// within the reach of the terms of finite range, and those that can be the least clearance where
/// it still counts: below the lane's `least` clearance so far or below the safety distance. A disc
/// left out is farther than all of that from every lane, so it changes no sum and no least
/// clearance that is kept. Where `least` is infinite (a lane's first state) the reach doubles
/// until each such lane has a disc within it. Returns the least reach gathered for a lane of
/// `lanes`: infinite without an index, which leaves every disc in `near`.
double gather_field_discs(const KernelProblem& problem, const Lanes& x, const Lanes& y,
                          const Lanes& lanes, const Lanes& least, GatherScratch& scratch,
                          NearDiscs& near, LaneLists& lists) {
  if (!problem.index) {  // every disc, whatever the reach: gathered once, on the first step
    gather_near(problem, x, y, lanes, 0.0, scratch, near);
    return kInfinity;
  }
  // Each lane's own reach: the terms' and the safety distance, or its least clearance so far when
  // larger.
  const double terms = std::max(problem.finite_reach, problem.settings.safety_distance);
  bool unknown = false;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool in = lanes[i] != 0.0;
    unknown = unknown | (in & (least[i] == kInfinity));
  }
  if (unknown) return gather_first_discs(problem, x, y, lanes, least, terms, scratch, near, lists);
  Lanes lane_reach;
  double least_reach = kInfinity;
  for (std::size_t i = 0; i < kLanes; ++i) {
    lane_reach[i] = std::max(terms, least[i]);
    least_reach = lanes[i] != 0.0 ? std::min(least_reach, lane_reach[i]) : least_reach;
  }
  gather_state_discs(problem, x, y, lanes, lane_reach, near, lists);
  return least_reach;
}

/// The sense a vortex sends a robot at (x, y) round the disc at (cx, cy) when none is recorded,
/// as vortex_sense() chooses it, for the goal at (goal_x, goal_y).
inline double side_sense(double goal_x, double goal_y, double cx, double cy, double x, double y) {
  const double to_goal_x = goal_x - cx;
  const double to_goal_y = goal_y - cy;
  return to_goal_x * (y - cy) - to_goal_y * (x - cx) >= 0.0 ? 1.0 : -1.0;
}

/// An obstacle as the lanes see it: the point its distance is measured from, the same for every
/// lane (a disc's centre) or each lane's own (an outline's nearest point), and the radius that
/// distance loses to the rim (a disc's grown by the robot's, or the robot's alone).
struct DiscAnchor {
  double center_x, center_y, radius;
  double x(std::size_t) const { return center_x; }
  double y(std::size_t) const { return center_y; }
};

/// See DiscAnchor.
struct OutlineAnchor {
  const Lanes& point_x;
  const Lanes& point_y;
  double radius;
  double x(std::size_t i) const { return point_x[i]; }
  double y(std::size_t i) const { return point_y[i]; }
};

/// Outline `o` of `outlines` as an anchor.
inline OutlineAnchor outline_anchor(const KernelProblem& problem, const OutlinesAtLanes& outlines,
                                    std::size_t o) {
  return {.point_x = outlines.x[o], .point_y = outlines.y[o], .radius = problem.robot_radius};
}

/// One obstacle's part of the inverse repulsion's sum, -v / (n (n - r)^2), unweighted, and with
/// `kClearances` its clearance and touch too, from the same square root.
template <bool kClearances, typename Anchor>
void add_inverse_of(const Anchor obstacle, const Lanes& x, const Lanes& y, Lanes& sum_x,
                    Lanes& sum_y, FieldAtLanes& out) {
  const double r = obstacle.radius;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double vx = x[i] - obstacle.x(i);
    const double vy = y[i] - obstacle.y(i);
    const double squared = vx * vx + vy * vy;
    const double n = std::sqrt(squared);
    // The rim offset is (v/n)(n - r), of length n - r, so -offset/|offset|^3 is
    // -v / (n (n - r)^2): one square root and one division where potential.cpp, which follows
    // the lab's order of operations, takes two and four.
    const double clearance = n - r;
    const double scale = 1.0 / (n * clearance * clearance);
    sum_x[i] += -vx * scale;
    sum_y[i] += -vy * scale;
    if constexpr (kClearances) {
      out.least_clearance[i] = std::min(out.least_clearance[i], clearance);
      out.touching[i] = squared <= r * r ? 1.0 : out.touching[i];
    }
  }
}

/// The inverse repulsion's sum over every obstacle (its range is infinite), unweighted, and with
/// `kClearances` the discs' clearances too, from the same square roots: without an index the near
/// discs are every disc, and a separate pass would take each square root twice.
template <bool kClearances>
void inverse_sums(const KernelProblem& problem, const OutlinesAtLanes& outlines, const Lanes& x,
                  const Lanes& y, Lanes& sum_x, Lanes& sum_y, FieldAtLanes& out) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    sum_x[i] = 0.0;
    sum_y[i] = 0.0;
    if constexpr (kClearances) {
      out.least_clearance[i] = kInfinity;
      out.touching[i] = 0.0;
    }
  }
  for (std::size_t d = 0; d < problem.disc_x.size(); ++d) {
    const DiscAnchor disc{problem.disc_x[d], problem.disc_y[d], problem.disc_radius[d]};
    add_inverse_of<kClearances>(disc, x, y, sum_x, sum_y, out);
  }
  for (std::size_t o = 0; o < outlines.x.size(); ++o) {
    add_inverse_of<false>(outline_anchor(problem, outlines, o), x, y, sum_x, sum_y, out);
  }
}

/// What FIRAS multiplies each obstacle's part by: the lane's `factor`, and its value by the
/// factor's gradient (x, y): Khatib's own with 1 and 0, Ge and Cui's with |p - g|^n.
struct FirasFactor {
  const Lanes& factor;
  const Lanes& x;
  const Lanes& y;
};

/// One obstacle's part of Khatib's FIRAS (potential.cpp's sample_firas) at the lanes of span
/// `span` of `kCount` lanes. The obstacle and the factor, small structs of references, come by
/// value, as in add_inverse_of() and add_vortex_of(): read through a reference to them, their
/// arrays' addresses might change with every store to `out` as far as GCC can tell, and the loop
/// stayed scalar (a third of a Khatib map's time).
template <std::size_t kCount, typename Anchor>
void add_firas_of(const Anchor obstacle, const KernelTerm& term, const Lanes& x, const Lanes& y,
                  const FirasFactor factor, std::size_t span, FieldAtLanes& out) {
  const double eta = term.weight;
  const double influence = term.influence;
  const double r = obstacle.radius;
  if constexpr (kCount == kGroup) {
    // A group holds a disc for the clearances too, which reach farther than the influence: often
    // no lane of the span is within it, the span would add only zeros, and its square roots and
    // divisions are skipped. The bound exceeds the rounding of rho, so no lane within is missed.
    const double bound = (r + influence) * (1.0 + 1e-9);
    bool any_within = false;
    for (std::size_t i = span * kCount; i < (span + 1) * kCount; ++i) {
      const double vx = x[i] - obstacle.x(i);
      const double vy = y[i] - obstacle.y(i);
      any_within = any_within | (vx * vx + vy * vy <= bound * bound);
    }
    if (!any_within) return;
  }
  for (std::size_t i = span * kCount; i < (span + 1) * kCount; ++i) {
    const double vx = x[i] - obstacle.x(i);
    const double vy = y[i] - obstacle.y(i);
    const double n = std::sqrt(vx * vx + vy * vy);
    const double rho = n - r;
    const double excess = 1.0 / rho - 1.0 / influence;
    const double firas = 0.5 * eta * excess * excess;
    const double slope = -eta * excess / (rho * rho);
    const bool within = rho <= influence;
    out.gradient_x[i] += within ? slope * (vx / n) * factor.factor[i] + firas * factor.x[i] : 0.0;
    out.gradient_y[i] += within ? slope * (vy / n) * factor.factor[i] + firas * factor.y[i] : 0.0;
  }
}

/// FIRAS round every near disc and every outline, times `factor`.
void add_firas(const KernelProblem& problem, const NearDiscs& near, const OutlinesAtLanes& outlines,
               const KernelTerm& term, const Lanes& x, const Lanes& y, const FirasFactor& factor,
               FieldAtLanes& out) {
  for (std::size_t d = 0; d < near.index.size(); ++d) {
    const DiscAnchor disc{near.x[d], near.y[d], near.radius[d]};
    for_each_lane_span(near.groups[d], [&](auto count, std::size_t span) {
      add_firas_of<decltype(count)::value>(disc, term, x, y, factor, span, out);
    });
  }
  for (std::size_t o = 0; o < outlines.x.size(); ++o) {
    add_firas_of<kLanes>(outline_anchor(problem, outlines, o), term, x, y, factor, 0, out);
  }
}

void add_khatib(const KernelProblem& problem, const NearDiscs& near,
                const OutlinesAtLanes& outlines, const KernelTerm& term, const Lanes& x,
                const Lanes& y, FieldAtLanes& out) {
  Lanes one, zero;
  one.fill(1.0);
  zero.fill(0.0);
  add_firas(problem, near, outlines, term, x, y, {one, zero, zero}, out);
}

void add_ge_cui(const KernelProblem& problem, const NearDiscs& near,
                const OutlinesAtLanes& outlines, const KernelTerm& term, const Lanes& x,
                const Lanes& y, FieldAtLanes& out) {
  const double n = term.exponent;
  Lanes factor, factor_x, factor_y;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = x[i] - problem.goal_x;
    const double dy = y[i] - problem.goal_y;
    const double distance = std::sqrt(dx * dx + dy * dy);
    factor[i] = std::pow(distance, n);
    // d/dp |p - g|^n = n |p - g|^(n - 2) (p - g), taken as zero at the goal (potential.cpp).
    const double slope = n * std::pow(distance, n - 2.0);
    factor_x[i] = distance > 0.0 ? slope * dx : 0.0;
    factor_y[i] = distance > 0.0 ? slope * dy : 0.0;
  }
  add_firas(problem, near, outlines, term, x, y, {factor, factor_x, factor_y}, out);
}

/// One obstacle's part of a vortex: FIRAS's gradient turned by 90 degrees, in the lane's sense
/// `recorded` or, with none, the sense of the side of the line to the goal it is on.
template <typename Anchor>
void add_vortex_of(const KernelProblem& problem, const Anchor obstacle,
                   const std::array<std::int8_t, kLanes>& recorded, const KernelTerm& term,
                   const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  const double eta = term.weight;
  const double influence = term.influence;
  const double r = obstacle.radius;
  // The goal held here (read from `problem`, it is read again after every store to `out`, which
  // GCC cannot tell apart from it) and the senses as doubles (GCC has no vector conversion from
  // bytes): else the loop below stays scalar.
  const double goal_x = problem.goal_x;
  const double goal_y = problem.goal_y;
  Lanes recorded_sense;
  for (std::size_t i = 0; i < kLanes; ++i) recorded_sense[i] = recorded[i];
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double vx = x[i] - obstacle.x(i);
    const double vy = y[i] - obstacle.y(i);
    const double n = std::sqrt(vx * vx + vy * vy);
    const double rho = n - r;
    const double excess = 1.0 / rho - 1.0 / influence;
    const double slope = -eta * excess / (rho * rho);
    const double firas_x = slope * (vx / n);
    const double firas_y = slope * (vy / n);
    const double sense = recorded_sense[i] != 0.0
                             ? recorded_sense[i]
                             : side_sense(goal_x, goal_y, obstacle.x(i), obstacle.y(i), x[i], y[i]);
    // The gradient turned by -90 degrees sends the robot (along minus it) clockwise.
    const bool within = rho <= influence;
    out.gradient_x[i] += within ? sense * firas_y : 0.0;
    out.gradient_y[i] += within ? -sense * firas_x : 0.0;
  }
}

/// A vortex round every near disc and every outline, in the senses of `memory` (none without it).
/// The discs' senses are looked up by disc: the field may be sampled away from the lanes' states
/// (a Runge-Kutta stage, an offset point), among other near discs than the memory's.
void add_vortex(const KernelProblem& problem, const NearDiscs& near,
                const OutlinesAtLanes& outlines, const VortexMemory* memory, const KernelTerm& term,
                const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  const std::array<std::int8_t, kLanes> none{};
  const std::size_t remembered = memory ? memory->discs.size() : 0;
  std::size_t m = 0;  // the first disc of the memory not before near disc d
  for (std::size_t d = 0; d < near.index.size(); ++d) {
    while (m < remembered && memory->discs[m] < near.index[d]) ++m;
    const bool known = m < remembered && memory->discs[m] == near.index[d];
    const std::array<std::int8_t, kLanes>& recorded = known ? memory->senses[m] : none;
    add_vortex_of(problem, DiscAnchor{near.x[d], near.y[d], near.radius[d]}, recorded, term, x, y,
                  out);
  }
  for (std::size_t o = 0; o < outlines.x.size(); ++o) {
    const std::array<std::int8_t, kLanes>& recorded = memory ? memory->outline_senses[o] : none;
    add_vortex_of(problem, outline_anchor(problem, outlines, o), recorded, term, x, y, out);
  }
}

/// The whole exponents that power_at_lanes() takes by products, and root_at_lanes() by square
/// roots where they are powers of two: the navigation function's k is one in practice (the lab's
/// 4 and the literature's 2 to 10).
constexpr double kLargestWholeExponent = 64.0;

bool is_whole_exponent(double k) {
  return k >= 1.0 && k <= kLargestWholeExponent && k == std::floor(k);
}

/// x^k at every lane. For a whole k, by repeated squaring (a few products instead of std::pow,
/// which was two fifths of a navigation function's map, perf): within an ulp or two of
/// std::pow, so a lane's run keeps simulate()'s outcome and step and its metrics to 1e-9, as the
/// tests check for every term.
void power_at_lanes(const Lanes& x, double k, Lanes& out) {
  if (!is_whole_exponent(k)) {
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = std::pow(x[i], k);
    return;
  }
  Lanes square = x;
  out.fill(1.0);
  for (auto n = static_cast<unsigned>(k); n != 0; n >>= 1) {
    if ((n & 1u) != 0) {
      for (std::size_t i = 0; i < kLanes; ++i) out[i] *= square[i];
    }
    if (n > 1) {
      for (std::size_t i = 0; i < kLanes; ++i) square[i] *= square[i];
    }
  }
}

/// x^(1/k) at every lane: for k a whole power of two by repeated square roots (see
/// power_at_lanes()), else by std::pow.
void root_at_lanes(const Lanes& x, double k, Lanes& out) {
  const auto whole = static_cast<unsigned>(is_whole_exponent(k) ? k : 0.0);
  if (whole == 0 || !std::has_single_bit(whole)) {
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = std::pow(x[i], 1.0 / k);
    return;
  }
  out = x;
  for (unsigned n = whole; n > 1; n >>= 1) {
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = std::sqrt(out[i]);
  }
}

/// Rimon and Koditschek's navigation function over every disc; infinite outside the bound.
void add_navigation(const KernelProblem& problem, const KernelTerm& term, const Lanes& x,
                    const Lanes& y, FieldAtLanes& out) {
  Lanes beta, beta_x, beta_y;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double bx = x[i] - term.bound_x;
    const double by = y[i] - term.bound_y;
    beta[i] = term.bound_radius * term.bound_radius - (bx * bx + by * by);
    beta_x[i] = -2.0 * bx;
    beta_y[i] = -2.0 * by;
    out.infinite[i] = beta[i] <= 0.0 ? 1.0 : out.infinite[i];
  }
  const std::size_t discs = problem.disc_x.size();
  for (std::size_t d = 0; d < discs; ++d) {
    const double cx = problem.disc_x[d];
    const double cy = problem.disc_y[d];
    const double r = problem.disc_radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      // beta and its gradient as a running product: (f g)' = f' g + f g'.
      const double vx = x[i] - cx;
      const double vy = y[i] - cy;
      const double beta_i = (vx * vx + vy * vy) - r * r;
      beta_x[i] = beta_x[i] * beta_i + beta[i] * (2.0 * vx);
      beta_y[i] = beta_y[i] * beta_i + beta[i] * (2.0 * vy);
      beta[i] *= beta_i;
    }
  }
  const double k = term.exponent;
  // The goal held here: read from `problem` in the loops, it is read again after every store to
  // `out`, which GCC cannot tell apart from it, and the last loop stayed scalar.
  const double goal_x = problem.goal_x;
  const double goal_y = problem.goal_y;
  Lanes gamma, gamma_k, s, root;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = x[i] - goal_x;
    const double dy = y[i] - goal_y;
    gamma[i] = dx * dx + dy * dy;
  }
  power_at_lanes(gamma, k, gamma_k);
  for (std::size_t i = 0; i < kLanes; ++i) s[i] = gamma_k[i] + beta[i];
  root_at_lanes(s, k, root);
  // gamma^(k - 1) is gamma^k / gamma, one power fewer per lane; at the goal it is what std::pow
  // gives.
  const double slope_at_goal = k * std::pow(0.0, k - 1.0);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = x[i] - goal_x;
    const double dy = y[i] - goal_y;
    const double gamma_slope = gamma[i] > 0.0 ? k * (gamma_k[i] / gamma[i]) : slope_at_goal;
    const double phi = gamma[i] / root[i];
    const double s_x = gamma_slope * (2.0 * dx) + beta_x[i];
    const double s_y = gamma_slope * (2.0 * dy) + beta_y[i];
    out.gradient_x[i] += (2.0 * dx) / root[i] - phi / (k * s[i]) * s_x;
    out.gradient_y[i] += (2.0 * dy) / root[i] - phi / (k * s[i]) * s_y;
  }
}

/// grad U at every lane's position (x, y), which may be any point (a Runge-Kutta stage, an offset
/// point), as a robot feels it with the vortices' senses `memories` recorded for `near` (see
/// record_vortex_senses), or as a field sampled without memory when `memories` is null;
/// `outlines` located at (x, y).
void field_at_lanes(const KernelProblem& problem, const NearDiscs& near,
                    const OutlinesAtLanes& outlines, const std::vector<VortexMemory>* memories,
                    const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  const bool inverse = std::any_of(problem.terms.begin(), problem.terms.end(), [](const auto& t) {
    return t.kind == KernelTerm::Kind::inverse;
  });
  Lanes inverse_x, inverse_y;
  if (inverse && !problem.index) {
    inverse_sums<true>(problem, outlines, x, y, inverse_x, inverse_y, out);
  } else {
    clearances_at_lanes(near, x, y, out);
    if (inverse) inverse_sums<false>(problem, outlines, x, y, inverse_x, inverse_y, out);
  }
  outline_clearances(problem, outlines, x, y, out);
  for (std::size_t i = 0; i < kLanes; ++i) {
    out.infinite[i] = out.touching[i];
    out.gradient_x[i] = 0.0;
    out.gradient_y[i] = 0.0;
  }
  for (const KernelTerm& term : problem.terms) {
    const double w = term.weight;
    switch (term.kind) {
      case KernelTerm::Kind::quadratic:
        for (std::size_t i = 0; i < kLanes; ++i) {
          out.gradient_x[i] += w * (2.0 * (x[i] - problem.goal_x));
          out.gradient_y[i] += w * (2.0 * (y[i] - problem.goal_y));
        }
        break;
      case KernelTerm::Kind::conic:
        for (std::size_t i = 0; i < kLanes; ++i) {
          const double dx = x[i] - problem.goal_x;
          const double dy = y[i] - problem.goal_y;
          const double distance = std::sqrt(dx * dx + dy * dy);
          out.gradient_x[i] += distance > 0.0 ? w * (dx / distance) : 0.0;
          out.gradient_y[i] += distance > 0.0 ? w * (dy / distance) : 0.0;
        }
        break;
      case KernelTerm::Kind::hybrid:
        for (std::size_t i = 0; i < kLanes; ++i) {
          const double dx = x[i] - problem.goal_x;
          const double dy = y[i] - problem.goal_y;
          const double distance = std::sqrt(dx * dx + dy * dy);
          const bool quadratic = distance <= term.threshold;
          const double far = term.threshold * w;
          out.gradient_x[i] += quadratic ? w * dx : far * (dx / distance);
          out.gradient_y[i] += quadratic ? w * dy : far * (dy / distance);
        }
        break;
      case KernelTerm::Kind::inverse:
        for (std::size_t i = 0; i < kLanes; ++i) {
          out.gradient_x[i] += w * inverse_x[i];
          out.gradient_y[i] += w * inverse_y[i];
        }
        break;
      case KernelTerm::Kind::khatib:
        add_khatib(problem, near, outlines, term, x, y, out);
        break;
      case KernelTerm::Kind::ge_cui:
        add_ge_cui(problem, near, outlines, term, x, y, out);
        break;
      case KernelTerm::Kind::vortex:
        add_vortex(problem, near, outlines, memories ? &(*memories)[term.vortex] : nullptr, term, x,
                   y, out);
        break;
      case KernelTerm::Kind::navigation:
        add_navigation(problem, term, x, y, out);
        break;
    }
  }
}

/// One obstacle's sense on every lane after the lanes move to (x, y): none on the lanes beyond the
/// influence, the one already chosen, or else the side of the line to the goal the lane is on.
template <typename Anchor>
void update_senses(const KernelProblem& problem, const Anchor& obstacle, double influence,
                   const Lanes& x, const Lanes& y, std::array<std::int8_t, kLanes>& lanes) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double vx = x[i] - obstacle.x(i);
    const double vy = y[i] - obstacle.y(i);
    const bool leaves = std::sqrt(vx * vx + vy * vy) - obstacle.radius > influence;
    const auto side = static_cast<std::int8_t>(
        side_sense(problem.goal_x, problem.goal_y, obstacle.x(i), obstacle.y(i), x[i], y[i]));
    lanes[i] = leaves ? std::int8_t{0} : lanes[i] != 0 ? lanes[i] : side;
  }
}

/// Fixes each vortex's sense round each near disc and each outline on every lane that comes
/// within its influence, and frees it on the lanes that leave (Integration::record_vortex_senses
/// in simulation.cpp): a disc that is not near any more is left by every lane. Afterwards
/// `memories` follows `near`; `outlines` are located at (x, y).
void record_vortex_senses(const KernelProblem& problem, const NearDiscs& near,
                          const OutlinesAtLanes& outlines, const Lanes& x, const Lanes& y,
                          std::vector<VortexMemory>& memories) {
  for (const KernelTerm& term : problem.terms) {
    if (term.kind != KernelTerm::Kind::vortex) continue;
    VortexMemory& memory = memories[term.vortex];
    std::vector<std::array<std::int8_t, kLanes>> senses(near.index.size());
    std::size_t old = 0;
    for (std::size_t d = 0; d < near.index.size(); ++d) {
      while (old < memory.discs.size() && memory.discs[old] < near.index[d]) ++old;
      const bool known = old < memory.discs.size() && memory.discs[old] == near.index[d];
      std::array<std::int8_t, kLanes> lanes{};
      if (known) lanes = memory.senses[old];
      update_senses(problem, DiscAnchor{near.x[d], near.y[d], near.radius[d]}, term.influence, x, y,
                    lanes);
      senses[d] = lanes;
    }
    memory.discs = near.index;
    memory.senses = std::move(senses);
    memory.outline_senses.resize(outlines.x.size());
    for (std::size_t o = 0; o < outlines.x.size(); ++o) {
      update_senses(problem, outline_anchor(problem, outlines, o), term.influence, x, y,
                    memory.outline_senses[o]);
    }
  }
}

/// The robot and its controller, a template argument of the steps: each combination gets its own
/// loop, with no test of the robot's kind per step and no dead branch in the lab's.
enum class Steering { integrator, lab, saturated, offset_point };

/// Whether the robot is a unicycle, with a heading and a speed of its own.
template <Steering kSteering>
inline constexpr bool kUnicycle = kSteering != Steering::integrator;

/// Every lane's state: the block's, or a Runge-Kutta stage's, with the direction it heads in.
struct StateAtLanes {
  Lanes x, y, speed, heading;
  Lanes cos_heading, sin_heading;  ///< unicycle only: filled by orient()
};

/// Every lane's command, as controller.cpp gives it: (ux, uy) for the integrator, (u1, u2) for
/// the unicycle; `valid` is 0 where the robot cannot command: inside a disc, or outside a
/// navigation function's bound, where U is infinite.
struct ControlAtLanes {
  Lanes first, second, valid;
};

/// How fast every lane's state changes, as robot.cpp's rate().
struct RateAtLanes {
  Lanes velocity_x, velocity_y, acceleration, turn_rate;
};

/// Samples the field wherever a step needs it besides the lanes' states, at Runge-Kutta stages
/// and offset points, with the vortices' senses recorded at the lanes' states, as simulate()'s
/// command() does: each time among the discs near the points it is sampled at, gathered afresh,
/// since how far those points lie from the states is not known before they are computed.
struct FieldSampler {
  const KernelProblem& problem;
  const Lanes& active;                        ///< the lanes whose points count
  const std::vector<VortexMemory>& memories;  ///< the senses, per vortex
  OutlinesAtLanes outlines;                   ///< located at the points last sampled
  GatherScratch scratch;
  NearDiscs near;  ///< the discs near the points last sampled

  /// grad U at every point (x, y) and whether U is infinite there. The least clearances it gives
  /// count only the discs within the reach of the terms of finite range.
  void at(const Lanes& x, const Lanes& y, FieldAtLanes& out) {
    gather_near(problem, x, y, active, problem.finite_reach, scratch, near);
    locate_outlines(problem, x, y, active, outlines);
    field_at_lanes(problem, near, outlines, &memories, x, y, out);
  }
};

/// Fills cos and sin of every lane's heading, once per state for its rate and the offset point's
/// controller. Each in a loop of its own: in one loop GCC fuses them into sincos, which has no
/// vector form, and the whole loop falls back to scalar code.
template <Steering kSteering>
void orient(StateAtLanes& state) {
  if constexpr (!kUnicycle<kSteering>) return;
  for (std::size_t i = 0; i < kLanes; ++i) state.cos_heading[i] = std::cos(state.heading[i]);
  for (std::size_t i = 0; i < kLanes; ++i) state.sin_heading[i] = std::sin(state.heading[i]);
}

/// theta/2 - thetaref/2 wrapped into [-pi/2, pi/2], as robot.cpp's half_heading_error.
inline double wrapped_half_heading_error(double heading, double reference_heading) {
  constexpr double pi = std::numbers::pi;
  const double half_error = heading / 2.0 - reference_heading / 2.0;
  return half_error - pi * std::nearbyint(half_error / pi);
}

void integrator_control(const FieldAtLanes& field, ControlAtLanes& u) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    u.first[i] = -field.gradient_x[i];
    u.second[i] = -field.gradient_y[i];
  }
}

/// The lab's law (robot.cpp), the reference speed capped at the speed limit.
void lab_control(const UnicycleRobot& robot, const StateAtLanes& state, const FieldAtLanes& field,
                 ControlAtLanes& u) {
  const double k1 = robot.speed_gain;
  const double k2 = robot.heading_gain;
  const double speed_limit = robot.limits.speed;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double rx = -field.gradient_x[i];
    const double ry = -field.gradient_y[i];
    const double reference_speed = std::min(std::sqrt(rx * rx + ry * ry), speed_limit);
    const double reference_heading = std::atan2(ry, rx);
    u.first[i] = -k1 * (state.speed[i] - reference_speed);
    u.second[i] = -k2 * wrapped_half_heading_error(state.heading[i], reference_heading);
  }
}

/// controller.cpp's saturated law: the reference speed falls with the heading error, and the
/// robot parks inside the dead band.
void saturated_control(const KernelProblem& problem, const UnicycleRobot& robot,
                       const StateAtLanes& state, const FieldAtLanes& field, ControlAtLanes& u) {
  const double k1 = robot.speed_gain;
  const double k2 = robot.heading_gain;
  const double speed_limit = robot.limits.speed;
  const double dead_band = robot.dead_band;
  Lanes reference_heading, alignment;
  for (std::size_t i = 0; i < kLanes; ++i) {
    reference_heading[i] = std::atan2(-field.gradient_y[i], -field.gradient_x[i]);
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    alignment[i] = std::cos(state.heading[i] - reference_heading[i]);
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double rx = -field.gradient_x[i];
    const double ry = -field.gradient_y[i];
    const bool parked =
        distance_between(state.x[i], state.y[i], problem.goal_x, problem.goal_y) <= dead_band;
    const double reference_speed =
        std::min(std::sqrt(rx * rx + ry * ry), speed_limit) * std::max(0.0, alignment[i]);
    const double turn = -k2 * wrapped_half_heading_error(state.heading[i], reference_heading[i]);
    u.first[i] = -k1 * (state.speed[i] - (parked ? 0.0 : reference_speed));
    u.second[i] = parked ? 0.0 : turn;
  }
}

/// controller.cpp's feedback linearisation of the point `offset` ahead of the axle, steered by
/// the field there, or by the field at the robot where U is infinite at that point. It commands
/// wherever the robot is outside every disc and U is finite at one of the two points: a robot
/// outside a navigation function's bound still follows a point inside it.
void offset_point_control(FieldSampler& sampler, const UnicycleRobot& robot,
                          const StateAtLanes& state, const FieldAtLanes& field, ControlAtLanes& u) {
  const double k1 = robot.speed_gain;
  const double offset = robot.offset;
  const double speed_limit = robot.limits.speed;
  const Lanes& cos_heading = state.cos_heading;
  const Lanes& sin_heading = state.sin_heading;
  Lanes point_x, point_y;
  for (std::size_t i = 0; i < kLanes; ++i) {
    point_x[i] = state.x[i] + offset * cos_heading[i];
    point_y[i] = state.y[i] + offset * sin_heading[i];
  }
  FieldAtLanes ahead;
  sampler.at(point_x, point_y, ahead);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool blocked = ahead.infinite[i] != 0.0;
    const bool clear = field.touching[i] == 0.0;
    const bool infinite_here = field.infinite[i] != 0.0;
    const bool commands = clear & !(blocked & infinite_here);
    u.valid[i] = commands ? 1.0 : 0.0;
    double wx = -(blocked ? field.gradient_x[i] : ahead.gradient_x[i]);
    double wy = -(blocked ? field.gradient_y[i] : ahead.gradient_y[i]);
    const double norm = std::sqrt(wx * wx + wy * wy);
    const double scale = norm > speed_limit ? speed_limit / norm : 1.0;
    wx = norm > speed_limit ? wx * scale : wx;
    wy = norm > speed_limit ? wy * scale : wy;
    const double speed = wx * cos_heading[i] + wy * sin_heading[i];
    const double turn = (wx * -sin_heading[i] + wy * cos_heading[i]) / offset;
    u.first[i] = -k1 * (state.speed[i] - speed);
    u.second[i] = turn;
  }
}

/// What every lane's robot commands in `state`, where the field is `field` (controller.cpp's
/// command()): its controller's law within its limits.
template <Steering kSteering>
void command_at_lanes(FieldSampler& sampler, const StateAtLanes& state, const FieldAtLanes& field,
                      ControlAtLanes& u) {
  const KernelProblem& problem = sampler.problem;
  for (std::size_t i = 0; i < kLanes; ++i) u.valid[i] = field.infinite[i] != 0.0 ? 0.0 : 1.0;
  if constexpr (kSteering == Steering::integrator) {
    integrator_control(field, u);
    return;
  }
  const UnicycleRobot& robot = *problem.unicycle;
  if constexpr (kSteering == Steering::lab) lab_control(robot, state, field, u);
  if constexpr (kSteering == Steering::saturated) {
    saturated_control(problem, robot, state, field, u);
  }
  if constexpr (kSteering == Steering::offset_point) {
    offset_point_control(sampler, robot, state, field, u);
  }
  const double acceleration = robot.limits.acceleration;
  const double turn_rate = robot.limits.turn_rate;
  // Without limits (the lab's robot) clamping changes nothing: skip the loop.
  if (!std::isfinite(acceleration) && !std::isfinite(turn_rate)) return;
  for (std::size_t i = 0; i < kLanes; ++i) {
    u.first[i] = std::clamp(u.first[i], -acceleration, acceleration);
    u.second[i] = std::clamp(u.second[i], -turn_rate, turn_rate);
  }
}

/// One lane's rate: velocity, acceleration and turn rate.
struct Rate {
  double velocity_x, velocity_y, acceleration, turn_rate;
};

/// Lane i's rate under `u`, as robot.cpp's rate().
template <Steering kSteering>
inline Rate rate_of(const StateAtLanes& state, const ControlAtLanes& u, std::size_t i) {
  if constexpr (!kUnicycle<kSteering>) {
    return {
        .velocity_x = u.first[i], .velocity_y = u.second[i], .acceleration = 0.0, .turn_rate = 0.0};
  }
  return {.velocity_x = state.speed[i] * state.cos_heading[i],
          .velocity_y = state.speed[i] * state.sin_heading[i],
          .acceleration = u.first[i],
          .turn_rate = u.second[i]};
}

/// The state's rate under `u` at every lane, and `collided` set to 1 where `u` is not valid.
template <Steering kSteering>
void rate_at_lanes(const StateAtLanes& state, const ControlAtLanes& u, RateAtLanes& rate,
                   Lanes& collided) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const Rate lane = rate_of<kSteering>(state, u, i);
    rate.velocity_x[i] = lane.velocity_x;
    rate.velocity_y[i] = lane.velocity_y;
    rate.acceleration[i] = lane.acceleration;
    rate.turn_rate[i] = lane.turn_rate;
    collided[i] = u.valid[i] == 0.0 ? 1.0 : collided[i];
  }
}

/// The state moved on by h seconds at a constant rate, as robot.cpp's advance().
void advance_lanes(const StateAtLanes& state, const RateAtLanes& rate, double h,
                   StateAtLanes& next) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    next.x[i] = state.x[i] + h * rate.velocity_x[i];
    next.y[i] = state.y[i] + h * rate.velocity_y[i];
    next.speed[i] = state.speed[i] + h * rate.acceleration[i];
    next.heading[i] = state.heading[i] + h * rate.turn_rate[i];
  }
}

/// The candidate next state of every lane, the control that leads there, and why the step may
/// be refused.
struct StepAtLanes {
  ControlAtLanes control;  ///< at the state the step starts from: what the run records
  StateAtLanes next;
  Lanes stage_collided;  ///< 1 where a command failed, at the start or at a Runge-Kutta stage
  Lanes finite, hits;
};

/// The Euler step, advance() of rate() lane by lane in one pass.
template <Steering kSteering>
void euler_step(const KernelProblem& problem, const StateAtLanes& state, StepAtLanes& s) {
  const double dt = problem.settings.dt;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const Rate rate = rate_of<kSteering>(state, s.control, i);
    s.next.x[i] = state.x[i] + dt * rate.velocity_x;
    s.next.y[i] = state.y[i] + dt * rate.velocity_y;
    s.next.speed[i] = state.speed[i] + dt * rate.acceleration;
    s.next.heading[i] = state.heading[i] + dt * rate.turn_rate;
    s.stage_collided[i] = 1.0 - s.control.valid[i];
  }
}

/// simulation.cpp's rk4_step: the controller re-evaluated at each stage, a stage inside a disc a
/// collision.
template <Steering kSteering>
void rk4_step(FieldSampler& sampler, const StateAtLanes& state, StepAtLanes& s) {
  const KernelProblem& problem = sampler.problem;
  const double dt = problem.settings.dt;
  RateAtLanes k1, k2, k3, k4;
  s.stage_collided.fill(0.0);
  rate_at_lanes<kSteering>(state, s.control, k1, s.stage_collided);
  auto stage = [&](const RateAtLanes& slope, double h, RateAtLanes& out) {
    StateAtLanes at;
    advance_lanes(state, slope, h, at);
    orient<kSteering>(at);
    FieldAtLanes field;
    sampler.at(at.x, at.y, field);
    ControlAtLanes u;
    command_at_lanes<kSteering>(sampler, at, field, u);
    rate_at_lanes<kSteering>(at, u, out, s.stage_collided);
  };
  stage(k1, dt / 2, k2);
  stage(k2, dt / 2, k3);
  stage(k3, dt, k4);
  // The weighted mean of the four rates, and the step along it, lane by lane in one pass.
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double velocity_x =
        (k1.velocity_x[i] + 2.0 * k2.velocity_x[i] + 2.0 * k3.velocity_x[i] + k4.velocity_x[i]) /
        6.0;
    const double velocity_y =
        (k1.velocity_y[i] + 2.0 * k2.velocity_y[i] + 2.0 * k3.velocity_y[i] + k4.velocity_y[i]) /
        6.0;
    const double acceleration = (k1.acceleration[i] + 2.0 * k2.acceleration[i] +
                                 2.0 * k3.acceleration[i] + k4.acceleration[i]) /
                                6.0;
    const double turn_rate =
        (k1.turn_rate[i] + 2.0 * k2.turn_rate[i] + 2.0 * k3.turn_rate[i] + k4.turn_rate[i]) / 6.0;
    s.next.x[i] = state.x[i] + dt * velocity_x;
    s.next.y[i] = state.y[i] + dt * velocity_y;
    s.next.speed[i] = state.speed[i] + dt * acceleration;
    s.next.heading[i] = state.heading[i] + dt * turn_rate;
  }
}

/// simulation.cpp's capped(): the step's displacement shortened to at most `fraction` of the
/// clearance it starts from.
void cap_step(double fraction, const StateAtLanes& state, const FieldAtLanes& field,
              StepAtLanes& s) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = s.next.x[i] - state.x[i];
    const double dy = s.next.y[i] - state.y[i];
    const double length = std::sqrt(dx * dx + dy * dy);
    const double allowed = fraction * field.least_clearance[i];
    const bool long_step = length > allowed;
    const double scale = allowed / length;
    s.next.x[i] = long_step ? state.x[i] + dx * scale : s.next.x[i];
    s.next.y[i] = long_step ? state.y[i] + dy * scale : s.next.y[i];
  }
}

/// The discs the lanes' steps may touch: those at their ends, or with the swept check anywhere
/// along them. Such a disc is at most a step's length from the lane's state, so for the lanes whose
/// step is well within the `reach` that `near` was gathered with for the field, those discs are
/// enough; the others (lanes flung off by a rim's steep field) ask the index round their steps'
/// ends, or round their whole segments, and their discs join `near`'s in `reachable`.
const NearDiscs& reachable_discs(const KernelProblem& problem, const StateAtLanes& state,
                                 const StepAtLanes& s, const Lanes& active, double reach,
                                 const NearDiscs& near, GatherScratch& scratch,
                                 NearDiscs& reachable) {
  if (!problem.index) return near;  // every disc
  Lanes long_step;
  bool any_long = false;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = s.next.x[i] - state.x[i];
    const double dy = s.next.y[i] - state.y[i];
    const double length = std::sqrt(dx * dx + dy * dy);
    const bool live = active[i] != 0.0;
    const bool is_long = live & (length >= 0.5 * reach);
    long_step[i] = is_long ? 1.0 : 0.0;
    any_long = any_long | is_long;
  }
  if (!any_long) return near;
  const bool swept = problem.settings.collision == CollisionCheck::swept;
  scratch.candidates = near.index;
  scratch.candidate_groups = near.groups;
  for (std::size_t i = 0; i < kLanes; ++i) {
    if (long_step[i] == 0.0) continue;
    const double x0 = swept ? state.x[i] : s.next.x[i];
    const double y0 = swept ? state.y[i] : s.next.y[i];
    scratch.ask(*problem.index, x0, y0, s.next.x[i], s.next.y[i], 0.0, i);
  }
  scratch.keep_each_once(problem.index->size());
  reachable.gather(problem, &scratch.found, &scratch.found_groups);
  return reachable;
}

/// Whether the end of each lane's step touches a reachable disc.
void check_endpoints(const NearDiscs& reachable, StepAtLanes& s) {
  for (std::size_t d = 0; d < reachable.index.size(); ++d) {
    const double cx = reachable.x[d];
    const double cy = reachable.y[d];
    const double r2 = reachable.radius[d] * reachable.radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = s.next.x[i] - cx;
      const double vy = s.next.y[i] - cy;
      s.hits[i] = vx * vx + vy * vy <= r2 ? 1.0 : s.hits[i];
    }
  }
}

/// Whether the segment each lane's step moves along touches a reachable disc (simulation.cpp's
/// segment_touches_any): the disc's centre projected onto the segment, clamped to its ends.
void check_segments(const NearDiscs& reachable, const StateAtLanes& state, StepAtLanes& s) {
  for (std::size_t d = 0; d < reachable.index.size(); ++d) {
    const double cx = reachable.x[d];
    const double cy = reachable.y[d];
    const double r2 = reachable.radius[d] * reachable.radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double ax = state.x[i];
      const double ay = state.y[i];
      const double along_x = s.next.x[i] - ax;
      const double along_y = s.next.y[i] - ay;
      const double length_squared = along_x * along_x + along_y * along_y;
      const double projection = ((cx - ax) * along_x + (cy - ay) * along_y) / length_squared;
      const double t = length_squared > 0.0 ? std::clamp(projection, 0.0, 1.0) : 0.0;
      const double vx = (ax + t * along_x) - cx;
      const double vy = (ay + t * along_y) - cy;
      s.hits[i] = vx * vx + vy * vy <= r2 ? 1.0 : s.hits[i];
    }
  }
}

// check_step() and accept_step() are inlined into the step loop whatever GCC's size limits: on
// their own, the block's and the step's arrays might alias, and GCC left accept_step()'s loop
// scalar.
/// Whether the end of each `active` lane's step touches an outline; `outlines` are scratch.
void check_outline_endpoints(const KernelProblem& problem, const Lanes& active,
                             OutlinesAtLanes& outlines, StepAtLanes& s) {
  if (outlines.x.empty()) return;
  locate_outlines(problem, s.next.x, s.next.y, active, outlines);
  FieldAtLanes field;
  field.least_clearance.fill(kInfinity);
  field.touching.fill(0.0);
  outline_clearances(problem, outlines, s.next.x, s.next.y, field);
  for (std::size_t i = 0; i < kLanes; ++i) {
    s.hits[i] = field.touching[i] != 0.0 ? 1.0 : s.hits[i];
  }
}

/// Whether the segment each lane's step moves along touches an outline, as simulate() finds it
/// (swept_collision.h), one lane at a time: its march along the segment has no vector form. Only
/// the lanes still `active` whose step is finite and has hit nothing yet are asked.
void check_outline_segments(const KernelProblem& problem, const StateAtLanes& state,
                            const Lanes& active, StepAtLanes& s) {
  const Environment& environment = *problem.environment;
  if (environment.polygons.empty() && !environment.map) return;
  const double r = problem.robot_radius;
  for (std::size_t i = 0; i < kLanes; ++i) {
    if (active[i] == 0.0 || s.finite[i] == 0.0 || s.hits[i] != 0.0) continue;
    const Vec2 a(state.x[i], state.y[i]);
    const Vec2 b(s.next.x[i], s.next.y[i]);
    const bool polygon_hit =
        std::any_of(environment.polygons.begin(), environment.polygons.end(),
                    [&](const Polygon& polygon) { return segment_touches(polygon, a, b, r); });
    const bool map_hit = environment.map && segment_touches(*environment.map, a, b, r);
    s.hits[i] = (polygon_hit || map_hit) ? 1.0 : 0.0;
  }
}

[[gnu::always_inline]] inline void check_step(const KernelProblem& problem,
                                              const NearDiscs& reachable, const StateAtLanes& state,
                                              const Lanes& active, OutlinesAtLanes& outlines,
                                              StepAtLanes& s) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool finite = all_finite_bits(s.control.first[i], s.control.second[i], s.next.x[i],
                                        s.next.y[i], s.next.speed[i], s.next.heading[i]);
    s.finite[i] = finite ? 1.0 : 0.0;
    s.hits[i] = 0.0;
  }
  switch (problem.settings.collision) {
    case CollisionCheck::endpoint:
      check_endpoints(reachable, s);
      check_outline_endpoints(problem, active, outlines, s);
      break;
    case CollisionCheck::swept:
      check_segments(reachable, state, s);
      check_outline_segments(problem, state, active, s);
      break;
  }
}

// Conditions in the lane loops are joined with a bitwise &: with && GCC builds branches, and a
// loop with branches stays scalar or turns its selects into masked stores.

/// Takes step k where it is allowed, ends the lanes where it is not, and gathers the evidence.
template <Steering kSteering>
[[gnu::always_inline]] inline void accept_step(const KernelProblem& problem, int k,
                                               const FieldAtLanes& field, const StepAtLanes& s,
                                               Lanes& active, LaneBlock& b) {
  const SimulationSettings& settings = problem.settings;
  const double dt = settings.dt;
  const double tolerance = settings.goal_tolerance;
  const double still_length = settings.stall_speed * dt;
  const double safety = settings.safety_distance;
  const double gx = problem.goal_x;
  const double gy = problem.goal_y;
  const auto step = static_cast<double>(k);
  Lanes at_goal{};
  if (settings.stop_at_goal) {
    for (std::size_t i = 0; i < kLanes; ++i) {
      at_goal[i] = distance_between(b.x[i], b.y[i], gx, gy) <= tolerance ? 1.0 : 0.0;
    }
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool live = active[i] != 0.0;
    const bool stop = at_goal[i] != 0.0;
    const bool stage_collided = s.stage_collided[i] != 0.0;
    const bool finite = s.finite[i] != 0.0;
    const bool taken = live & !stop & !stage_collided & finite & (s.hits[i] == 0.0);
    const double status = stop ? 3.0 : (stage_collided | finite) ? 1.0 : 2.0;
    b.status[i] = (live & !taken) ? status : b.status[i];
    b.least_clearance[i] =
        live ? std::min(b.least_clearance[i], field.least_clearance[i]) : b.least_clearance[i];
    active[i] = taken ? 1.0 : 0.0;
    const double u1 = s.control.first[i];
    const double u2 = s.control.second[i];
    const double bx = b.x[i] - gx;
    const double by = b.y[i] - gy;
    const double ax = s.next.x[i] - gx;
    const double ay = s.next.y[i] - gy;
    b.crossings[i] += taken ? ray_crossing(bx, by, ax, ay) : 0.0;
    const double dx = s.next.x[i] - b.x[i];
    const double dy = s.next.y[i] - b.y[i];
    const double length = std::sqrt(dx * dx + dy * dy);
    const double effort = (u1 * u1 + u2 * u2) * dt;
    const bool inside = distance_between(s.next.x[i], s.next.y[i], gx, gy) <= tolerance;
    const bool still = length <= still_length;
    b.time_near[i] += (taken & (field.least_clearance[i] < safety)) ? dt : 0.0;
    b.path_length[i] += taken ? length : 0.0;
    b.still_from[i] = (taken & !still) ? step + 1.0 : b.still_from[i];
    b.still_steps[i] =
        taken ? ((still & !inside) ? b.still_steps[i] + 1.0 : 0.0) : b.still_steps[i];
    b.control_effort[i] += taken ? effort : 0.0;
    if constexpr (kUnicycle<kSteering>) b.turn_effort[i] += taken ? std::abs(u2) * dt : 0.0;
    b.first_inside[i] =
        (taken & inside & (b.first_inside[i] < 0.0)) ? step + 1.0 : b.first_inside[i];
    b.settled_from[i] = (taken & !inside) ? step + 2.0 : b.settled_from[i];
    b.steps[i] = taken ? step + 1.0 : b.steps[i];
    b.x[i] = taken ? s.next.x[i] : b.x[i];
    b.y[i] = taken ? s.next.y[i] : b.y[i];
    b.speed[i] = taken ? s.next.speed[i] : b.speed[i];
    b.heading[i] = taken ? s.next.heading[i] : b.heading[i];
  }
}

/// Ends the lanes whose run would escape a stall now, as simulation.cpp's watch_for_stall would
/// after step k, unless that was the last step: simulate() runs those starts instead.
void watch_for_stalls(const KernelProblem& problem, int k, Lanes& active, LaneBlock& b) {
  if (!problem.escapes || k + 1 >= problem.settings.steps) return;
  const auto window = static_cast<double>(window_steps(problem.settings));
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool live = active[i] != 0.0;
    const bool stalled = b.still_steps[i] >= window;
    const bool escapes = live & stalled;
    b.needs_exact[i] = escapes ? 1.0 : b.needs_exact[i];
    active[i] = escapes ? 0.0 : active[i];
  }
}

/// Where the last outcome window closed: each lane's position, distance to the goal, path length
/// and winding then.
struct WindowAnchor {
  bool set = false;
  Lanes x{}, y{}, distance{}, path{}, winding{};
};

void close_window(const KernelProblem& problem, int state_index, const Lanes& active,
                  WindowAnchor& anchor, LaneBlock& b) {
  const SimulationSettings& settings = problem.settings;
  const int window = window_steps(settings);
  // Each lane's angle turned around the goal so far, once per lane and in a loop of its own, which
  // GCC vectorises: the loop below stays scalar, and its atan2 would be glibc's scalar one.
  Lanes winding;
  for (std::size_t i = 0; i < kLanes; ++i) {
    winding[i] = unwrapped_angle(b.x[i] - problem.goal_x, b.y[i] - problem.goal_y, b.start_angle[i],
                                 b.crossings[i]);
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    if (active[i] == 0.0) continue;
    const double distance = distance_between(b.x[i], b.y[i], problem.goal_x, problem.goal_y);
    if (anchor.set) {
      const WindowMotion motion{
          .distance_before = anchor.distance[i],
          .distance_after = distance,
          .path = b.path_length[i] - anchor.path[i],
          .displacement = distance_between(b.x[i], b.y[i], anchor.x[i], anchor.y[i]),
          .winding = winding[i] - anchor.winding[i]};
      if (moves_without_progress(motion, settings)) {
        if (b.oscillating_from[i] < 0.0) b.oscillating_from[i] = state_index - window;
      } else {
        b.oscillating_from[i] = -1.0;
      }
    }
    anchor.x[i] = b.x[i];
    anchor.y[i] = b.y[i];
    anchor.distance[i] = distance;
    anchor.path[i] = b.path_length[i];
    anchor.winding[i] = winding[i];
  }
  anchor.set = true;
}

/// The lanes' state 0: a start inside a disc is a collision, a non-finite one a divergence.
void start_lanes(const KernelProblem& problem, const NearDiscs& near, OutlinesAtLanes& outlines,
                 LaneBlock& b, Lanes& active) {
  FieldAtLanes field;
  clearances_at_lanes(near, b.x, b.y, field);
  locate_outlines(problem, b.x, b.y, kEveryLane, outlines);
  outline_clearances(problem, outlines, b.x, b.y, field);
  const double tolerance = problem.settings.goal_tolerance;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool finite = all_finite_bits(b.x[i], b.y[i], b.speed[i], b.heading[i]);
    const bool touching = field.touching[i] != 0.0;
    b.status[i] = !finite ? 2.0 : touching ? 1.0 : 0.0;
    active[i] = b.status[i] == 0.0 ? 1.0 : 0.0;
    const double distance = distance_between(b.x[i], b.y[i], problem.goal_x, problem.goal_y);
    b.steps[i] = 0.0;
    b.path_length[i] = 0.0;
    b.control_effort[i] = 0.0;
    b.turn_effort[i] = 0.0;
    b.crossings[i] = 0.0;
    b.start_angle[i] = std::atan2(b.y[i] - problem.goal_y, b.x[i] - problem.goal_x);
    b.least_clearance[i] = kInfinity;
    b.time_near[i] = 0.0;
    b.first_inside[i] = distance <= tolerance ? 0.0 : -1.0;
    b.settled_from[i] = distance <= tolerance ? 0.0 : 1.0;
    b.still_from[i] = 0.0;
    b.oscillating_from[i] = -1.0;
    b.still_steps[i] = 0.0;
    b.needs_exact[i] = 0.0;
  }
}

void finish_lanes(const KernelProblem& problem, const NearDiscs& near, OutlinesAtLanes& outlines,
                  LaneBlock& b) {
  FieldAtLanes field;
  locate_outlines(problem, b.x, b.y, kEveryLane, outlines);
  field_at_lanes(problem, near, outlines, nullptr, b.x, b.y, field);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double gx = field.gradient_x[i];
    const double gy = field.gradient_y[i];
    b.final_gradient_norm[i] = field.infinite[i] != 0.0 ? kInfinity : std::sqrt(gx * gx + gy * gy);
    b.least_clearance[i] = std::min(b.least_clearance[i], field.least_clearance[i]);
    b.final_distance[i] = distance_between(b.x[i], b.y[i], problem.goal_x, problem.goal_y);
  }
}

/// The whole kernel for one robot and controller.
template <Steering kSteering>
void run_lanes(const KernelProblem& problem, LaneBlock& block) {
  NearDiscs near;       // the discs the field at the lanes' states needs
  NearDiscs reachable;  // the discs the lanes' steps may touch
  GatherScratch scratch;
  LaneLists lists;  // each lane's near discs from its last look-up
  std::vector<VortexMemory> memories(problem.vortices);
  OutlinesAtLanes outlines(problem);  // located at the lanes' states, then at their steps' ends
  NearDiscs touched;                  // the discs the starts may touch
  gather_near(problem, block.x, block.y, kEveryLane, 0.0, scratch, touched);
  Lanes active{};
  start_lanes(problem, touched, outlines, block, active);
  // Whether `outlines` hold the lanes' states already: the starts, then with the end-point check
  // the ends of the last step, where every lane still active now stands (the others are done, and
  // what is found for them is never used), which halves the look-ups of an Euler step.
  bool located = true;
  WindowAnchor anchor;
  if (closes_window(0, problem.settings)) close_window(problem, 0, active, anchor, block);
  // The step cap needs each lane's least clearance where it stands, not only where it is below the
  // least so far: gathered as for a first state, until every lane has its nearest disc.
  Lanes unknown;
  unknown.fill(kInfinity);
  const Lanes& least = problem.settings.max_step_fraction ? unknown : block.least_clearance;
  FieldSampler sampler{
      .problem = problem, .active = active, .memories = memories, .outlines = outlines};
  StateAtLanes state;
  FieldAtLanes field;
  StepAtLanes step;
  for (int k = 0; k < problem.settings.steps; ++k) {
    if (std::none_of(active.begin(), active.end(), [](double a) { return a != 0.0; })) break;
    state.x = block.x;
    state.y = block.y;
    state.speed = block.speed;
    state.heading = block.heading;
    orient<kSteering>(state);
    const double reach =
        gather_field_discs(problem, state.x, state.y, active, least, scratch, near, lists);
    if (!located) locate_outlines(problem, state.x, state.y, active, outlines);
    record_vortex_senses(problem, near, outlines, state.x, state.y, memories);
    field_at_lanes(problem, near, outlines, &memories, state.x, state.y, field);
    command_at_lanes<kSteering>(sampler, state, field, step.control);
    switch (problem.settings.integrator) {
      case Integrator::euler:
        euler_step<kSteering>(problem, state, step);
        break;
      case Integrator::rk4:
        rk4_step<kSteering>(sampler, state, step);
        break;
    }
    if (problem.settings.max_step_fraction) {
      cap_step(*problem.settings.max_step_fraction, state, field, step);
    }
    check_step(problem,
               reachable_discs(problem, state, step, active, reach, near, scratch, reachable),
               state, active, outlines, step);
    located = problem.settings.collision == CollisionCheck::endpoint;
    accept_step<kSteering>(problem, k, field, step, active, block);
    watch_for_stalls(problem, k, active, block);
    if (closes_window(k + 1, problem.settings)) {
      close_window(problem, k + 1, active, anchor, block);
    }
  }
  gather_field_discs(problem, block.x, block.y, kEveryLane, block.least_clearance, scratch, near,
                     lists);
  finish_lanes(problem, near, outlines, block);
}

}  // namespace

void APFIELD_KERNEL_NAME(const KernelProblem& problem, LaneBlock& block) {
  if (!problem.unicycle) {
    run_lanes<Steering::integrator>(problem, block);
    return;
  }
  switch (problem.unicycle->controller) {
    case UnicycleController::lab:
      run_lanes<Steering::lab>(problem, block);
      break;
    case UnicycleController::saturated:
      run_lanes<Steering::saturated>(problem, block);
      break;
    case UnicycleController::offset_point:
      run_lanes<Steering::offset_point>(problem, block);
      break;
  }
}

}  // namespace apfield::detail
