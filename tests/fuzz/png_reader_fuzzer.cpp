// libFuzzer target: any bytes as a PNG file given to `apfield compare`. The image is read row by
// row and compared with itself, as compare reads and compares two files; a small one is also
// compared, both ways round, with a copy of it in which some pixels are changed. Besides a crash, a
// sanitizer finding or a leak, it is a bug when a refusal has no sentence, when an image differs
// from itself, or when the comparison depends on which image is called the expected one.

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "compare_images.h"
#include "png_rows.h"
#include <png.h>

namespace {

using namespace apfield;
using detail::NamedImage;
using detail::PngRowReader;

/// Images up to this many pixels are also compared with a changed copy; larger ones cost more time
/// than the few extra branches they reach are worth.
constexpr std::uint64_t kMaxChangedCopyPixels = 1 << 16;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "png_reader_fuzzer: %s\n", what.c_str());
  std::abort();
}

void expect(bool holds, const std::string& what) {
  if (!holds) fail(what);
}

std::unique_ptr<PngRowReader> open_again(std::span<const unsigned char> bytes) {
  auto reader = PngRowReader::open_memory(bytes);
  if (!reader) fail("bytes read once cannot be read again: " + reader.error());
  return std::move(reader).value();
}

/// Every row of the image, 8-bit RGBA, or nothing when a row cannot be read.
std::optional<std::vector<unsigned char>> read_pixels(std::span<const unsigned char> bytes) {
  const auto reader = open_again(bytes);
  std::vector<unsigned char> rgba(std::size_t{4} * reader->width() * reader->height());
  for (std::uint32_t y = 0; y < reader->height(); ++y) {
    if (reader->read_row(rgba.data() + std::size_t{4} * reader->width() * y)) return std::nullopt;
  }
  return rgba;
}

void append_to(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flush_nothing(png_structp) {}

/// `rgba` encoded as an 8-bit RGBA PNG in memory.
std::vector<unsigned char> encode(const std::vector<unsigned char>& rgba, std::uint32_t width,
                                  std::uint32_t height) {
  std::vector<unsigned char> encoded;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr || setjmp(png_jmpbuf(png))) fail("libpng cannot encode the changed copy");
  png_set_write_fn(png, &encoded, append_to, flush_nothing);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (std::uint32_t y = 0; y < height; ++y) {
    png_write_row(png, rgba.data() + std::size_t{4} * width * y);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return encoded;
}

Comparison compare(std::span<const unsigned char> expected, std::span<const unsigned char> actual) {
  const auto first = open_again(expected);
  const auto second = open_again(actual);
  auto compared = detail::compare_images({*first, "expected"}, {*second, "actual"}, {});
  if (!compared)
    fail("images that were read whole cannot be compared: " + compared.error().message);
  return compared.value();
}

/// Compares the image with a copy in which every fifth pixel (in a diagonal pattern) has its
/// colour inverted, both ways round.
void compare_with_changed_copy(std::span<const unsigned char> bytes, std::uint32_t width,
                               std::uint32_t height) {
  const auto pixels = read_pixels(bytes);
  if (!pixels) fail("an image that compared whole cannot be read whole");
  std::vector<unsigned char> changed = *pixels;
  std::uint64_t changed_pixels = 0;
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      if ((std::uint64_t{x} * 2 + y) % 5 != 0) continue;
      unsigned char* pixel = changed.data() + 4 * (std::size_t{width} * y + x);
      for (int c = 0; c < 3; ++c) pixel[c] = static_cast<unsigned char>(255 - pixel[c]);
      ++changed_pixels;
    }
  }
  const std::vector<unsigned char> copy = encode(changed, width, height);
  const Comparison forward = compare(bytes, copy);
  const Comparison backward = compare(copy, bytes);
  expect(forward.rms == backward.rms && forward.diff_pixels == backward.diff_pixels &&
             forward.antialiased_pixels == backward.antialiased_pixels,
         "the comparison depends on which image is the expected one");
  expect(std::isfinite(forward.rms) && forward.rms > 0.0 && forward.rms <= 255.0,
         "the RMS of a changed copy is not in (0, 255]");
  expect(forward.diff_pixels + forward.antialiased_pixels <= changed_pixels,
         "more pixels differ than were changed");
  expect(forward.diff_ratio >= 0.0 && forward.diff_ratio <= 1.0, "the diff ratio is not in [0, 1]");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const unsigned char> bytes(data, size);
  auto expected = PngRowReader::open_memory(bytes);
  if (!expected) {
    expect(!expected.error().empty(), "a refused PNG has no reason");
    return 0;
  }
  const auto actual = open_again(bytes);
  const auto itself = detail::compare_images({*expected.value(), "expected"}, {*actual, "actual"},
                                             {.rms = 0.0, .max_diff_pixels = 0});
  if (!itself) {
    expect(itself.error().kind == ErrorKind::bad_input &&
               itself.error().message.starts_with("expected: ") &&
               itself.error().message.size() > 10,
           "a corrupt image is not reported as unreadable, with a reason");
    return 0;
  }
  const Comparison& same = itself.value();
  expect(same.rms == 0.0 && same.diff_pixels == 0 && same.antialiased_pixels == 0 && same.passed,
         "an image differs from itself");
  if (std::uint64_t{same.width} * same.height <= kMaxChangedCopyPixels) {
    compare_with_changed_copy(bytes, same.width, same.height);
  }
  return 0;
}
