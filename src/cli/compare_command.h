#pragma once

#include <string>

#include "apfield/compare/image_compare.h"

namespace CLI {
class App;
}  // namespace CLI

namespace apfield::cli {

/// What `apfield compare` was asked to do.
struct CompareOptions {
  std::string expected;
  std::string actual;
  CompareTolerance tolerance;
  std::string diff;  ///< composite image to write, empty for none
  std::string name;  ///< label in the report line; empty: the actual file's stem
  bool json = false;
};

/// Compares the two images and reports; exit 0 within tolerance, 1 not, 2 unreadable input.
int run_compare(const CompareOptions& options);

/// Adds `apfield compare`, its options and its run, to the command line.
void add_compare_command(CLI::App& app);

}  // namespace apfield::cli
