#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/compare/image_compare.h"
#include "apfield/core/error.h"
#include "apfield/core/result.h"

namespace apfield {

/// What became of one image of a folder comparison.
enum class ImageVerdict {
  pass,       ///< within every tolerance
  fail,       ///< outside a tolerance, or of another size
  missing,    ///< in the baseline only: no result was made
  new_image,  ///< in the results only: an image without a baseline
  error,      ///< either file cannot be read as a PNG
};

/// The verdict as summary.json and the report name it: "pass", "fail", "missing", "new", "error".
std::string_view verdict_name(ImageVerdict verdict);

/// One image of a folder comparison.
struct ImageResult {
  std::filesystem::path relative;  ///< its path under both folders, e.g. plots/a.png
  ImageVerdict verdict = ImageVerdict::pass;
  std::optional<Comparison> comparison;  ///< when both images were read and have the same size
  /// Why it fails, one line (the measurements, when it was compared); empty when it passes.
  std::string reason;
};

/// How many images ended each way.
struct FolderTotals {
  std::size_t images = 0;
  std::size_t passed = 0;
  std::size_t changed = 0;  ///< ImageVerdict::fail
  std::size_t missing = 0;
  std::size_t new_images = 0;
  std::size_t errors = 0;

  /// Every image that did not pass.
  std::size_t failed() const { return changed + missing + new_images + errors; }
};

/// Two folders of PNG images compared by relative path.
struct FolderComparison {
  std::filesystem::path baseline;  ///< as the user named it
  std::filesystem::path results;
  CompareTolerance tolerance;
  std::vector<ImageResult> images;  ///< every PNG of either folder, sorted by relative path

  /// The counts of each verdict.
  FolderTotals totals() const;
  /// True when every image passed.
  bool passed() const { return totals().failed() == 0; }
};

/// How compare_folders works.
struct FolderCompareOptions {
  unsigned threads = 0;  ///< images compared at once; 0: one per hardware thread
  /// A folder not searched for images though it lies inside baseline or results: the report's.
  std::optional<std::filesystem::path> skip_folder;
};

/// Compares every *.png under `baseline` with the file of the same relative path under `results`
/// (both searched recursively), in parallel; the order of `images` does not depend on the threads.
/// An image unreadable on either side fails alone, with its reason. Returns the bad_input error
/// naming the folder when either is not a folder or cannot be listed.
Result<FolderComparison, Error> compare_folders(const std::filesystem::path& baseline,
                                                const std::filesystem::path& results,
                                                const CompareTolerance& tolerance,
                                                const FolderCompareOptions& options = {});

/// One line a person reads per image: comparison_line's for a compared image, otherwise
/// "PATH: MISSING ...", "PATH: NEW ...", "PATH: FAIL sizes differ ..." or "PATH: ERROR ...".
std::string image_line(const ImageResult& image, const CompareTolerance& tolerance);

/// The closing line: "5 images: 2 passed, 3 failed (1 changed, 1 missing, 1 new, 0 unreadable)".
std::string totals_line(const FolderTotals& totals);

}  // namespace apfield
