#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace apfield::cli {

/// What `apfield simulate` was asked to do.
struct SimulateOptions {
  std::string scenario;  ///< scenario file
  std::string csv;       ///< trajectory output, empty for none
  std::string json;      ///< outcome and metrics output, empty for none
};

/// Simulates the scenario, prints a summary and writes the requested files. Returns the exit code.
int run_simulate(const SimulateOptions& options);

/// Adds `apfield simulate`, its options and its run, to the command line.
void add_simulate_command(CLI::App& app);

}  // namespace apfield::cli
