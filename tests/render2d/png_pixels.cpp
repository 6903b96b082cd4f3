#include "png_pixels.h"

#include <algorithm>
#include <csetjmp>

#include <gtest/gtest.h>
#include <png.h>

namespace apfield::testing {

Pixels decode_png(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) {
    ADD_FAILURE() << "libpng: " << image.message;
    return {};
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr) == 0) {
    ADD_FAILURE() << "libpng: " << image.message;
    return {};
  }
  return {static_cast<int>(image.width), static_cast<int>(image.height), std::move(rgb)};
}

namespace {

/// Where libpng reads a PNG in memory from.
struct MemoryReader {
  const std::string* bytes;
  std::size_t at = 0;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->at + length > reader->bytes->size()) png_error(png, "read past the end");
  std::copy_n(reader->bytes->data() + reader->at, length, reinterpret_cast<char*>(out));
  reader->at += length;
}

}  // namespace

std::optional<PixelDensity> pixel_density(const std::string& bytes) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  MemoryReader reader{&bytes};
  std::optional<PixelDensity> density;
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_set_read_fn(png, &reader, read_from_memory);
    png_read_info(png, info);
    png_uint_32 x = 0;
    png_uint_32 y = 0;
    int unit = 0;
    if (png_get_pHYs(png, info, &x, &y, &unit) != 0) {
      density = PixelDensity{x, y, unit == PNG_RESOLUTION_METER};
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return density;
}

}  // namespace apfield::testing
