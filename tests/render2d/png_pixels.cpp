#include "png_pixels.h"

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

}  // namespace apfield::testing
