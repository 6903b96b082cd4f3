#include "report_command.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.h"
#include "exit_codes.h"

#include "apfield/report/report.h"

namespace apfield::cli {

int run_report(const ReportCommandOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const auto report = build_report({.figures_dir = options.figures_dir,
                                    .out_dir = options.out_dir,
                                    .style = chosen_style(options.style),
                                    .paper = *paper_named(options.paper)});
  if (!report) return fail(report.error());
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

void add_report_command(CLI::App& app) {
  auto options = std::make_shared<ReportCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "report", "Render every scenario of a folder, with a gallery, a manifest and one PDF.");
  command->add_option("--out", options->out_dir, "output directory (default: report)")
      ->option_text("DIR");
  command
      ->add_option("--figures", options->figures_dir, "folder of scenario files (default: figures)")
      ->option_text("DIR");
  add_style_option(*command, options->style);
  command->add_option("--paper", options->paper, "report.pdf's page size (default: a4)")
      ->check(CLI::IsMember({"a4", "letter"}))
      ->option_text("a4|letter");
  command->footer(kExitCodesHelp);
  on_run(*command, [options] { return run_report(*options); });
}

}  // namespace apfield::cli
