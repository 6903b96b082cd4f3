#pragma once

#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "apfield/core/error.h"
#include "apfield/figure/figure_style.h"

namespace apfield::cli {

/// Prints "apfield: " and the error on standard error; returns the exit code of its kind.
int fail(const Error& error);

/// Makes `run` the subcommand's callback, run once the whole command line is parsed; the exit code
/// it returns becomes parse_and_run's.
void on_run(CLI::App& command, std::function<int()> run);

/// Adds `--style STYLE` to `command`, checked against the styles' keys, stored in `style`.
void add_style_option(CLI::App& command, std::string& style);

/// The style `--style` named, or nothing when it was not given.
std::optional<StyleName> chosen_style(const std::string& style);

/// Parses the command line and runs the subcommand it names. Returns the exit code: the
/// subcommand's, 0 for --help and --version, bad input's for a usage error.
int parse_and_run(CLI::App& app, int argc, char** argv);

}  // namespace apfield::cli
