#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/core/basin.h"
#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/sweep_figure.h"
#include "apfield/io/atomic_file.h"

namespace apfield {

/// The header line of a basin CSV: `x,y,outcome,` then every metric (no newline).
std::string basin_csv_header();

/// One basin CSV row (with its newline): the cell's start position, then the run's summary.
std::string basin_csv_row(const Vec2& start, const RunSummary& run, double dt);

/// Appends basin_csv_row(start, run, dt) to `out`, formatting in place.
void append_basin_csv_row(std::string& out, const Vec2& start, const RunSummary& run, double dt);

/// A CRC-32 (zlib's, the one `crc32 FILE` prints) computed piece by piece: what a shard's sidecar
/// records of its CSV.
class Crc32 {
 public:
  /// Adds `bytes` after those added so far.
  void update(std::string_view bytes);
  /// The CRC-32 of every byte added.
  std::uint32_t value() const { return value_; }

 private:
  std::uint32_t value_ = 0;
};

/// A basin CSV written as the map is made, into a StagedFile: the header, then rows formatted on
/// every core, a few thousand per thread at a time into buffers kept from one call to the next,
/// written in order.
class BasinCsvWriter {
 public:
  /// Stages the file and writes the header; the runtime_failure naming `target` when it cannot.
  static Result<BasinCsvWriter, Error> create(const std::filesystem::path& target);

  /// Appends the rows of `runs`, the runs of cells first_cell, first_cell + 1, ... of a
  /// grid x grid map over `workspace`; the runtime_failure naming the target.
  std::optional<Error> append_rows(const Workspace& workspace, int grid, std::size_t first_cell,
                                   std::span<const RunSummary> runs, double dt);

  std::uint64_t rows() const { return rows_; }          ///< data rows written
  std::uint64_t bytes() const { return bytes_; }        ///< bytes written, header included
  std::uint32_t crc32() const { return crc_.value(); }  ///< of every byte written

  /// The staged file, to be committed with the study's other outputs.
  StagedFile release() && { return std::move(file_); }

 private:
  explicit BasinCsvWriter(StagedFile file) : file_(std::move(file)) {}
  std::optional<Error> append(std::string_view bytes);

  StagedFile file_;
  Crc32 crc_;
  std::uint64_t rows_ = 0;
  std::uint64_t bytes_ = 0;
  std::vector<std::string> blocks_;  ///< one per thread
};

/// A sweep CSV: a header with the swept keys, `outcome` and every metric, then one row per run
/// with the values it had (as YAML flow text, quoted where they hold a comma).
std::string sweep_csv(const SweepPlan& plan, const std::vector<SimulationResult>& results);

}  // namespace apfield
