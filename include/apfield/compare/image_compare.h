#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "apfield/core/error.h"
#include "apfield/core/result.h"

namespace apfield {

/// The largest image `compare` reads, pixels a side; beyond it a file is refused, not read.
inline constexpr std::uint32_t kMaxCompareSide = 50'000;

/// The most pixels `compare` reads per image (10,000 x 10,000 is allowed): it bounds the time.
inline constexpr std::uint64_t kMaxComparePixels = 400'000'000;

/// When two images count as the same.
struct CompareTolerance {
  double rms = 0.0;                   ///< largest RMS allowed, 0-255 per channel
  std::uint64_t max_diff_pixels = 0;  ///< largest count of differing pixels allowed
  double max_diff_ratio = 1.0;        ///< largest fraction of differing pixels allowed
  double pixel_threshold = 0.1;       ///< per-pixel colour distance, 0-1 (pixelmatch's)
};

/// How two images differ.
struct Comparison {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  /// Root mean square of the channel differences, 0-255, as matplotlib's compare_images computes
  /// it: over RGB when both images are opaque, over RGBA otherwise.
  double rms = 0.0;
  std::uint64_t diff_pixels = 0;         ///< pixels whose colour distance exceeds the threshold
  std::uint64_t antialiased_pixels = 0;  ///< such pixels recognised as anti-aliasing, not counted
  double diff_ratio = 0.0;               ///< diff_pixels / (width * height)
  bool passed = false;                   ///< within every tolerance
};

/// Compares two PNG files row by row (memory grows with the width, not the area). With
/// `diff_file`, also writes expected | actual | difference side by side: changed pixels red and
/// anti-aliasing yellow over a faded copy of the expected image. Fails, with a message naming the
/// file, as bad_input when an image is missing, not a PNG, truncated or too large; as a
/// runtime_failure when the sizes differ (a failed comparison) or the diff cannot be written.
Result<Comparison, Error> compare_png_files(
    const std::filesystem::path& expected, const std::filesystem::path& actual,
    const CompareTolerance& tolerance,
    const std::optional<std::filesystem::path>& diff_file = std::nullopt);

/// The measurements against their tolerance: "rms=0.000 (tol 0), 0 px (0.00%) differ (max 0)".
std::string comparison_details(const Comparison& comparison, const CompareTolerance& tolerance);

/// One line a person reads: "NAME: PASS " and comparison_details.
std::string comparison_line(const std::string& name, const Comparison& comparison,
                            const CompareTolerance& tolerance);

/// The comparison and its tolerance as a JSON object.
std::string comparison_json(const std::string& name, const Comparison& comparison,
                            const CompareTolerance& tolerance);

/// A comparison that could not be made, as a JSON object: its verdict "error" when an image could
/// not be read (bad_input), else "fail" (the sizes differ), and the error's text.
std::string comparison_failure_json(const std::string& name, const Error& error);

}  // namespace apfield
