#include "apfield/io/study_output.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <thread>

#include <zlib.h>

#include "apfield/core/number_format.h"
#include "apfield/io/run_output.h"

namespace apfield {
namespace {

/// The rows a thread formats at a time into its buffer: about 640 kB.
constexpr std::size_t kRowsPerBlock = 4096;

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

void Crc32::update(std::string_view bytes) {
  value_ = static_cast<std::uint32_t>(
      crc32_z(value_, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

Result<BasinCsvWriter, Error> BasinCsvWriter::create(const std::filesystem::path& target) {
  auto file = StagedFile::create(target);
  if (!file) return file.error();
  BasinCsvWriter writer(std::move(file).value());
  if (auto error = writer.append(basin_csv_header() + '\n')) return *error;
  return writer;
}

std::optional<Error> BasinCsvWriter::append(std::string_view bytes) {
  crc_.update(bytes);
  bytes_ += bytes.size();
  return file_.append(bytes);
}

std::optional<Error> BasinCsvWriter::append_rows(const Workspace& workspace, int grid,
                                                 std::size_t first_cell,
                                                 std::span<const RunSummary> runs, double dt) {
  const std::size_t threads =
      std::clamp<std::size_t>((runs.size() + kRowsPerBlock - 1) / kRowsPerBlock, 1,
                              std::max(1u, std::thread::hardware_concurrency()));
  if (blocks_.size() < threads) blocks_.resize(threads);
  // Each round formats `threads` consecutive blocks of rows side by side, then writes them in
  // order: the buffers stay small and warm instead of growing to the size of the file.
  for (std::size_t round = 0; round < runs.size(); round += threads * kRowsPerBlock) {
    const auto format = [&](std::size_t t) {
      std::string& block = blocks_[t];
      block.clear();
      const std::size_t begin = std::min(runs.size(), round + t * kRowsPerBlock);
      const std::size_t end = std::min(runs.size(), begin + kRowsPerBlock);
      for (std::size_t r = begin; r < end; ++r) {
        append_basin_csv_row(block, cell_center(workspace, grid, first_cell + r), runs[r], dt);
      }
    };
    {
      std::vector<std::jthread> helpers;
      for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(format, t);
      format(0);
    }
    for (std::size_t t = 0; t < threads; ++t) {
      if (auto error = append(blocks_[t])) return error;
    }
  }
  rows_ += runs.size();
  return std::nullopt;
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
