#include "report_command.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "exit_codes.h"

#include "apfield/report/report.h"

namespace apfield::cli {

int run_report(const ReportCommandOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const auto report =
      build_report({.figures_dir = options.figures_dir, .out_dir = options.out_dir});
  if (!report) {
    std::cerr << "apfield: " << report.error().message << '\n';
    return report.error().bad_input ? kExitBadInput : kExitRuntimeFailure;
  }
  for (const ReportEntry& entry : report.value().entries) {
    std::cout << entry.figure.stem << ":";
    for (const RunRecord& run : entry.figure.runs) std::cout << ' ' << to_string(run.outcome);
    for (const std::string& note : entry.figure.notes) std::cout << ' ' << note;
    std::cout << '\n';
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;
  std::ostringstream seconds;
  seconds << std::fixed << std::setprecision(2) << elapsed.count();
  std::cout << "wrote " << report.value().files.size() << " files into " << options.out_dir
            << " in " << seconds.str() << " s (gallery: index.html)\n";
  return kExitOk;
}

}  // namespace apfield::cli
