#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apfield/core/result.h"
#include "apfield/figure/animation_builder.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/io/atomic_file.h"
#include "apfield/render2d/animation.h"
#include "apfield/report/report.h"

namespace apfield {

/// How a scenario is animated.
struct AnimationOptions {
  AnimationTiming timing;
  std::optional<int> width;   ///< px; unset: the figure's own. The figure keeps its layout.
  std::optional<int> height;  ///< px; set with a width, the figure is laid out at that shape
  std::vector<AnimationFormat> formats{AnimationFormat::gif};
};

/// The runs animated, as `spec` draws them, in each format as out_dir/STEM.EXT, in memory.
Result<std::vector<FileContent>, Error> animation_files(const FigureSpec& spec,
                                                        const std::vector<FigureRun>& runs,
                                                        const std::filesystem::path& out_dir,
                                                        const std::string& stem,
                                                        const AnimationOptions& options,
                                                        const FrameProgress& progress = {});

/// Loads and simulates a scenario file and animates its runs, in memory. Fails as bad_input
/// when the file draws no trajectory: a basin map, a sweep, a surface, or a figure without `path`.
Result<std::vector<FileContent>, Error> animate_scenario(const std::filesystem::path& scenario_file,
                                                         const std::filesystem::path& out_dir,
                                                         const AnimationOptions& options,
                                                         const FrameProgress& progress = {});

}  // namespace apfield
