#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/core/sweep_plan.h"
#include "apfield/figure/basin_figure.h"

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
  std::string text;  ///< the row exactly as read, newline included
};

/// The data rows of a basin CSV file's text (its header checked); `file` names it in errors.
Result<std::vector<BasinRow>, Error> parse_basin_csv(std::string_view text,
                                                     const std::string& file);

}  // namespace apfield
