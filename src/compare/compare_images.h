#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "png_rows.h"

#include "apfield/compare/image_compare.h"

namespace apfield::detail {

/// An open image and the name its errors go by (its file's path).
struct NamedImage {
  PngRowReader& reader;
  std::string name;
};

/// What a diff image shows: the composite of `--diff`, or the difference panel alone (the folder
/// report, which shows the expected and actual images beside it).
enum class DiffPanels { expected_actual_difference, difference };

/// What compare_png_files does once both images are open: checks their sizes, reads every row of
/// both, and writes the diff image when `diff_file` is given. Also serves images held in memory.
Result<Comparison, Error> compare_images(
    const NamedImage& expected, const NamedImage& actual, const CompareTolerance& tolerance,
    const std::optional<std::filesystem::path>& diff_file = std::nullopt,
    DiffPanels panels = DiffPanels::expected_actual_difference);

/// compare_png_files, with the diff image showing `panels`.
Result<Comparison, Error> compare_files(
    const std::filesystem::path& expected, const std::filesystem::path& actual,
    const CompareTolerance& tolerance,
    const std::optional<std::filesystem::path>& diff_file = std::nullopt,
    DiffPanels panels = DiffPanels::expected_actual_difference);

}  // namespace apfield::detail
