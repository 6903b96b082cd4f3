#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "apfield/core/result.h"
#include "apfield/render2d/render2d.h"
#include "apfield/report/render_scenario.h"

namespace apfield {

/// A file apfield wrote, with what a manifest records of it.
struct WrittenFile {
  std::filesystem::path path;
  std::string sha256;       ///< hex
  std::uintmax_t size = 0;  ///< bytes
};

/// What `apfield report` was asked to do.
struct ReportOptions {
  std::filesystem::path figures_dir = "figures";
  std::filesystem::path out_dir = "report";
  unsigned threads = 0;             ///< 0: one per core
  std::optional<StyleName> style;   ///< every figure's style; unset: each file's own
  PaperSize paper = PaperSize::a4;  ///< report.pdf's page size
};

/// One figure of a report and the files it wrote.
struct ReportEntry {
  RenderedScenario figure;  ///< its outputs already written (and emptied)
  std::vector<WrittenFile> files;
};

/// What `apfield report` produced.
struct Report {
  std::vector<ReportEntry> entries;  ///< in file-name order: the reference report's order
  std::vector<WrittenFile> files;    ///< every file written, the manifest included
};

/// Renders every .yaml file of figures_dir in parallel into out_dir (created if missing), each
/// trajectory figure with its animation (STEM.gif), with
/// out_dir/index.html (an offline gallery), out_dir/report.pdf (every figure and its caption)
/// and out_dir/manifest.json (every file's SHA-256 and size, outcomes, metrics, versions).
/// Writes everything or nothing.
Result<Report, Error> build_report(const ReportOptions& options);

}  // namespace apfield
