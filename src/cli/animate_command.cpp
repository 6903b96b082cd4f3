#include "animate_command.h"

#include <algorithm>
#include <charconv>
#include <iostream>
#include <memory>

#include "command.h"
#include "exit_codes.h"
#include "long_run.h"

#include "apfield/io/atomic_file.h"
#include "apfield/report/scenario_animation.h"

namespace apfield::cli {
namespace {

/// The smallest animation side: below it, no text of a figure can be read.
constexpr int kMinAnimationSide = 100;

Result<int, Error> parse_side(std::string_view text, const char* which) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < kMinAnimationSide ||
      value > kMaxAnimationSide) {
    return Error{ErrorKind::bad_input,
                 "--size: the " + std::string(which) + " '" + std::string(text) +
                     "' is not a whole number of pixels from " + std::to_string(kMinAnimationSide) +
                     " to " + std::to_string(kMaxAnimationSide)};
  }
  return value;
}

/// "--size 600" sets the width, "--size 800x450" the width and height.
std::optional<Error> parse_size(const std::string& size, AnimationOptions& options) {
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

Result<std::vector<AnimationFormat>, Error> parse_animation_formats(
    const std::vector<std::string>& names) {
  std::vector<AnimationFormat> formats;
  for (const std::string& name : names) {
    const auto format = animation_format_from_string(name);
    if (!format) {
      return Error{ErrorKind::bad_input,
                   "--format: '" + name + "' is not an animation format (gif, webp)"};
    }
    if (std::find(formats.begin(), formats.end(), *format) != formats.end()) {
      return Error{ErrorKind::bad_input, "--format: '" + name + "' is named twice"};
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
  if (!formats) return fail(formats.error());
  options.formats = std::move(formats).value();
  if (const auto problem = parse_size(command.size, options)) return fail(*problem);
  if (const auto error = check_out_folder(command.out_dir, "--out")) return fail(*error);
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
  if (!files && interrupted()) return fail({ErrorKind::interrupted, kInterruptedMessage});
  if (!files) return fail(files.error());
  if (const auto error = create_folder(command.out_dir)) return fail(*error);
  if (const auto error = write_files_atomically(files.value())) return fail(*error);
  for (const FileContent& file : files.value()) {
    std::cout << file.path.string() << " (" << file.content.size() << " bytes)\n";
  }
  return kExitOk;
}

void add_animate_command(CLI::App& app) {
  auto options = std::make_shared<AnimateOptions>();
  CLI::App* command = app.add_subcommand(
      "animate",
      "Animate a scenario file's run: the robot moving over the field, into DIR/STEM.gif.");
  command->add_option("SCENARIO", options->scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  command->add_option("--out", options->out_dir, "output directory (default: .)")
      ->option_text("DIR");
  command->add_option("--format", options->formats, "gif, webp or both (default: gif)")
      ->delimiter(',')
      ->option_text("LIST");
  command->add_option("--fps", options->fps, "frames per second (default: 25)")
      ->check(CLI::Range(1.0, kMaxAnimationFps))
      ->option_text("N");
  CLI::Option* duration =
      command
          ->add_option("--duration", options->duration,
                       "seconds the motion plays (default: the simulated time, within 4 to 12 s)")
          ->check(CLI::Range(0.1, kMaxAnimationSeconds))
          ->option_text("S");
  command
      ->add_option("--stride", options->stride,
                   "simulation steps per frame (instead of --duration)")
      ->check(CLI::Range(1, 1'000'000))
      ->excludes(duration)
      ->option_text("N");
  command->add_option("--hold", options->hold, "seconds the last frame stays (default: 2)")
      ->check(CLI::Range(0.0, kMaxAnimationSeconds))
      ->option_text("S");
  command
      ->add_option("--size", options->size,
                   "frame width in px (the figure's shape kept), or WIDTHxHEIGHT (default: the "
                   "figure's size)")
      ->option_text("W[xH]");
  command->add_flag("--quiet", options->quiet, "no progress bar on stderr");
  command->footer(kExitCodesHelp);
  on_run(*command, [options] { return run_animate(*options); });
}

}  // namespace apfield::cli
