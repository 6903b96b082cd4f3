#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "support/temporary_directory.h"

#include "apfield/compare/folder_compare.h"

namespace apfield::testing {

/// Writes a `side` x `side` grey PNG with its first `marked` pixels red, creating its folders.
void write_test_png(const std::filesystem::path& path, std::uint32_t side = 8,
                    std::uint32_t marked = 0);

/// Writes `content` as the file `path` (a corrupt image, say), creating its folders.
void write_text_file(const std::filesystem::path& path, const std::string& content);

/// A fresh folder holding baseline/ and results/ folders to compare.
class PngFoldersTest : public TemporaryDirectoryTest {
 protected:
  std::filesystem::path baseline() const { return dir_ / "baseline"; }
  std::filesystem::path results() const { return dir_ / "results"; }

  /// Writes the same image as `relative` on both sides.
  void write_both(const std::string& relative, std::uint32_t marked = 0) const;

  /// compare_folders(baseline(), results()) with the default tolerance; fails the test (and
  /// returns no images) when the folders cannot be compared.
  FolderComparison compare(const FolderCompareOptions& options = {}) const;
};

}  // namespace apfield::testing
