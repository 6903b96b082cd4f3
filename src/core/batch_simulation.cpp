#include "apfield/core/batch_simulation.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <span>
#include <thread>
#include <variant>

#include "batch_kernel.h"
#include "platform.h"

#include "apfield/core/outcome_detection.h"
#include "apfield/core/overloaded.h"

namespace apfield {
namespace {

using detail::KernelProblem;
using detail::KernelTerm;
using detail::kLanes;
using detail::LaneBlock;

/// Up to this many discs every step of the kernel looks at each of them: gathering the ones within
/// reach would cost more than it saves.
constexpr std::size_t kFewDiscs = 32;

/// Sets the robot's part of `problem`: the kernel has every robot, controller and limit.
void flatten_robot(const Robot& robot, KernelProblem& problem) {
  std::visit(overloaded{
                 [&](const IntegratorRobot&) { problem.unicycle.reset(); },
                 [&](const UnicycleRobot& unicycle) { problem.unicycle = unicycle; },
             },
             robot);
}

detail::KernelPolygon edges(const Polygon& polygon) {
  detail::KernelPolygon flat;
  const std::vector<Vec2>& v = polygon.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& to = v[(i + 1) % v.size()];
    flat.from_x.push_back(v[i].x());
    flat.from_y.push_back(v[i].y());
    flat.to_x.push_back(to.x());
    flat.to_y.push_back(to.y());
  }
  return flat;
}

/// The sides of the squares of `cells` columns (or rows) from `origin`, as DistanceMap computes
/// them: the low side origin + i r, the high side origin + (i + 1) r.
void square_sides(int cells, double origin, double resolution, std::vector<double>& low,
                  std::vector<double>& high) {
  for (int i = 0; i < cells; ++i) {
    low.push_back(origin + static_cast<double>(i) * resolution);
    high.push_back(origin + static_cast<double>(i + 1) * resolution);
  }
}

/// The candidates (KernelMap) of the cell in `column` and `row`, from `nearest`, each cell's
/// nearest occupied cell: the neighbours in DistanceMap::nearest()'s order, each kept where its
/// nearest cell is not one an earlier neighbour has, since such repeats never change what
/// nearest() finds.
std::uint64_t cell_candidates(std::span<const std::int32_t> nearest, int column, int row,
                              const detail::KernelMap& map) {
  std::array<std::int32_t, 9> distinct{};
  std::uint64_t code = 0;
  std::uint64_t neighbour = 0;
  int count = 0;
  for (int row_step = -1; row_step <= 1; ++row_step) {
    for (int column_step = -1; column_step <= 1; ++column_step) {
      const int r = std::clamp(row + row_step, 0, map.height - 1);
      const int c = std::clamp(column + column_step, 0, map.width - 1);
      const std::int32_t cell = nearest[static_cast<std::size_t>(r * map.width + c)];
      const auto met = std::find(distinct.begin(), distinct.begin() + count, cell);
      if (met != distinct.begin() + count) continue;
      distinct[static_cast<std::size_t>(count)] = cell;
      neighbour = static_cast<std::uint64_t>((column_step + 1) | (row_step + 1) << 2);
      ++count;
      code |= neighbour << (detail::kNeighbourBits * count);
    }
  }
  for (int k = count + 1; k <= 9; ++k) code |= neighbour << (detail::kNeighbourBits * k);
  return code | static_cast<std::uint64_t>(count);
}

/// Every cell's nearest occupied cell and candidates (KernelMap) from `nearest`.
void map_cells(std::span<const std::int32_t> nearest, detail::KernelMap& map) {
  map.nearest.resize(nearest.size());
  map.candidates.resize(nearest.size());
  for (std::size_t cell = 0; cell < nearest.size(); ++cell) {
    map.nearest[cell] = detail::kernel_cell(nearest[cell] % map.width, nearest[cell] / map.width);
  }
  std::size_t cell = 0;
  for (int row = 0; row < map.height; ++row) {
    for (int column = 0; column < map.width; ++column) {
      map.candidates[cell++] = cell_candidates(nearest, column, row, map);
    }
  }
}

/// The distance map as the kernel looks it up; empty when it has no occupied cell, where nearest()
/// finds none.
std::optional<detail::KernelMap> flat_map(const DistanceMap& distances) {
  const std::span<const std::int32_t> nearest = distances.nearest_cells();
  if (nearest.empty() || nearest.front() == kNoOccupiedCell) return std::nullopt;
  const CellFrame& frame = distances.frame();
  detail::KernelMap map{.width = distances.width(),
                        .height = distances.height(),
                        .origin_x = frame.origin.x(),
                        .origin_y = frame.origin.y(),
                        .resolution = frame.resolution};
  map_cells(nearest, map);
  square_sides(map.width, frame.origin.x(), frame.resolution, map.column_low, map.column_high);
  square_sides(map.height, frame.origin.y(), frame.resolution, map.row_low, map.row_high);
  return map;
}

/// The scenario as the kernel takes it: the kernel has every term, robot and setting, and leaves
/// only escapes to simulate().
KernelProblem flatten(const SimulationInput& input) {
  KernelProblem problem;
  flatten_robot(input.robot, problem);
  const EscapeSettings& escape = input.settings.escape;
  problem.escapes = escape.method != EscapeMethod::none && escape.max_escapes > 0;
  const Environment& environment = input.field.environment;
  problem.goal_x = environment.goal.x();
  problem.goal_y = environment.goal.y();
  for (const PotentialTerm& term : input.field.terms) {
    using Kind = KernelTerm::Kind;
    struct Visitor {
      std::size_t& vortices;
      KernelTerm operator()(const QuadraticAttraction& t) const {
        return {.kind = Kind::quadratic, .weight = t.weight};
      }
      KernelTerm operator()(const ConicAttraction& t) const {
        return {.kind = Kind::conic, .weight = t.weight};
      }
      KernelTerm operator()(const InverseRepulsion& t) const {
        return {.kind = Kind::inverse, .weight = t.weight};
      }
      KernelTerm operator()(const HybridAttraction& t) const {
        return {.kind = Kind::hybrid, .weight = t.weight, .threshold = t.threshold};
      }
      KernelTerm operator()(const KhatibRepulsion& t) const {
        return {.kind = Kind::khatib, .weight = t.weight, .influence = t.influence};
      }
      KernelTerm operator()(const GeCuiRepulsion& t) const {
        return {.kind = Kind::ge_cui,
                .weight = t.weight,
                .influence = t.influence,
                .exponent = t.exponent};
      }
      KernelTerm operator()(const VortexTerm& t) const {
        return {.kind = Kind::vortex,
                .weight = t.weight,
                .influence = t.influence,
                .vortex = vortices++};
      }
      KernelTerm operator()(const NavigationFunction& t) const {
        return {.kind = Kind::navigation,
                .weight = 1.0,
                .exponent = t.k,
                .bound_x = t.bound.center.x(),
                .bound_y = t.bound.center.y(),
                .bound_radius = t.bound.radius};
      }
    };
    problem.terms.push_back(std::visit(Visitor{problem.vortices}, term));
  }
  for (const KernelTerm& term : problem.terms) {
    problem.finite_reach = std::max(problem.finite_reach, term.influence);
  }
  for (const Disc& disc : environment.obstacles) {
    problem.disc_x.push_back(disc.center.x());
    problem.disc_y.push_back(disc.center.y());
    problem.disc_radius.push_back(grown(disc, environment.robot_radius).radius);
  }
  for (const Polygon& polygon : environment.polygons) problem.polygons.push_back(edges(polygon));
  if (environment.map) problem.map = flat_map(environment.map->distances);
  problem.robot_radius = environment.robot_radius;
  problem.environment = &environment;
  problem.settings = input.settings;
  return problem;
}

using LaneFunction = void (*)(const KernelProblem&, LaneBlock&);

/// The widest build of the kernel that `kernel` allows, this library has and the processor runs.
LaneFunction choose_kernel([[maybe_unused]] BatchKernel kernel) {
#if APFIELD_SIMD
  const detail::InstructionSet available = detail::widest_instruction_set();
  switch (kernel) {
    case BatchKernel::automatic:
      if (available == detail::InstructionSet::x86_64_v4) return detail::run_lanes_avx512;
      [[fallthrough]];
    case BatchKernel::avx2:
      if (available >= detail::InstructionSet::avx2) return detail::run_lanes_avx2;
      [[fallthrough]];
    case BatchKernel::baseline:
      return detail::run_lanes_baseline;
  }
#endif
  return detail::run_lanes_baseline;
}

std::optional<int> lane_index(double value) {
  if (value < 0.0) return std::nullopt;
  return static_cast<int>(value);
}

RunSummary summarise_lane(const KernelProblem& problem, const RobotState& start, const LaneBlock& b,
                          std::size_t lane) {
  const SimulationSettings& settings = problem.settings;
  const double dt = settings.dt;
  OutcomeEvidence evidence;
  if (b.status[lane] == 1.0) evidence.stopped = Outcome::collided;
  if (b.status[lane] == 2.0) evidence.stopped = Outcome::diverged;
  evidence.steps = static_cast<int>(b.steps[lane]);
  evidence.final_distance = b.final_distance[lane];
  evidence.final_gradient_norm = b.final_gradient_norm[lane];
  evidence.settled_from = static_cast<int>(b.settled_from[lane]);
  evidence.still_from = static_cast<int>(b.still_from[lane]);
  evidence.oscillating_from = lane_index(b.oscillating_from[lane]);
  const OutcomeDecision decision = decide_outcome(evidence, settings);

  RunSummary run{.outcome = decision.outcome, .outcome_step = decision.step};
  RunMetrics& m = run.metrics;
  m.steps = evidence.steps;
  m.duration = m.steps * dt;
  m.final_distance = evidence.final_distance;
  m.final_gradient_norm = evidence.final_gradient_norm;
  m.path_length = b.path_length[lane];
  const double straight = (start.position - Vec2{problem.goal_x, problem.goal_y}).norm();
  if (straight > 0.0) m.path_ratio = m.path_length / straight;
  if (const std::optional<int> first = lane_index(b.first_inside[lane])) {
    m.time_to_reach = *first * dt;
  }
  if (decision.outcome == Outcome::reached) m.time_to_settle = decision.step * dt;
  m.least_clearance = b.least_clearance[lane];
  m.time_near_obstacles = b.time_near[lane];
  m.control_effort = b.control_effort[lane];
  if (problem.unicycle) m.turn_effort = b.turn_effort[lane];
  m.revolutions = std::abs(unwrapped_angle(b.x[lane] - problem.goal_x, b.y[lane] - problem.goal_y,
                                           b.start_angle[lane], b.crossings[lane])) /
                  (2.0 * std::numbers::pi);
  return run;
}

/// The summary simulate() gives for `start`, the discs looked up in `obstacles`.
RunSummary run_exactly(SimulationInput& input, const ObstacleIndex& obstacles,
                       const RobotState& start) {
  input.start = start;
  SimulationResult result = simulate(input, obstacles, ClearanceDetail::least_only);
  return std::move(static_cast<RunSummary&>(result));
}

/// The starts of block `index` through the kernel, taken in `order` (empty: as they come).
LaneBlock run_kernel(const KernelProblem& problem, LaneFunction kernel,
                     std::span<const RobotState> starts, std::span<const std::uint32_t> order,
                     std::size_t index) {
  const std::size_t first = index * kLanes;
  const std::size_t count = std::min<std::size_t>(kLanes, starts.size() - first);
  LaneBlock block;
  for (std::size_t i = 0; i < kLanes; ++i) {
    // Padding lanes repeat the block's first start; their results are dropped.
    const std::size_t lane = first + (i < count ? i : 0);
    const RobotState& start = starts[order.empty() ? lane : std::size_t{order[lane]}];
    block.x[i] = start.position.x();
    block.y[i] = start.position.y();
    block.speed[i] = start.speed;
    block.heading[i] = start.heading;
  }
  kernel(problem, block);
  return block;
}

/// Stores block `index`, which the kernel ran, into `results`, and runs through simulate() the
/// starts the kernel left to it; returns how many it left.
std::size_t store_block(const SimulationInput& prototype, const ObstacleIndex& obstacles,
                        const KernelProblem& problem, const LaneBlock& block,
                        std::span<const RobotState> starts, std::span<const std::uint32_t> order,
                        std::size_t index, std::vector<RunSummary>& results) {
  const std::size_t first = index * kLanes;
  const std::size_t count = std::min<std::size_t>(kLanes, starts.size() - first);
  std::size_t exact = 0;
  std::optional<SimulationInput> input;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t start = order.empty() ? first + i : std::size_t{order[first + i]};
    if (block.needs_exact[i] != 0.0) {
      // Only an escape leaves the kernel's path, and only for the starts that stall: simulate()
      // runs those with their escapes, and the kernel's result stands for every other start.
      if (!input) input = prototype;
      results[start] = run_exactly(*input, obstacles, starts[start]);
      ++exact;
    } else {
      results[start] = summarise_lane(problem, starts[start], block, i);
    }
  }
  return exact;
}

/// The starts in Morton (Z) order of their positions: each block of lanes then holds starts close
/// together, and the discs within reach of the box round them are few. A row of a map would put
/// 64 starts along a line across many discs, each lane needing a few and the block all of them.
std::vector<std::uint32_t> spatial_order(std::span<const RobotState> starts) {
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -x_min, y_max = -x_min;
  for (const RobotState& start : starts) {
    x_min = std::min(x_min, start.position.x());
    y_min = std::min(y_min, start.position.y());
    x_max = std::max(x_max, start.position.x());
    y_max = std::max(y_max, start.position.y());
  }
  auto quantised = [](double value, double low, double high) {
    const double unit = high > low ? (value - low) / (high - low) : 0.0;
    return static_cast<std::uint32_t>(std::clamp(unit, 0.0, 1.0) * 65535.0);
  };
  auto spread = [](std::uint32_t v) {  // the 16 bits of v at the even bit positions
    std::uint64_t bits = v;
    bits = (bits | (bits << 8)) & 0x00ff00ffULL;
    bits = (bits | (bits << 4)) & 0x0f0f0f0fULL;
    bits = (bits | (bits << 2)) & 0x33333333ULL;
    bits = (bits | (bits << 1)) & 0x55555555ULL;
    return bits;
  };
  std::vector<std::uint64_t> keys(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Vec2& p = starts[i].position;
    keys[i] = (spread(quantised(p.y(), y_min, y_max)) << 1 | spread(quantised(p.x(), x_min, x_max)))
                  << 32 |
              i;
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> order(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    order[i] = static_cast<std::uint32_t>(keys[i] & 0xffffffffULL);
  }
  return order;
}

}  // namespace

std::optional<std::vector<RunSummary>> simulate_batch(const SimulationInput& prototype,
                                                      std::span<const RobotState> starts,
                                                      const BatchOptions& options) {
  // Built once per batch, shared by every block and every exact run.
  const ObstacleIndex obstacles(grown_obstacles(prototype.field.environment));
  KernelProblem problem = flatten(prototype);
  std::vector<std::uint32_t> order;
  ObstacleIndex::CellLists cell_lists;
  if (obstacles.size() > kFewDiscs) {
    problem.index = &obstacles;
    order = spatial_order(starts);
    // The lanes mostly ask for the discs within a little more than the terms' reach or the safety
    // distance of their states: one cell's list answers that, instead of the discs of the several
    // cells round the point. Built when there are at least as many starts as cells, so that the
    // look-ups it saves outnumber the cells it costs.
    if (starts.size() >= obstacles.cells()) {
      cell_lists =
          obstacles.cell_lists((1.0 + detail::kListMargin) *
                               std::max(problem.finite_reach, problem.settings.safety_distance));
      problem.cell_lists = &cell_lists;
    }
  }
  const LaneFunction kernel = choose_kernel(options.kernel);
  const std::size_t blocks = (starts.size() + kLanes - 1) / kLanes;
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const auto threads = static_cast<std::size_t>(
      std::clamp<long long>(options.threads > 0 ? options.threads : static_cast<int>(hardware), 1,
                            static_cast<long long>(std::max<std::size_t>(blocks, 1))));

  // A map of every start's summary is tens of megabytes, written once: its pages are faulted in
  // and filled while the workers run their first blocks, not before they start (reserving only
  // maps them). Backed by huge pages they cost a few page faults instead of thousands.
  std::vector<RunSummary> results;
  results.reserve(starts.size());
  detail::advise_huge_pages(results.data(), results.capacity() * sizeof(RunSummary));
  // Set once `results` holds a summary per start.
  std::atomic<bool> results_ready{false};
  std::atomic<std::size_t> next_block{0};
  std::atomic<std::size_t> done_blocks{0};
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t running = threads;
  auto stopped = [&] { return options.stop && options.stop->load(std::memory_order_relaxed); };
  auto work = [&] {
    for (std::size_t b = next_block++; b < blocks && !stopped(); b = next_block++) {
      const LaneBlock block = run_kernel(problem, kernel, starts, order, b);
      results_ready.wait(false, std::memory_order_acquire);
      const std::size_t exact =
          store_block(prototype, obstacles, problem, block, starts, order, b, results);
      if (options.exact_runs) *options.exact_runs += exact;
      ++done_blocks;
    }
    const std::lock_guard lock(mutex);
    if (--running == 0) finished.notify_all();
  };
  const auto release_results = [&] {
    results.resize(starts.size());  // within the capacity reserved: it cannot throw
    results_ready.store(true, std::memory_order_release);
    results_ready.notify_all();
  };
  std::vector<std::jthread> workers;
  workers.reserve(threads);
  try {
    for (std::size_t t = 0; t < threads; ++t) workers.emplace_back(work);
  } catch (...) {
    // A thread that cannot start (a process or thread limit): the ones that did must not wait
    // for the summaries for ever, or their joins would hang the error's way out.
    next_block = blocks;
    release_results();
    throw;
  }
  release_results();
  {
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; })) {
      if (options.progress) {
        lock.unlock();
        options.progress(std::min(done_blocks.load() * kLanes, starts.size()), starts.size());
        lock.lock();
      }
    }
  }
  workers.clear();
  if (stopped()) return std::nullopt;
  if (options.progress) options.progress(starts.size(), starts.size());
  return results;
}

}  // namespace apfield
