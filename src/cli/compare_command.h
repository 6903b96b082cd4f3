#pragma once

#include <string>

#include "apfield/compare/image_compare.h"

namespace CLI {
class App;
}  // namespace CLI

namespace apfield::cli {

/// What `apfield compare` was asked to do: two images, or two folders of them.
struct CompareOptions {
  std::string expected;  ///< the golden image, or the baseline folder
  std::string actual;    ///< the image to check, or the results folder
  CompareTolerance tolerance;
  std::string diff;  ///< composite image to write, empty for none (two images)
  std::string name;  ///< label in the report line; empty: the actual file's stem (two images)
  bool json = false;
  std::string report;   ///< folder to write the HTML report into, empty for none (two folders)
  std::string junit;    ///< JUnit XML file to write, empty for none (two folders)
  bool update = false;  ///< make the results the baselines (two folders)
};

/// Compares the two images, or the two folders, and reports; exit 0 when everything is within
/// tolerance, 1 not (or an image is missing or new), 2 unreadable input or wrong arguments.
int run_compare(const CompareOptions& options);

/// Adds `apfield compare`, its options and its run, to the command line.
void add_compare_command(CLI::App& app);

}  // namespace apfield::cli
