#include <csignal>
#include <exception>
#include <iostream>
#include <string>

#include "animate_command.h"
#include "compare_command.h"
#include "exit_codes.h"
#include "render_command.h"
#include "report_command.h"
#include "simulate_command.h"
#include "study_commands.h"
#include <CLI/CLI.hpp>

#include "apfield/core/basin.h"
#include "apfield/figure/animation_builder.h"
#include "apfield/version.h"

namespace {

constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success; 1 runtime failure (an output could not be written); "
    "2 bad input or usage (the message names the file, line and column); 130 stopped by "
    "Ctrl-C, nothing written.\n";

/// The output options of the commands that simulate many runs: basin, merge and sweep.
void add_output_options(CLI::App* command, std::string& out_dir, std::string& csv,
                        std::vector<std::string>& formats, bool& quiet,
                        const std::string& csv_help) {
  command->add_option("--out", out_dir, "output directory for the figure (default: .)")
      ->option_text("DIR");
  command->add_option("--csv", csv, csv_help)->option_text("FILE");
  command
      ->add_option("--format", formats,
                   "figure formats, e.g. png,svg,pdf (default: the figure section's)")
      ->delimiter(',')
      ->option_text("LIST");
  command->add_flag("--quiet", quiet, "no progress bar or timing on stderr");
  command->footer(kExitCodesHelp);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace apfield::cli;
  // Past a file size limit (ulimit -f, a quota) the kernel would kill the process mid-write and
  // leave a temporary file behind; ignored, the write fails with EFBIG and the atomic writer
  // removes what it wrote.
  std::signal(SIGXFSZ, SIG_IGN);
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

  AnimateOptions animate;
  CLI::App* animate_command = app.add_subcommand(
      "animate",
      "Animate a scenario file's run: the robot moving over the field, into DIR/STEM.gif.");
  animate_command->add_option("SCENARIO", animate.scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  animate_command->add_option("--out", animate.out_dir, "output directory (default: .)")
      ->option_text("DIR");
  animate_command->add_option("--format", animate.formats, "gif, webp or both (default: gif)")
      ->delimiter(',')
      ->option_text("LIST");
  animate_command->add_option("--fps", animate.fps, "frames per second (default: 25)")
      ->check(CLI::Range(1.0, apfield::kMaxAnimationFps))
      ->option_text("N");
  CLI::Option* duration =
      animate_command
          ->add_option("--duration", animate.duration,
                       "seconds the motion plays (default: the simulated time, within 4 to 12 s)")
          ->check(CLI::Range(0.1, apfield::kMaxAnimationSeconds))
          ->option_text("S");
  animate_command
      ->add_option("--stride", animate.stride, "simulation steps per frame (instead of --duration)")
      ->check(CLI::Range(1, 1'000'000))
      ->excludes(duration)
      ->option_text("N");
  animate_command->add_option("--hold", animate.hold, "seconds the last frame stays (default: 2)")
      ->check(CLI::Range(0.0, apfield::kMaxAnimationSeconds))
      ->option_text("S");
  animate_command
      ->add_option("--size", animate.size,
                   "frame width in px (the figure's shape kept), or WIDTHxHEIGHT (default: the "
                   "figure's size)")
      ->option_text("W[xH]");
  animate_command->add_flag("--quiet", animate.quiet, "no progress bar on stderr");
  animate_command->footer(kExitCodesHelp);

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

  BasinOptions basin;
  CLI::App* basin_command = app.add_subcommand(
      "basin",
      "Simulate from the centre of every cell of an N x N grid and draw which starts reach the "
      "goal.");
  auto add_basin_options = [&basin](CLI::App* command) {
    command->add_option("--heading", basin.heading, "unicycle start heading, rad")
        ->option_text("RAD");
    command
        ->add_option("--headings", basin.headings,
                     "the worst case over H evenly spaced headings (unicycle)")
        ->check(CLI::Range(2, apfield::kMaxBasinHeadings))
        ->option_text("H");
    command->add_option("--color", basin.color, "colour cells by outcome or by time to the goal")
        ->check(CLI::IsMember({"outcome", "time"}))
        ->option_text("outcome|time");
    add_output_options(command, basin.out_dir, basin.csv, basin.formats, basin.quiet,
                       "write one row per start: x,y,outcome, the metrics");
  };
  basin_command->add_option("SCENARIO", basin.scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  basin_command
      ->add_option("--grid", basin.grid, "cells along each side (default: the basin: section's)")
      ->check(CLI::Range(2, apfield::kMaxBasinGrid))
      ->option_text("N");
  basin_command
      ->add_option("--shard", basin.shard,
                   "compute only slice K of N (1-based) into --csv; combine with apfield merge")
      ->option_text("K/N");
  add_basin_options(basin_command);

  CLI::App* merge_command = app.add_subcommand(
      "merge", "Combine the CSV files of apfield basin --shard runs into one CSV and figure.");
  merge_command->add_option("SCENARIO", basin.scenario, "the scenario file the shards ran")
      ->required()
      ->option_text("FILE");
  merge_command->add_option("SHARDS", basin.shard_files, "the shards' CSV files, in any order")
      ->required()
      ->option_text("CSV...");
  merge_command->add_option("--grid", basin.grid, "check that the shards hold an N x N map")
      ->check(CLI::Range(2, apfield::kMaxBasinGrid))
      ->option_text("N");
  add_basin_options(merge_command);

  SweepOptions sweep;
  CLI::App* sweep_command = app.add_subcommand(
      "sweep", "Run a scenario for every combination of values and plot a metric against them.");
  sweep_command->add_option("SCENARIO", sweep.scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  sweep_command
      ->add_option("--set", sweep.sets,
                   "vary a value by its key path: potential.repulsive.weight=1,5,20 or "
                   "obstacles[0].center=[3,3]:[7,7]:9 (FROM:TO:COUNT); several form a grid")
      ->option_text("PATH=VALUES");
  sweep_command->add_option("--metric", sweep.metric, "the metric to plot (default: path_length)")
      ->option_text("NAME");
  add_output_options(sweep_command, sweep.out_dir, sweep.csv, sweep.formats, sweep.quiet,
                     "write one row per run: the values, the metrics");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (app.got_subcommand(simulate_command)) return run_simulate(simulate);
    if (app.got_subcommand(render_command)) return run_render(render);
    if (app.got_subcommand(report_command)) return run_report(report);
    if (app.got_subcommand(animate_command)) return run_animate(animate);
    if (app.got_subcommand(compare_command)) return run_compare(compare);
    if (app.got_subcommand(basin_command)) return run_basin(basin);
    if (app.got_subcommand(merge_command)) return run_merge(basin);
    if (app.got_subcommand(sweep_command)) return run_sweep(sweep);
  } catch (const std::exception& error) {
    std::cerr << "apfield: " << error.what() << '\n';
    return kExitRuntimeFailure;
  }
  return kExitBadInput;
}
