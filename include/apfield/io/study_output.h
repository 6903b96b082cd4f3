#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/core/basin.h"
#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/basin_figure.h"
#include "apfield/figure/sweep_figure.h"

namespace apfield {

/// The header line of a basin CSV: `x,y,outcome,` then every metric (no newline).
std::string basin_csv_header();

/// One basin CSV row (with its newline): the cell's start position, then the run's summary.
std::string basin_csv_row(const Vec2& start, const RunSummary& run, double dt);

/// A sweep CSV: a header with the swept keys, `outcome` and every metric, then one row per run
/// with the values it had (as YAML flow text, quoted where they hold a comma).
std::string sweep_csv(const SweepPlan& plan, const std::vector<SimulationResult>& results);

/// One data row of a basin CSV as `apfield merge` reads it back.
struct BasinRow {
  Vec2 start;
  BasinCell cell;
  std::optional<double> path_length;  ///< m, as the row holds it
  std::string text;                   ///< the row exactly as read, newline included
};

/// The data rows of a basin CSV file's text (its header checked); `file` names it in errors.
Result<std::vector<BasinRow>, Error> parse_basin_csv(std::string_view text,
                                                     const std::string& file);

/// The data rows of a basin CSV file, read as parse_basin_csv reads text.
Result<std::vector<BasinRow>, Error> load_basin_csv(const std::filesystem::path& file);

/// A whole basin map put back together from the CSV rows of its shards.
struct MergedBasin {
  BasinMap map;
  std::string csv;  ///< the CSV one unsharded run writes
};

/// Reassembles the rows of every shard (one list per shard file, the files in any order) into the
/// map of `scenario` that `spec` (its grid aside) draws, or says why the shards do not make one:
/// a shard missing or given twice, a row off the cell centres, or a shard whose first row
/// `scenario` does not give (another scenario, or other heading options). `grid`: the side the
/// shards must hold, when the command line names one.
Result<MergedBasin, std::string> merge_basin_shards(
    const Scenario& scenario, const BasinSpec& spec,
    const std::vector<std::vector<BasinRow>>& shards, std::optional<int> grid);

}  // namespace apfield
