#include <csignal>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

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
#if defined(__GLIBC__)
  // Blocks of up to 32 MiB come from the heap and stay there when freed, for the next block to
  // reuse: glibc would map each afresh and unmap it on release, and on a virtual machine every
  // fresh page costs tens of microseconds. A 400 x 400 basin map faults 44 % fewer pages (its
  // cell map reuses the pages of its starts), measured with perf stat.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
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
