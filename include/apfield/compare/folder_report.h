#pragma once

#include <filesystem>
#include <optional>

#include "apfield/compare/folder_compare.h"
#include "apfield/core/error.h"

namespace apfield {

/// Checks, before the comparison, that `folder` can take a report: a path not there yet, an
/// empty folder, or an earlier report (a folder holding summary.json), which the new one replaces
/// whole. Returns the bad_input error naming `folder` otherwise, so that a report never replaces
/// a folder of other files.
std::optional<Error> check_report_folder(const std::filesystem::path& folder);

/// Writes the report of `folders` as the folder `folder`: index.html (no scripts; failures first,
/// each with its expected, actual and diff images and measurements; passes folded), summary.json
/// (folder_summary_json), summary.md (folder_summary_markdown), and under images/PATH/ the
/// expected.png, actual.png and diff.png (changed pixels red, anti-aliasing yellow) of each
/// failing image, those of its files that exist. The report is built in a temporary folder beside
/// `folder` and renamed into place, replacing an earlier report at once: a reader sees the old
/// report or the new one, and a failure leaves the old one as it was. Returns the
/// runtime_failure naming the file that could not be written.
std::optional<Error> write_folder_report(const FolderComparison& folders,
                                         const std::filesystem::path& folder);

}  // namespace apfield
