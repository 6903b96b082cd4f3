#include "compare_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "exit_codes.h"

#include "apfield/compare/baseline_update.h"
#include "apfield/compare/folder_compare.h"
#include "apfield/compare/folder_report.h"
#include "apfield/compare/folder_summary.h"
#include "apfield/io/atomic_file.h"

namespace apfield::cli {
namespace {

namespace fs = std::filesystem;

int usage_error(const std::string& message) { return fail({ErrorKind::bad_input, message}); }

int run_pair_compare(const CompareOptions& options) {
  if (!options.report.empty() || !options.junit.empty() || options.update) {
    return usage_error("compare: --report, --junit and --update need two folders");
  }
  const std::string name =
      options.name.empty() ? fs::path(options.actual).stem().string() : options.name;
  const auto compared = compare_png_files(
      options.expected, options.actual, options.tolerance,
      options.diff.empty() ? std::nullopt : std::optional<fs::path>(options.diff));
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

void print_folder_comparison(const FolderComparison& folders, bool json) {
  if (json) {
    std::cout << folder_summary_json(folders);
    return;
  }
  for (const ImageResult& image : folders.images) {
    std::cout << image_line(image, folders.tolerance) << '\n';
  }
  std::cout << totals_line(folders.totals()) << '\n';
}

/// Writes the report and the JUnit file that were asked for.
std::optional<Error> write_folder_outputs(const FolderComparison& folders,
                                          const CompareOptions& options) {
  if (!options.report.empty()) {
    if (auto error = write_folder_report(folders, options.report)) return error;
  }
  if (!options.junit.empty()) {
    return write_files_atomically({{options.junit, folder_junit_xml(folders)}});
  }
  return std::nullopt;
}

/// With --json, standard output holds the JSON alone, so the update's lines go to stderr.
int update_and_report(const FolderComparison& folders, bool json) {
  const auto updates = update_baselines(folders);
  if (!updates) return fail(updates.error());
  std::ostream& out = json ? std::cerr : std::cout;
  for (const BaselineUpdate& update : updates.value()) out << update_line(update) << '\n';
  return passes_after_update(updates.value()) ? kExitOk : exit_code(ErrorKind::runtime_failure);
}

int run_folder_compare(const CompareOptions& options) {
  if (!options.diff.empty() || !options.name.empty()) {
    return usage_error(
        "compare: --diff and --name are for two images; with two folders, "
        "--report DIR writes every failing image's diff");
  }
  if (!options.report.empty()) {
    if (auto error = check_report_folder(options.report)) return fail(*error);
  }
  const auto compared = compare_folders(
      options.expected, options.actual, options.tolerance,
      {.skip_folder =
           options.report.empty() ? std::nullopt : std::optional<fs::path>(options.report)});
  if (!compared) return fail(compared.error());
  const FolderComparison& folders = compared.value();
  print_folder_comparison(folders, options.json);
  if (auto error = write_folder_outputs(folders, options)) return fail(*error);
  if (options.update) return update_and_report(folders, options.json);
  return folders.passed() ? kExitOk : exit_code(ErrorKind::runtime_failure);
}

}  // namespace

int run_compare(const CompareOptions& options) {
  std::error_code status;
  const bool expected_folder = fs::is_directory(options.expected, status);
  const bool actual_folder = fs::is_directory(options.actual, status);
  if (expected_folder && actual_folder) return run_folder_compare(options);
  if (expected_folder || actual_folder) {
    return usage_error("compare: " + (expected_folder ? options.expected : options.actual) +
                       " is a folder but " + (expected_folder ? options.actual : options.expected) +
                       " is not: give two PNG files or two folders");
  }
  return run_pair_compare(options);
}

void add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "Compare two PNG images, or every PNG of two folders: exit 0 within tolerance, 1 not (or "
      "sizes differ, or an image is missing or new), 2 unreadable.");
  // "PNG" alone, which bash completion reads as *.png files and folders, which it offers too.
  command->add_option("EXPECTED", options->expected, "the golden image, or the baseline folder")
      ->required()
      ->option_text("PNG");
  command->add_option("ACTUAL", options->actual, "the image to check, or the results folder")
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
  command
      ->add_option("--report", options->report,
                   "two folders: write index.html, summary.json, summary.md and the failing "
                   "images' expected, actual and diff images into DIR")
      ->option_text("DIR");
  command->add_option("--junit", options->junit, "two folders: write one JUnit test case per image")
      ->option_text("FILE");
  command->add_flag("--update", options->update,
                    "two folders: copy each differing or new result over its baseline (never "
                    "deletes one); exit 0 when no image is left failing");
  command->footer(
      "Metrics: rms is matplotlib's (over RGB, or RGBA when either image has transparency); "
      "differing pixels are counted as pixelmatch counts them (YIQ distance over the "
      "threshold), anti-aliased edge pixels recognised and not counted.\n"
      "Two folders: every *.png under either, by relative path; one only in the baseline is "
      "missing, one only in the results is new, and both fail.\n");
  on_run(*command, [options] { return run_compare(*options); });
}

}  // namespace apfield::cli
