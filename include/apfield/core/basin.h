#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "apfield/core/batch_simulation.h"
#include "apfield/core/scenario.h"

namespace apfield {

/// The largest basin grid side: 4 million starts, about 1.2 billion robot-steps at the lab's 299.
inline constexpr int kMaxBasinGrid = 2000;

/// The most start headings one unicycle map may take its worst case over.
inline constexpr int kMaxBasinHeadings = 64;

/// What a basin map simulates.
struct BasinSpec {
  int grid = 100;                 ///< cells along each side of the workspace, 2..kMaxBasinGrid
  std::optional<double> heading;  ///< unicycle start heading, rad; unset: the scenario's
  int headings = 1;               ///< > 1: the worst case over this many headings, evenly spaced
                                  ///< from -pi (unicycle only)
};

/// A deterministic slice of a batch of work: shard `index` (0-based) of `count`.
struct Shard {
  int index = 0;
  int count = 1;
};

/// A half-open range of cell indices.
struct IndexRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
};

/// The cells shard `shard` computes out of `total`: consecutive, and together the shards cover
/// every cell once. Precondition: 0 <= index < count.
IndexRange shard_range(std::size_t total, Shard shard);

/// The centre of cell `index` of a size x size grid over the workspace, cells numbered row by row
/// from the bottom-left: the double nearest the exact centre when the bounds are whole numbers.
Vec2 cell_center(const Workspace& workspace, int size, std::size_t index);

/// The headings a map runs from: the spec's, or evenly spaced ones for a worst case.
std::vector<double> basin_headings(const BasinSpec& spec, const Scenario& scenario);

/// True when run a is worse than run b: collided, diverged, stalled, oscillating, max_steps,
/// reached, in that order; among reached runs the later to settle.
bool is_worse(const RunSummary& a, const RunSummary& b);

/// Simulates from the centre of each cell in `cells` (of spec.grid x spec.grid), for each heading,
/// keeping a cell's worst run. Empty when stopped.
std::optional<std::vector<RunSummary>> simulate_basin(const Scenario& scenario,
                                                      const BasinSpec& spec, IndexRange cells,
                                                      const BatchOptions& options = {});

}  // namespace apfield
