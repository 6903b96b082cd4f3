#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <png.h>

#include "apfield/core/result.h"

namespace apfield::detail {

/// Reads a PNG file one row at a time as 8-bit RGBA, whatever its colour type and depth (grey,
/// palette, 16-bit and transparency are converted), so that memory grows with the width only.
class PngRowReader {
 public:
  /// Opens `path` and reads its header; fails, with a sentence, on anything but a readable,
  /// non-interlaced PNG within kMaxCompareSide and kMaxComparePixels.
  static Result<std::unique_ptr<PngRowReader>, std::string> open(const std::filesystem::path& path);

  /// The same for a PNG file's bytes in memory, which must outlive the reader.
  static Result<std::unique_ptr<PngRowReader>, std::string> open_memory(
      std::span<const unsigned char> bytes);

  ~PngRowReader();
  PngRowReader(const PngRowReader&) = delete;
  PngRowReader& operator=(const PngRowReader&) = delete;

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }

  /// Reads the next row, 4 * width bytes, into `rgba`. Returns what is wrong with the file when it
  /// cannot (truncated, corrupt).
  std::optional<std::string> read_row(unsigned char* rgba);

 private:
  PngRowReader() = default;
  /// Takes `file` (which may be null: fopen's or fmemopen's failure) and reads its header.
  static Result<std::unique_ptr<PngRowReader>, std::string> read_from(std::FILE* file);
  std::optional<std::string> check_claimed_size();
  std::optional<std::string> read_header();

  std::FILE* file_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::string error_;  ///< libpng's last error message
};

/// Writes a PNG one RGB row at a time into a temporary file beside `path`, renamed into place by
/// finish(): a failed or abandoned write leaves nothing behind.
class PngRowWriter {
 public:
  static Result<std::unique_ptr<PngRowWriter>, std::string> open(const std::filesystem::path& path,
                                                                 std::uint32_t width,
                                                                 std::uint32_t height);
  ~PngRowWriter();
  PngRowWriter(const PngRowWriter&) = delete;
  PngRowWriter& operator=(const PngRowWriter&) = delete;

  /// Writes the next row, 3 * width bytes.
  std::optional<std::string> write_row(const unsigned char* rgb);
  /// Ends the file and moves it onto `path`.
  std::optional<std::string> finish();

 private:
  PngRowWriter() = default;

  std::filesystem::path path_;
  std::string temporary_;
  std::FILE* file_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  std::string error_;
};

}  // namespace apfield::detail
