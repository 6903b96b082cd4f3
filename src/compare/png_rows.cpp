#include "png_rows.h"

#include <array>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "apfield/compare/image_compare.h"

namespace apfield::detail {
namespace {

/// libpng reports errors through a callback that must not return: keep the message, jump back.
[[noreturn]] void keep_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

}  // namespace

Result<std::unique_ptr<PngRowReader>, std::string> PngRowReader::open(
    const std::filesystem::path& path) {
  std::error_code status;
  if (!std::filesystem::exists(path, status)) return std::string("no such file");
  if (!std::filesystem::is_regular_file(path, status)) return std::string("not a regular file");
  return read_from(std::fopen(path.c_str(), "rb"));
}

Result<std::unique_ptr<PngRowReader>, std::string> PngRowReader::open_memory(
    std::span<const unsigned char> bytes) {
  // fmemopen refuses an empty buffer; an empty file is refused for what it is.
  if (bytes.empty()) return std::string("is empty, not a PNG");
  // Opened for reading only, so the buffer is never written through the pointer.
  return read_from(::fmemopen(const_cast<unsigned char*>(bytes.data()), bytes.size(), "rb"));
}

Result<std::unique_ptr<PngRowReader>, std::string> PngRowReader::read_from(std::FILE* file) {
  std::unique_ptr<PngRowReader> reader(new PngRowReader);
  reader->file_ = file;
  if (reader->file_ == nullptr) return std::string("cannot be opened for reading");
  std::array<unsigned char, 8> signature{};
  const std::size_t read = std::fread(signature.data(), 1, signature.size(), reader->file_);
  if (read == 0) return std::string("is empty, not a PNG");
  if (read < signature.size() || png_sig_cmp(signature.data(), 0, signature.size()) != 0) {
    return std::string("is not a PNG file");
  }
  if (const auto error = reader->check_claimed_size()) return *error;
  if (const auto error = reader->read_header()) return *error;
  return reader;
}

std::optional<std::string> PngRowReader::check_claimed_size() {
  // The header chunk comes first: length, "IHDR", width, height (big-endian). Checked before
  // libpng reads on, so that a file claiming a vast size is refused by what it claims.
  std::array<unsigned char, 16> chunk{};
  if (std::fread(chunk.data(), 1, chunk.size(), file_) != chunk.size() ||
      std::memcmp(chunk.data() + 4, "IHDR", 4) != 0) {
    return "is a corrupt PNG: no header chunk";
  }
  auto big_endian = [&chunk](std::size_t at) {
    return std::uint32_t{chunk[at]} << 24 | std::uint32_t{chunk[at + 1]} << 16 |
           std::uint32_t{chunk[at + 2]} << 8 | std::uint32_t{chunk[at + 3]};
  };
  const std::uint32_t width = big_endian(8);
  const std::uint32_t height = big_endian(12);
  if (width > kMaxCompareSide || height > kMaxCompareSide ||
      std::uint64_t{width} * height > kMaxComparePixels) {
    return "is " + std::to_string(width) + " x " + std::to_string(height) +
           " px, more than the limit of " + std::to_string(kMaxCompareSide) + " px a side and " +
           std::to_string(kMaxComparePixels) + " px in all";
  }
  if (std::fseek(file_, 8, SEEK_SET) != 0) return "cannot be read";
  return std::nullopt;
}

std::optional<std::string> PngRowReader::read_header() {
  png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error_, keep_error, ignore_warning);
  info_ = png_ != nullptr ? png_create_info_struct(png_) : nullptr;
  if (info_ == nullptr) return "cannot start the PNG reader";
  if (setjmp(png_jmpbuf(png_))) return "is a corrupt PNG: " + error_;
  png_init_io(png_, file_);
  png_set_sig_bytes(png_, 8);
  // Of the ancillary chunks only tRNS (transparency) changes the pixels compare reads; libpng
  // skips the others unread. Read, they cost time and a hostile file memory: libpng allocated
  // what an eXIf chunk claimed, 1.6 GB for one of 201 bytes, before finding no data.
  png_set_keep_unknown_chunks(png_, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
  png_read_info(png_, info_);
  width_ = png_get_image_width(png_, info_);
  height_ = png_get_image_height(png_, info_);
  if (png_get_interlace_type(png_, info_) != PNG_INTERLACE_NONE) {
    return "is an interlaced PNG, which compare does not read; save it without interlacing";
  }
  // Whatever the file holds, rows arrive as 8-bit RGBA.
  png_set_expand(png_);
  png_set_strip_16(png_);
  png_set_gray_to_rgb(png_);
  png_set_add_alpha(png_, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png_, info_);
  if (png_get_rowbytes(png_, info_) != std::size_t{4} * width_) {
    return "has a colour format compare cannot convert";
  }
  return std::nullopt;
}

std::optional<std::string> PngRowReader::read_row(unsigned char* rgba) {
  if (setjmp(png_jmpbuf(png_))) return "is truncated or corrupt: " + error_;
  png_read_row(png_, rgba, nullptr);
  return std::nullopt;
}

PngRowReader::~PngRowReader() {
  if (png_ != nullptr) png_destroy_read_struct(&png_, info_ != nullptr ? &info_ : nullptr, nullptr);
  if (file_ != nullptr) std::fclose(file_);
}

Result<std::unique_ptr<PngRowWriter>, std::string> PngRowWriter::open(
    const std::filesystem::path& path, std::uint32_t width, std::uint32_t height) {
  std::unique_ptr<PngRowWriter> writer(new PngRowWriter);
  writer->path_ = path;
  writer->temporary_ = path.string() + ".tmp-XXXXXX";
  const int fd = ::mkstemp(writer->temporary_.data());
  if (fd < 0) {
    writer->temporary_.clear();
    return path.string() + ": cannot create a file in its folder";
  }
  const mode_t mask = ::umask(0);  // mkstemp's 0600 would hide the image from a CI's web server
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  writer->file_ = ::fdopen(fd, "wb");
  if (writer->file_ == nullptr) {
    ::close(fd);
    return path.string() + ": cannot write";
  }
  writer->png_ =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &writer->error_, keep_error, ignore_warning);
  writer->info_ = writer->png_ != nullptr ? png_create_info_struct(writer->png_) : nullptr;
  if (writer->info_ == nullptr) return std::string("cannot start the PNG writer");
  if (setjmp(png_jmpbuf(writer->png_))) return path.string() + ": " + writer->error_;
  png_init_io(writer->png_, writer->file_);
  png_set_IHDR(writer->png_, writer->info_, width, height, 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(writer->png_, 1);
  // No row filters: choosing them per row is most of the time on a large composite.
  png_set_filter(writer->png_, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(writer->png_, writer->info_);
  return writer;
}

std::optional<std::string> PngRowWriter::write_row(const unsigned char* rgb) {
  if (setjmp(png_jmpbuf(png_))) return path_.string() + ": " + error_;
  png_write_row(png_, rgb);
  return std::nullopt;
}

std::optional<std::string> PngRowWriter::finish() {
  if (setjmp(png_jmpbuf(png_))) return path_.string() + ": " + error_;
  png_write_end(png_, nullptr);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) return path_.string() + ": write failed";
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    return path_.string() + ": cannot rename into place";
  }
  temporary_.clear();
  return std::nullopt;
}

PngRowWriter::~PngRowWriter() {
  if (png_ != nullptr) png_destroy_write_struct(&png_, info_ != nullptr ? &info_ : nullptr);
  if (file_ != nullptr) std::fclose(file_);
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

}  // namespace apfield::detail
