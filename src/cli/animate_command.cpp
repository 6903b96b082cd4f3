#include "animate_command.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iostream>

#include "exit_codes.h"
#include "long_run.h"

#include "apfield/report/scenario_animation.h"

namespace apfield::cli {
namespace {

/// The smallest animation side: below it, no text of a figure can be read.
constexpr int kMinAnimationSide = 100;

Result<int, std::string> parse_side(std::string_view text, const char* which) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < kMinAnimationSide ||
      value > kMaxAnimationSide) {
    return "--size: the " + std::string(which) + " '" + std::string(text) +
           "' is not a whole number of pixels from " + std::to_string(kMinAnimationSide) + " to " +
           std::to_string(kMaxAnimationSide);
  }
  return value;
}

/// "--size 600" sets the width, "--size 800x450" the width and height.
std::optional<std::string> parse_size(const std::string& size, AnimationOptions& options) {
  if (size.empty()) return std::nullopt;
  const std::size_t x = size.find('x');
  auto width = parse_side(std::string_view(size).substr(0, x), "width");
  if (!width) return width.error();
  options.width = width.value();
  if (x == std::string::npos) return std::nullopt;
  auto height = parse_side(std::string_view(size).substr(x + 1), "height");
  if (!height) return height.error();
  options.height = height.value();
  return std::nullopt;
}

Result<std::vector<AnimationFormat>, std::string> parse_animation_formats(
    const std::vector<std::string>& names) {
  std::vector<AnimationFormat> formats;
  for (const std::string& name : names) {
    const auto format = animation_format_from_string(name);
    if (!format) return "--format: '" + name + "' is not an animation format (gif, webp)";
    if (std::find(formats.begin(), formats.end(), *format) != formats.end()) {
      return "--format: '" + name + "' is named twice";
    }
    formats.push_back(*format);
  }
  if (formats.empty()) formats.push_back(AnimationFormat::gif);
  return formats;
}

}  // namespace

int run_animate(const AnimateOptions& command) {
  AnimationOptions options;
  options.timing = {command.fps, command.duration, command.stride, command.hold};
  auto formats = parse_animation_formats(command.formats);
  if (!formats) {
    std::cerr << "apfield: " << formats.error() << '\n';
    return kExitBadInput;
  }
  options.formats = std::move(formats).value();
  if (const auto problem = parse_size(command.size, options)) {
    std::cerr << "apfield: " << *problem << '\n';
    return kExitBadInput;
  }
  if (!std::filesystem::is_directory(command.out_dir)) {
    std::cerr << "apfield: --out: '" << command.out_dir << "' is not a directory\n";
    return kExitRuntimeFailure;
  }
  const InterruptGuard guard;
  auto files = [&] {
    // Erased when it goes out of scope, before anything else is printed.
    ProgressBar bar("animating", command.quiet);
    return animate_scenario(command.scenario, command.out_dir, options,
                            [&bar](std::size_t done, std::size_t total) {
                              bar.update(done, total);
                              return !interrupted();
                            });
  }();
  if (!files && interrupted()) {
    std::cerr << "apfield: " << kInterruptedMessage << '\n';
    return kExitInterrupted;
  }
  if (!files) {
    std::cerr << "apfield: " << files.error().message << '\n';
    return files.error().bad_input ? kExitBadInput : kExitRuntimeFailure;
  }
  if (const auto error = write_files_atomically(files.value())) {
    std::cerr << "apfield: " << *error << '\n';
    return kExitRuntimeFailure;
  }
  for (const FileContent& file : files.value()) {
    std::cout << file.path.string() << " (" << file.content.size() << " bytes)\n";
  }
  return kExitOk;
}

}  // namespace apfield::cli
