#include <exception>
#include <iostream>
#include <string>

#include "compare_command.h"
#include "exit_codes.h"
#include "render_command.h"
#include "report_command.h"
#include "simulate_command.h"
#include <CLI/CLI.hpp>

#include "apfield/version.h"

namespace {

constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success; 1 runtime failure (an output could not be written); "
    "2 bad input or usage (the message names the file, line and column).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace apfield::cli;
  CLI::App app{"apfield: simulate robot navigation with artificial potential fields.", "apfield"};
  app.set_version_flag("--version", std::string("apfield ") + apfield::kVersion);
  app.footer(kExitCodesHelp);
  app.require_subcommand(1);

  SimulateOptions simulate;
  CLI::App* simulate_command = app.add_subcommand(
      "simulate", "Simulate a scenario file, print how the run ended, optionally write it out.");
  simulate_command->add_option("SCENARIO", simulate.scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  simulate_command
      ->add_option("--csv", simulate.csv, "write the trajectory to FILE, one row per state")
      ->option_text("FILE");
  simulate_command->add_option("--json", simulate.json, "write the outcome and metrics to FILE")
      ->option_text("FILE");
  simulate_command->footer(kExitCodesHelp);

  RenderOptions render;
  CLI::App* render_command =
      app.add_subcommand("render", "Draw a scenario file's figure into DIR/STEM.EXT.");
  render_command->add_option("SCENARIO", render.scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  render_command->add_option("--out", render.out_dir, "output directory (default: .)")
      ->option_text("DIR");
  render_command
      ->add_option("--format", render.formats,
                   "formats to write, e.g. png,svg,pdf (default: the figure section's)")
      ->delimiter(',')
      ->option_text("LIST");
  render_command->footer(kExitCodesHelp);

  ReportCommandOptions report;
  CLI::App* report_command = app.add_subcommand(
      "report", "Render every scenario of a folder, with a gallery, a manifest and one PDF.");
  report_command->add_option("--out", report.out_dir, "output directory (default: report)")
      ->option_text("DIR");
  report_command
      ->add_option("--figures", report.figures_dir, "folder of scenario files (default: figures)")
      ->option_text("DIR");
  report_command->footer(kExitCodesHelp);

  CompareOptions compare;
  CLI::App* compare_command = app.add_subcommand(
      "compare",
      "Compare two PNG images: exit 0 within tolerance, 1 not (or sizes differ), 2 unreadable.");
  compare_command->add_option("EXPECTED", compare.expected, "the golden image")
      ->required()
      ->option_text("PNG");
  compare_command->add_option("ACTUAL", compare.actual, "the image to check")
      ->required()
      ->option_text("PNG");
  compare_command
      ->add_option("--tolerance", compare.tolerance.rms,
                   "largest RMS difference allowed, 0-255 per channel (default 0)")
      ->check(CLI::NonNegativeNumber);
  compare_command
      ->add_option("--max-diff-pixels", compare.tolerance.max_diff_pixels,
                   "largest number of differing pixels allowed (default 0)")
      ->check(CLI::NonNegativeNumber);
  compare_command
      ->add_option("--max-diff-ratio", compare.tolerance.max_diff_ratio,
                   "largest fraction of differing pixels allowed, 0-1 (default 1)")
      ->check(CLI::Range(0.0, 1.0));
  compare_command
      ->add_option("--threshold", compare.tolerance.pixel_threshold,
                   "colour distance at which a pixel counts as different, 0-1 (default 0.1)")
      ->check(CLI::Range(0.0, 1.0));
  compare_command->add_option("--diff", compare.diff, "write expected | actual | difference")
      ->option_text("PNG");
  compare_command->add_option("--name", compare.name, "label for the report line")
      ->option_text("TEXT");
  compare_command->add_flag("--json", compare.json, "print the result as JSON");
  compare_command->footer(
      "Metrics: rms is matplotlib's (over RGB, or RGBA when either image has transparency); "
      "differing pixels are counted as pixelmatch counts them (YIQ distance over the "
      "threshold), anti-aliased edge pixels recognised and not counted.\n");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (app.got_subcommand(simulate_command)) return run_simulate(simulate);
    if (app.got_subcommand(render_command)) return run_render(render);
    if (app.got_subcommand(report_command)) return run_report(report);
    if (app.got_subcommand(compare_command)) return run_compare(compare);
  } catch (const std::exception& error) {
    std::cerr << "apfield: " << error.what() << '\n';
    return kExitRuntimeFailure;
  }
  return kExitBadInput;
}
