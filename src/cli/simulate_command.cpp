#include "simulate_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "exit_codes.h"

#include "apfield/io/atomic_file.h"
#include "apfield/io/run_output.h"
#include "apfield/io/scenario_file.h"

namespace apfield::cli {

int run_simulate(const SimulateOptions& options) {
  if (!options.csv.empty() && options.csv == options.json) {
    return fail(
        {ErrorKind::bad_input, "--csv and --json name the same file '" + options.csv + "'"});
  }
  const Result<Scenario, Error> scenario = load_scenario(options.scenario);
  if (!scenario) return fail(scenario.error());
  const SimulationResult result = simulate(scenario.value().simulation);
  const std::vector<CriticalPoint> critical_points =
      find_critical_points(scenario.value().simulation.field, scenario.value().workspace);

  std::vector<FileContent> outputs;
  if (!options.csv.empty())
    outputs.push_back({options.csv, trajectory_csv(scenario.value(), result)});
  if (!options.json.empty()) {
    outputs.push_back(
        {options.json, run_json(scenario.value(), options.scenario, result, critical_points)});
  }
  if (const auto error = write_files_atomically(outputs)) return fail(*error);
  std::cout << run_summary(scenario.value(), options.scenario, result, critical_points);
  return kExitOk;
}

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Simulate a scenario file, print how the run ended, optionally write it out.");
  command->add_option("SCENARIO", options->scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  command->add_option("--csv", options->csv, "write the trajectory to FILE, one row per state")
      ->option_text("FILE");
  command->add_option("--json", options->json, "write the outcome and metrics to FILE")
      ->option_text("FILE");
  command->footer(kExitCodesHelp);
  on_run(*command, [options] { return run_simulate(*options); });
}

}  // namespace apfield::cli
