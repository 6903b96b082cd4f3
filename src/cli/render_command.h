#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace apfield::cli {

/// What `apfield render` was asked to do.
struct RenderOptions {
  std::string scenario;
  std::string out_dir = ".";
  std::vector<std::string> formats;  ///< empty: the figure section's formats
  std::string style;                 ///< empty: the figure section's style
};

/// Renders one scenario file; prints what it wrote. Returns the exit code.
int run_render(const RenderOptions& options);

/// Adds `apfield render`, its options and its run, to the command line.
void add_render_command(CLI::App& app);

}  // namespace apfield::cli
