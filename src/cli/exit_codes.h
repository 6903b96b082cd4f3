#pragma once

#include <cstdlib>

#include "apfield/core/error.h"

namespace apfield::cli {

/// The exit code of a command that did what it was asked.
inline constexpr int kExitOk = 0;

/// The exit code of each kind of error: the one table of them, which kExitCodesHelp documents.
/// A new kind of error fails to compile here until it has a code.
constexpr int exit_code(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::runtime_failure:
      return 1;
    case ErrorKind::bad_input:
      return 2;
    case ErrorKind::interrupted:
      return 130;  // what shells report for a process ended by SIGINT
  }
  std::abort();  // not reached: the switch names every kind
}

/// What `apfield --help` and each subcommand's help say of the exit codes.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success; 1 runtime failure (an output could not be written); "
    "2 bad input or usage (the message names the file, line and column); 130 stopped by "
    "Ctrl-C, nothing written.\n";

}  // namespace apfield::cli
