#pragma once

#include <string>

#include "apfield/compare/folder_compare.h"

namespace apfield {

/// The tolerance in words: "rms ≤ 0.5, ≤ 0 differing px, threshold 0.1".
std::string tolerance_text(const CompareTolerance& tolerance);

/// summary.json: the folders, the tolerance, the totals and every image (its path, verdict,
/// reason and, when compared, comparison_json's measurements and tolerance).
std::string folder_summary_json(const FolderComparison& folders);

/// summary.md, for a CI's job summary: the totals, a table of the failing images with their
/// measurements or reasons, and the count of passing ones.
std::string folder_summary_markdown(const FolderComparison& folders);

/// JUnit XML: one test case per image (class name "compare", name its relative path), each
/// failing one with a <failure> whose message is its one-line reason.
std::string folder_junit_xml(const FolderComparison& folders);

}  // namespace apfield
