#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/core/basin.h"
#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/basin_figure.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/study_output.h"

namespace apfield {

/// What a shard CSV of a basin map is, as its sidecar (CSV.meta.json) says.
struct ShardIdentity {
  std::string scenario_sha256;    ///< of the scenario file's text, as the report's manifest has it
  int grid = 0;                   ///< cells along each side of the whole map
  std::optional<double> heading;  ///< the --heading it ran with, rad
  int headings = 1;               ///< the --headings it ran with
  Shard shard;                    ///< which slice it holds (index from 0; files count from 1)
  std::uint64_t rows = 0;         ///< data rows, one per cell of the slice
  std::uint64_t bytes = 0;        ///< the CSV file's size, header line included
  std::uint32_t crc32 = 0;        ///< the CRC-32 of the whole CSV file
};

/// Where the identity of the shard CSV `csv` goes: `csv` with `.meta.json` added.
std::filesystem::path shard_sidecar_path(const std::filesystem::path& csv);

/// The sidecar's text: one JSON object with the identity's fields.
std::string shard_sidecar_json(const ShardIdentity& identity);

/// The identity of the shard CSV `csv`, from its sidecar; bad input naming the sidecar when it is
/// missing or not one apfield wrote.
Result<ShardIdentity, Error> load_shard_identity(const std::filesystem::path& csv);

/// What every shard of a merge must agree with.
struct MergeRequest {
  std::string scenario_file;      ///< as the user named it, for messages
  std::string scenario_sha256;    ///< of its text
  std::optional<double> heading;  ///< the heading options merge was given
  int headings = 1;
  std::optional<int> grid;  ///< the side the shards must hold, when the command line names one
};

/// The shard files of one whole map, checked against each other.
struct ShardSet {
  int grid = 0;                              ///< cells along each side
  std::vector<std::filesystem::path> files;  ///< in shard order
  std::vector<ShardIdentity> identities;     ///< the same order
};

/// Reads every file's sidecar and checks, without reading the rows, that the files are the shards
/// of one map of `request`'s scenario and options, each given once and none missing, and each as
/// long as apfield wrote it; else bad input naming the file (or the missing shards, by number).
Result<ShardSet, Error> check_shard_set(const std::vector<std::filesystem::path>& files,
                                        const MergeRequest& request);

/// Reads the shards' rows in cell order, checking each file against its CRC-32 and row count,
/// and writes them after one header into `csv` when given (several shards at a time, in large
/// blocks; memory does not grow with the shards' size); returns the map's cells, or bad input
/// naming the first shard, in shard order, that was changed since apfield wrote it.
Result<BasinMap, Error> merge_shards(const ShardSet& set, StagedFile* csv);

}  // namespace apfield
