#include <csignal>
#include <string>

#include "animate_command.h"
#include "command.h"
#include "compare_command.h"
#include "exit_codes.h"
#include "render_command.h"
#include "report_command.h"
#include "simulate_command.h"
#include "study_commands.h"

#include "apfield/version.h"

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
  add_simulate_command(app);
  add_render_command(app);
  add_animate_command(app);
  add_report_command(app);
  add_compare_command(app);
  add_basin_command(app);
  add_merge_command(app);
  add_sweep_command(app);
  return parse_and_run(app, argc, argv);
}
