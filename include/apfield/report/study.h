#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "apfield/core/basin.h"
#include "apfield/core/result.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/figure/image_format.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/scenario_file.h"
#include "apfield/io/study_output.h"
#include "apfield/report/render_scenario.h"

namespace apfield {

/// What the command line changes in a basin map (`apfield basin`, `apfield merge`).
struct BasinOverrides {
  std::optional<int> grid;                ///< replaces basin.grid
  std::optional<double> heading;          ///< replaces basin.heading, rad
  std::optional<int> headings;            ///< replaces basin.headings
  std::optional<BasinColoring> coloring;  ///< replaces basin.color
};

/// The document as a basin map: its `basin:` section, or a file that runs its scenario once, with
/// `overrides` applied. `grid_known`: the grid comes from elsewhere (the shards being merged), so
/// a file without a `basin:` section needs no --grid. Bad input for a sweep, a `figure.vary`, or
/// options the scenario cannot take; `scenario_file` names the file in the message.
Result<ScenarioDocument, Error> basin_document(ScenarioDocument document,
                                               const std::string& scenario_file,
                                               const BasinOverrides& overrides, bool grid_known);

/// The document when it is a sweep, or bad input saying there is nothing to sweep.
Result<ScenarioDocument, Error> sweep_document(ScenarioDocument document,
                                               const std::string& scenario_file);

/// A basin map's cells simulated here: the whole map, or only one shard's cells (then only the
/// CSV rows are made, and StudyOptions::table must be given).
struct SimulatedCells {
  std::optional<Shard> shard;
};

/// A basin map's cells read back from the CSV files of all its shards (each with its sidecar).
struct MergedCells {
  std::vector<std::filesystem::path> shard_files;  ///< in any order
  std::optional<int> grid;  ///< the side the shards must hold, when the command line names one
};

/// Where a basin map's cells come from.
using BasinCells = std::variant<SimulatedCells, MergedCells>;

/// How a scenario document is run and what of it is drawn.
struct StudyOptions {
  std::filesystem::path scenario_file;  ///< names the outputs (its stem) and the runs' records
  std::filesystem::path out_dir = ".";  ///< where the figure files go
  std::optional<std::vector<ImageFormat>> formats;  ///< unset: the figure section's
  std::optional<std::filesystem::path> table;       ///< where a sweep's or basin map's CSV goes;
                                                    ///< unset: no CSV
  BasinCells cells;                                 ///< a basin map's cells
  bool animate = false;  ///< a trajectory figure's animation too, as out_dir/STEM.gif
  /// Each run's RunRecord::json; false leaves it empty for a caller that writes no manifest (U's
  /// critical points in it were a tenth of a cold `apfield render`).
  bool run_json = true;
  const std::atomic<bool>* stop = nullptr;  ///< when set, a sweep or basin map ends early (Ctrl-C)
  std::function<void(std::size_t done, std::size_t total)> progress;  ///< a sweep's or basin
                                                                      ///< map's runs done
};

/// How fast a basin map's cells were simulated.
struct Throughput {
  std::size_t runs = 0;    ///< cells simulated
  double robot_steps = 0;  ///< over every heading
  double seconds = 0;      ///< wall clock, s
};

/// What running a scenario document gave, in memory, to be written.
struct StudyOutput {
  Figure figure;                              ///< what was drawn; empty for a shard
  std::vector<FileContent> figures;           ///< the figure in each format, then its animation
  std::optional<FileContent> table;           ///< a sweep's CSV, when StudyOptions::table is given
  std::optional<StagedFile> basin_table;      ///< a basin map's CSV, when StudyOptions::table is
                                              ///< given: written while the map was made, in place
                                              ///< once committed
  std::optional<FileContent> shard_identity;  ///< a shard's sidecar, beside its CSV
  std::vector<RunRecord> runs;                ///< each simulated run (not a basin map's cells)
  std::string parameters;          ///< the parameter line; empty when the figure has none
  std::string varied_key;          ///< the key `figure.vary` changes, empty for none
  std::vector<std::string> notes;  ///< sentences for the gallery (a basin map's outcome shares)
  std::string summary;             ///< what `apfield sweep`, `basin` and `merge` print first
  std::optional<Throughput> throughput;  ///< for a basin map whose cells were simulated
};

/// Runs a scenario document, whichever study it holds (one run, its `figure.vary` runs, a sweep
/// or a basin map), and draws it. Empty when `options.stop` ended it; a failure's message does not
/// name the scenario file.
Result<std::optional<StudyOutput>, Error> run_study(const ScenarioDocument& document,
                                                    const StudyOptions& options);

}  // namespace apfield
