#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "apfield/core/basin.h"
#include "apfield/figure/sweep_figure.h"

namespace apfield {

/// The header line of a basin CSV: `x,y,outcome,` then every metric (no newline).
std::string basin_csv_header();

/// One basin CSV row (with its newline): the cell's start position, then the run's summary.
std::string basin_csv_row(const Vec2& start, const RunSummary& run, double dt);

/// Appends basin_csv_row(start, run, dt) to `out`, formatting in place.
void append_basin_csv_row(std::string& out, const Vec2& start, const RunSummary& run, double dt);

/// The basin CSV rows of `runs`, the runs of cells first_cell, first_cell + 1, ... of a
/// grid x grid map over `workspace`, formatted on every core: consecutive blocks of rows, one per
/// thread, to be written one after the other.
std::vector<std::string> basin_csv_blocks(const Workspace& workspace, int grid,
                                          std::size_t first_cell, std::span<const RunSummary> runs,
                                          double dt);

/// A sweep CSV: a header with the swept keys, `outcome` and every metric, then one row per run
/// with the values it had (as YAML flow text, quoted where they hold a comma).
std::string sweep_csv(const SweepPlan& plan, const std::vector<SimulationResult>& results);

}  // namespace apfield
