#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "apfield/core/basin.h"
#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/core/scenario.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/figure/sweep_figure.h"

namespace apfield {

/// The largest scenario file apfield reads, bytes: hand-written scenarios are a few hundred bytes,
/// and the limit keeps a mistaken path (a log, an image) from being parsed at all.
inline constexpr std::size_t kMaxScenarioFileBytes = 1 << 20;

/// The longest Euler step a scenario may take, s: beyond it a step skips everything a robot in a
/// 10 m workspace could do in a minute.
inline constexpr double kMaxTimeStep = 60.0;

/// The largest number of obstacles (discs and polygons) one scenario may list: each costs work at
/// every step.
inline constexpr std::size_t kMaxObstacles = 10'000;

/// The most runs one sweep may ask for: each is a full simulation.
inline constexpr std::size_t kMaxSweepRuns = 100'000;

/// The most values one swept key may take.
inline constexpr std::size_t kMaxSweepValues = 1'000;

/// The most obstacles a sweep's runs may hold in all, a polygon counting as many as it has
/// vertices: each run keeps a copy of its scenario, so 100,000 runs of 10,000 discs would take
/// minutes to read and 24 GB to hold.
inline constexpr std::size_t kMaxSweepObstacles = 1'000'000;

/// One run of a scenario file: the scenario with one value of the varied key set.
struct ScenarioRun {
  std::string label;  ///< e.g. "β = 20"; empty when the file varies nothing
  Scenario scenario;
};

/// A file that runs its scenario once, as written.
struct SingleRun {};

/// A file whose `figure.vary` runs its scenario once per value of one key.
struct VariedRuns {
  std::string varied_key;         ///< the key path `figure.vary` changes
  std::vector<ScenarioRun> runs;  ///< one per value, in the file's order
};

/// What a scenario file runs: its scenario once, once per `figure.vary` value, a sweep (the
/// `sweep:` section or the command line's --set) or a basin map (the `basin:` section).
using ScenarioStudy = std::variant<SingleRun, VariedRuns, SweepPlan, BasinSpec>;

/// Everything a scenario file says: the scenario as written, how to draw it, and what it runs.
struct ScenarioDocument {
  Scenario scenario;
  FigureSpec figure;
  ScenarioStudy study;
  std::string text;  ///< the file's text as read, for what records its provenance (hashes)
  /// Where the file's relative paths (`map.file`) lead from: its folder; empty for text read
  /// without a file, whose paths lead from the current directory.
  std::filesystem::path folder;
  /// Every map its scenarios use (as written, varied or swept), in the order first read: with
  /// `text`, what its results depend on.
  std::vector<std::shared_ptr<const ObstacleMap>> maps;
};

/// The rules a basin map's options obey, wherever they are given (the `basin:` section or the
/// command line), in the order they are checked.
enum class BasinRule {
  square_workspace,        ///< the N x N cells are square
  heading_needs_unicycle,  ///< only a unicycle has a start heading
  one_heading_option,      ///< a heading, or a number of headings, not both
};

/// The first rule a basin map of `scenario` breaks with these heading options, if any.
std::optional<BasinRule> broken_basin_rule(const Scenario& scenario, bool heading, bool headings);

/// What the command line adds to a sweep: `--set PATH=VALUES` (replacing the file's `sweep.set`)
/// and `--metric NAME` (replacing `sweep.metric`).
struct SweepRequest {
  std::vector<std::string> sets;
  std::optional<std::string> metric;
};

/// Reads and checks a whole scenario file, figure section, variations, sweep and basin sections
/// included, and the map it names (relative to the file's folder); `sweep` adds the command
/// line's sweep (and makes the document a sweep).
Result<ScenarioDocument, Error> load_scenario_document(const std::filesystem::path& path,
                                                       const SweepRequest& sweep = {});

/// The same for text in memory, checked as a file's is (at most kMaxScenarioFileBytes, UTF-8);
/// `file_name` is used in error messages only, and relative map paths lead from `folder` (empty:
/// the current directory).
Result<ScenarioDocument, Error> parse_scenario_document(std::string_view yaml,
                                                        const std::string& file_name,
                                                        const SweepRequest& sweep = {},
                                                        const std::filesystem::path& folder = {});

/// Reads and checks a scenario file (YAML, schema in docs/scenarios.md). Every error names the
/// file, line and column, what is wrong and what is allowed.
Result<Scenario, Error> load_scenario(const std::filesystem::path& path);

/// The same for YAML text already in memory; `file_name` is used in error messages only.
Result<Scenario, Error> parse_scenario(std::string_view yaml, const std::string& file_name);

}  // namespace apfield
