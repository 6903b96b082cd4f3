#pragma once

#include <string>
#include <vector>

namespace apfield::cli {

/// What `apfield render` was asked to do.
struct RenderOptions {
  std::string scenario;
  std::string out_dir = ".";
  std::vector<std::string> formats;  ///< empty: the figure section's formats
};

/// Renders one scenario file; prints what it wrote. Returns the exit code.
int run_render(const RenderOptions& options);

}  // namespace apfield::cli
