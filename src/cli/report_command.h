#pragma once

#include <string>

namespace apfield::cli {

/// What `apfield report` was asked to do.
struct ReportCommandOptions {
  std::string figures_dir = "figures";
  std::string out_dir = "report";
};

/// Renders the figure set with its gallery, manifest and PDF. Returns the exit code.
int run_report(const ReportCommandOptions& options);

}  // namespace apfield::cli
