#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace apfield::cli {

/// What `apfield report` was asked to do.
struct ReportCommandOptions {
  std::string figures_dir = "figures";
  std::string out_dir = "report";
  std::string style;         ///< empty: each file's figure.style
  std::string paper = "a4";  ///< report.pdf's page size
};

/// Renders the figure set with its gallery, manifest and PDF. Returns the exit code.
int run_report(const ReportCommandOptions& options);

/// Adds `apfield report`, its options and its run, to the command line.
void add_report_command(CLI::App& app);

}  // namespace apfield::cli
