#pragma once

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace apfield::cli {

/// What `apfield basin` (and `apfield merge`) were asked to do.
struct BasinOptions {
  std::string scenario;
  std::optional<int> grid;           ///< replaces basin.grid
  std::optional<double> heading;     ///< replaces basin.heading
  std::optional<int> headings;       ///< replaces basin.headings
  std::optional<std::string> color;  ///< outcome or time; replaces basin.color
  std::string out_dir = ".";
  std::string csv;  ///< empty: no CSV
  std::vector<std::string> formats;
  std::string shard;                     ///< "K/N"; empty: the whole map
  std::vector<std::string> shard_files;  ///< merge: the shards' CSV files
  bool quiet = false;
};

/// What `apfield sweep` was asked to do.
struct SweepOptions {
  std::string scenario;
  std::vector<std::string> sets;  ///< PATH=VALUES
  std::optional<std::string> metric;
  std::string out_dir = ".";
  std::string csv;
  std::vector<std::string> formats;
  bool quiet = false;
};

/// Simulates the basin map (or one shard of it) and writes its figure and CSV. Returns the exit
/// code.
int run_basin(const BasinOptions& options);

/// Combines shard CSV files into the CSV and figure that one unsharded run writes.
int run_merge(const BasinOptions& options);

/// Runs a parameter sweep and writes its figure and CSV.
int run_sweep(const SweepOptions& options);

/// Adds `apfield basin`, its options and its run, to the command line.
void add_basin_command(CLI::App& app);

/// Adds `apfield merge`, its options and its run, to the command line.
void add_merge_command(CLI::App& app);

/// Adds `apfield sweep`, its options and its run, to the command line.
void add_sweep_command(CLI::App& app);

}  // namespace apfield::cli
