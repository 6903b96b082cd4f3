#include "simulate_command.h"

#include <filesystem>
#include <iostream>

#include "exit_codes.h"

#include "apfield/io/atomic_file.h"
#include "apfield/io/run_output.h"
#include "apfield/io/scenario_file.h"

namespace apfield::cli {

int run_simulate(const SimulateOptions& options) {
  if (!options.csv.empty() && options.csv == options.json) {
    std::cerr << "apfield: --csv and --json name the same file '" << options.csv << "'\n";
    return kExitBadInput;
  }
  const Result<Scenario, InputError> scenario = load_scenario(options.scenario);
  if (!scenario) {
    std::cerr << "apfield: " << to_string(scenario.error()) << '\n';
    return kExitBadInput;
  }
  const SimulationResult result = simulate(scenario.value().simulation);

  std::vector<FileContent> outputs;
  if (!options.csv.empty())
    outputs.push_back({options.csv, trajectory_csv(scenario.value(), result)});
  if (!options.json.empty()) {
    outputs.push_back({options.json, run_json(scenario.value(), options.scenario, result)});
  }
  if (const auto error = write_files_atomically(outputs)) {
    std::cerr << "apfield: " << *error << '\n';
    return kExitRuntimeFailure;
  }
  std::cout << run_summary(scenario.value(), options.scenario, result);
  return kExitOk;
}

}  // namespace apfield::cli
