#pragma once

#include <string>

#include "apfield/compare/image_compare.h"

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

}  // namespace apfield::cli
