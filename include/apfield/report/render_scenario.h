#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apfield/core/error.h"
#include "apfield/core/metric.h"
#include "apfield/core/outcome.h"
#include "apfield/core/result.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_style.h"
#include "apfield/figure/image_format.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/scenario_file.h"

namespace apfield {

/// How one run of a rendered scenario ended.
struct RunRecord {
  std::string label;  ///< empty for a file that varies nothing
  Outcome outcome = Outcome::max_steps;
  double outcome_time = 0.0;  ///< s
  RunMetrics metrics;
  std::string json;  ///< the run's outcome and metrics as `apfield simulate --json` writes them;
                     ///< empty when not asked for (RenderOverrides::run_json)
};

/// A scenario file drawn to disk.
struct RenderedScenario {
  std::string stem;  ///< the file name without .yaml: the outputs' name
  std::filesystem::path scenario_file;
  std::string scenario_sha256;
  std::string title;
  std::string caption;
  std::string parameters;  ///< the parameter line
  std::string varied_key;  ///< empty when the file varies nothing
  std::vector<RunRecord> runs;
  std::vector<std::string> notes;    ///< sentences for the gallery (a basin map's outcome shares)
  std::vector<FileContent> outputs;  ///< the drawn files (out_dir/STEM.EXT), a sweep's CSV first
  Figure figure;                     ///< what was drawn (for the report document)
  double dpi = 100.0;                ///< PNG pixels per inch: figure.dpi, else its style's
};

/// What the command line changes in how a scenario file is drawn.
struct RenderOverrides {
  std::optional<std::vector<ImageFormat>> formats;  ///< unset: the figure section's `formats`
  std::optional<StyleName> style;                   ///< unset: the figure section's `style`
  bool animate = false;  ///< a trajectory figure's animation too, as out_dir/STEM.gif
  bool run_json = true;  ///< each run's RunRecord::json, for a manifest (StudyOptions::run_json)
  const std::atomic<bool>* stop = nullptr;  ///< when set, a sweep or basin map ends early: the
                                            ///< interrupted error (StudyOptions::stop)
  std::function<void(std::size_t done, std::size_t total)> progress;  ///< StudyOptions::progress
};

/// Loads, simulates and draws one scenario file, in memory, as out_dir/STEM.EXT for each format,
/// with `overrides` applied; the animation, when asked for, comes after the figure's files.
Result<RenderedScenario, Error> render_scenario(const std::filesystem::path& scenario_file,
                                                const std::filesystem::path& out_dir,
                                                const RenderOverrides& overrides = {});

/// render_scenario of `document`, already loaded from `scenario_file`.
Result<RenderedScenario, Error> render_scenario(ScenarioDocument document,
                                                const std::filesystem::path& scenario_file,
                                                const std::filesystem::path& out_dir,
                                                const RenderOverrides& overrides = {});

/// render_scenario, then writes all of its files or none.
Result<RenderedScenario, Error> render_scenario_file(const std::filesystem::path& scenario_file,
                                                     const std::filesystem::path& out_dir,
                                                     const RenderOverrides& overrides = {});

/// The SHA-256 of `bytes`, as 64 hex digits.
std::string sha256_hex(const std::string& bytes);

/// The SHA-256 of what a scenario document's results depend on, as 64 hex digits: its text, and
/// after it each of its maps as read (size, resolution, origin, how unknown cells count, and every
/// cell). Without a map, the SHA-256 of its text.
std::string scenario_sha256(const ScenarioDocument& document);

}  // namespace apfield
