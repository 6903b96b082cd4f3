#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "apfield/core/basin.h"
#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/core/scenario.h"
#include "apfield/core/sweep_plan.h"
#include "apfield/figure/figure_builder.h"

namespace apfield {

/// The largest scenario file apfield reads, bytes: hand-written scenarios are a few hundred bytes,
/// and the limit keeps a mistaken path (a log, an image) from being parsed at all.
inline constexpr std::size_t kMaxScenarioFileBytes = 1 << 20;

/// The longest Euler step a scenario may take, s: beyond it a step skips everything a robot in a
/// 10 m workspace could do in a minute.
inline constexpr double kMaxTimeStep = 60.0;

/// The largest number of obstacles one scenario may hold: each costs work at every step.
inline constexpr std::size_t kMaxObstacles = 10'000;

/// One run of a scenario file: the scenario with one value of the varied key set.
struct ScenarioRun {
  std::string label;  ///< e.g. "β = 20"; empty when the file varies nothing
  Scenario scenario;
};

/// Everything a scenario file says: the scenario as written, how to draw it, and the runs its
/// `figure.vary` asks for (just the scenario itself when it varies nothing).
struct ScenarioDocument {
  Scenario scenario;
  FigureSpec figure;
  std::string varied_key;  ///< the key path `figure.vary` changes, empty for none
  std::vector<ScenarioRun> runs;
  std::optional<SweepPlan> sweep;  ///< the `sweep:` section (or the command line's --set)
  std::optional<BasinSpec> basin;  ///< the `basin:` section
  std::string text;  ///< the file's text as read, for what records its provenance (hashes)
};

/// Reads and checks a whole scenario file, figure section, variations, sweep and basin sections
/// included; `sweep` adds the command line's sweep (and makes the document a sweep).
Result<ScenarioDocument, Error> load_scenario_document(const std::filesystem::path& path,
                                                       const SweepRequest& sweep = {});

/// The same for text in memory, checked as a file's is (at most kMaxScenarioFileBytes, UTF-8);
/// `file_name` is used in error messages only.
Result<ScenarioDocument, Error> parse_scenario_document(std::string_view yaml,
                                                        const std::string& file_name,
                                                        const SweepRequest& sweep = {});

/// Reads and checks a scenario file (YAML, schema in README.md). Every error names the file, line
/// and column, what is wrong and what is allowed.
Result<Scenario, Error> load_scenario(const std::filesystem::path& path);

/// The same for YAML text already in memory; `file_name` is used in error messages only.
Result<Scenario, Error> parse_scenario(std::string_view yaml, const std::string& file_name);

}  // namespace apfield
