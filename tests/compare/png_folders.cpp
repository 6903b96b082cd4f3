#include "compare/png_folders.h"

#include <fstream>
#include <stdexcept>
#include <vector>

#include "png_rows.h"
#include <gtest/gtest.h>

namespace apfield::testing {

void write_test_png(const std::filesystem::path& path, std::uint32_t side, std::uint32_t marked) {
  std::filesystem::create_directories(path.parent_path());
  auto writer = detail::PngRowWriter::open(path, side, side);
  if (!writer) throw std::runtime_error(writer.error());
  for (std::uint32_t y = 0; y < side; ++y) {
    std::vector<unsigned char> row(std::size_t{3} * side, 128);
    for (std::uint32_t x = 0; x < side; ++x) {
      if (y * side + x >= marked) continue;
      row[3 * x] = 255;
      row[3 * x + 1] = 0;
      row[3 * x + 2] = 0;
    }
    if (auto error = writer.value()->write_row(row.data())) throw std::runtime_error(*error);
  }
  if (auto error = writer.value()->finish()) throw std::runtime_error(*error);
}

void write_text_file(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << content;
}

void PngFoldersTest::write_both(const std::string& relative, std::uint32_t marked) const {
  write_test_png(baseline() / relative, 8, marked);
  write_test_png(results() / relative, 8, marked);
}

FolderComparison PngFoldersTest::compare(const FolderCompareOptions& options) const {
  auto compared = compare_folders(baseline(), results(), {}, options);
  EXPECT_TRUE(compared.ok()) << (compared ? "" : compared.error().message);
  return compared ? compared.value() : FolderComparison{};
}

}  // namespace apfield::testing
