#include "compare_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "exit_codes.h"

namespace apfield::cli {

int run_compare(const CompareOptions& options) {
  const std::string name =
      options.name.empty() ? std::filesystem::path(options.actual).stem().string() : options.name;
  const auto compared = compare_png_files(
      options.expected, options.actual, options.tolerance,
      options.diff.empty() ? std::nullopt : std::optional<std::filesystem::path>(options.diff));
  if (!compared) {
    const Error& error = compared.error();
    // Input that cannot be read is an error of the check; images that cannot be compared fail it.
    const bool unreadable = error.kind == ErrorKind::bad_input;
    if (options.json) {
      std::cout << comparison_failure_json(name, error);
    } else {
      std::cout << name << ": " << (unreadable ? "ERROR " : "FAIL ") << to_string(error) << '\n';
    }
    return fail(error);
  }
  std::cout << (options.json ? comparison_json(name, compared.value(), options.tolerance)
                             : comparison_line(name, compared.value(), options.tolerance) + "\n");
  // A comparison outside the tolerance ends as a runtime failure does, with nothing on stderr.
  return compared.value().passed ? kExitOk : exit_code(ErrorKind::runtime_failure);
}

void add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "Compare two PNG images: exit 0 within tolerance, 1 not (or sizes differ), 2 unreadable.");
  command->add_option("EXPECTED", options->expected, "the golden image")
      ->required()
      ->option_text("PNG");
  command->add_option("ACTUAL", options->actual, "the image to check")
      ->required()
      ->option_text("PNG");
  command
      ->add_option("--tolerance", options->tolerance.rms,
                   "largest RMS difference allowed, 0-255 per channel (default 0)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--max-diff-pixels", options->tolerance.max_diff_pixels,
                   "largest number of differing pixels allowed (default 0)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--max-diff-ratio", options->tolerance.max_diff_ratio,
                   "largest fraction of differing pixels allowed, 0-1 (default 1)")
      ->check(CLI::Range(0.0, 1.0));
  command
      ->add_option("--threshold", options->tolerance.pixel_threshold,
                   "colour distance at which a pixel counts as different, 0-1 (default 0.1)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--diff", options->diff, "write expected | actual | difference")
      ->option_text("PNG");
  command->add_option("--name", options->name, "label for the report line")->option_text("TEXT");
  command->add_flag("--json", options->json, "print the result as JSON");
  command->footer(
      "Metrics: rms is matplotlib's (over RGB, or RGBA when either image has transparency); "
      "differing pixels are counted as pixelmatch counts them (YIQ distance over the "
      "threshold), anti-aliased edge pixels recognised and not counted.\n");
  on_run(*command, [options] { return run_compare(*options); });
}

}  // namespace apfield::cli
