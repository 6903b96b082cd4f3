#include "apfield/io/study_output.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <thread>

#include "apfield/core/number_format.h"
#include "apfield/io/run_output.h"

namespace apfield {
namespace {

/// Fewer rows than this are formatted on one thread: starting another costs more.
constexpr std::size_t kMinRowsPerBlock = 4096;

/// About the length of a basin CSV row, to reserve each block once.
constexpr std::size_t kRowBytesEstimate = 200;

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string basin_csv_header() { return "x,y," + summary_csv_header(); }

std::string basin_csv_row(const Vec2& start, const RunSummary& run, double dt) {
  std::string row;
  append_basin_csv_row(row, start, run, dt);
  return row;
}

void append_basin_csv_row(std::string& out, const Vec2& start, const RunSummary& run, double dt) {
  std::array<char, 2 * 32 + 2> position{};
  char* end = std::to_chars(position.data(), position.data() + 32, start.x()).ptr;
  *end++ = ',';
  end = std::to_chars(end, end + 32, start.y()).ptr;
  *end++ = ',';
  out.append(position.data(), end);
  append_summary_csv_cells(out, run, dt);
  out += '\n';
}

std::vector<std::string> basin_csv_blocks(const Workspace& workspace, int grid,
                                          std::size_t first_cell, std::span<const RunSummary> runs,
                                          double dt) {
  const std::size_t threads = std::clamp<std::size_t>(
      runs.size() / kMinRowsPerBlock, 1, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> blocks(threads);
  {
    std::vector<std::jthread> workers;
    for (std::size_t t = 0; t < threads; ++t) {
      workers.emplace_back([&, t] {
        const IndexRange rows =
            shard_range(runs.size(), {static_cast<int>(t), static_cast<int>(threads)});
        std::string& block = blocks[t];
        block.reserve(rows.size() * kRowBytesEstimate);
        for (std::size_t r = rows.begin; r < rows.end; ++r) {
          append_basin_csv_row(block, cell_center(workspace, grid, first_cell + r), runs[r], dt);
        }
      });
    }
  }
  return blocks;
}

std::string sweep_csv(const SweepPlan& plan, const std::vector<SimulationResult>& results) {
  std::string csv;
  for (const SweepAxis& axis : plan.axes) csv += csv_field(axis.key) + ',';
  csv += summary_csv_header() + '\n';
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    const SweepRun& run = plan.runs[r];
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      csv += csv_field(plan.axes[a].values[run.value_index[a]]) + ',';
    }
    csv += summary_csv_cells(results[r], run.scenario.simulation.settings.dt) + '\n';
  }
  return csv;
}

}  // namespace apfield
