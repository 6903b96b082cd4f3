#pragma once

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace apfield::cli {

/// What `apfield animate` was asked to do.
struct AnimateOptions {
  std::string scenario;
  std::string out_dir = ".";
  std::vector<std::string> formats;  ///< empty: gif
  double fps = 25.0;
  std::optional<double> duration;  ///< s of motion
  std::optional<int> stride;       ///< steps per frame
  double hold = 2.0;               ///< s on the last frame
  std::string size;                ///< "W" or "WxH" px; empty: the default width
  bool quiet = false;
};

/// Animates one scenario file into DIR/STEM.gif (and .webp); prints what it wrote. Returns the
/// exit code.
int run_animate(const AnimateOptions& options);

/// Adds `apfield animate`, its options and its run, to the command line.
void add_animate_command(CLI::App& app);

}  // namespace apfield::cli
