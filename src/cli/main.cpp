#include <exception>
#include <iostream>
#include <string>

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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (app.got_subcommand(simulate_command)) return run_simulate(simulate);
    if (app.got_subcommand(render_command)) return run_render(render);
    if (app.got_subcommand(report_command)) return run_report(report);
  } catch (const std::exception& error) {
    std::cerr << "apfield: " << error.what() << '\n';
    return kExitRuntimeFailure;
  }
  return kExitBadInput;
}
