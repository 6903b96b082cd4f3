#include "gif_lzw.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gif_lib.h>
#include <gtest/gtest.h>

namespace apfield::detail {
namespace {

int append_bytes(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)
      ->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
  return length;
}

/// The image data giflib writes for `indices` as one image `width` pixels wide, with a
/// 256-colour palette: from the minimum code size to the empty block that ends the codes.
std::string giflib_image_data(const std::vector<std::uint8_t>& indices, int width) {
  std::string bytes;
  int error = 0;
  GifFileType* gif = EGifOpen(&bytes, append_bytes, &error);
  if (gif == nullptr) return "EGifOpen failed";
  std::vector<GifColorType> colors(256, GifColorType{0, 0, 0});
  ColorMapObject* map = GifMakeMapObject(256, colors.data());
  const int height = static_cast<int>(indices.size()) / width;
  EGifPutScreenDesc(gif, width, height, 8, 0, map);
  GifFreeMapObject(map);
  EGifPutImageDesc(gif, 0, 0, width, height, false, nullptr);
  const std::size_t descriptor_end = bytes.size() - 1;  // the code size is already written
  std::vector<GifPixelType> row(static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      row[static_cast<std::size_t>(x)] = indices[static_cast<std::size_t>(y * width + x)];
    EGifPutLine(gif, row.data(), width);
  }
  EGifCloseFile(gif, &error);
  bytes.pop_back();  // the trailer
  return bytes.substr(descriptor_end);
}

std::string our_image_data(const std::vector<std::uint8_t>& indices) {
  std::string bytes;
  GifLzwEncoder encoder;
  encoder.encode(indices, bytes);
  return bytes;
}

/// Indices drawn from the first `colors` of a fixed pseudo-random sequence.
std::vector<std::uint8_t> scattered(std::size_t count, std::uint32_t colors) {
  std::vector<std::uint8_t> indices(count);
  std::uint32_t state = 12345;
  for (std::uint8_t& index : indices) {
    state = state * 1664525u + 1013904223u;
    index = static_cast<std::uint8_t>((state >> 16) % colors);
  }
  return indices;
}

TEST(GifLzwEncoder, WritesGiflibsBytesForOneColour) {
  const std::vector<std::uint8_t> indices(500 * 400, 7);
  EXPECT_EQ(our_image_data(indices), giflib_image_data(indices, 500));
}

TEST(GifLzwEncoder, WritesGiflibsBytesForOnePixel) {
  const std::vector<std::uint8_t> indices{200};
  EXPECT_EQ(our_image_data(indices), giflib_image_data(indices, 1));
}

TEST(GifLzwEncoder, WritesGiflibsBytesThroughManyTableClears) {
  // Random indices fill the 4095-code table every few thousand pixels.
  const std::vector<std::uint8_t> indices = scattered(300 * 300, 256);
  EXPECT_EQ(our_image_data(indices), giflib_image_data(indices, 300));
}

TEST(GifLzwEncoder, WritesGiflibsBytesForFramesOfAnimations) {
  // A few colours in runs, broken by the transparent index: what a frame's changed rectangle
  // holds. Every length from 1 to 600 pixels, so that codes widen and blocks fill at every
  // possible place.
  for (std::size_t count = 1; count <= 600; ++count) {
    std::vector<std::uint8_t> indices = scattered(count, 4);
    for (std::size_t i = 0; i < count; ++i) {
      if (i % 13 < 8) indices[i] = 255;
    }
    ASSERT_EQ(our_image_data(indices), giflib_image_data(indices, static_cast<int>(count)))
        << count;
  }
}

TEST(GifLzwEncoder, WritesGiflibsBytesForLongRunsBetweenSpecks) {
  // A changed rectangle of a frame: rows of the transparent index, a few runs of another colour
  // and specks of many colours, long enough for runs of thousands and several table clears.
  std::vector<std::uint8_t> indices(800 * 300, 255);
  const std::vector<std::uint8_t> specks = scattered(indices.size(), 256);
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (i % 997 < 40) indices[i] = specks[i];
    if (i % 5003 < 700) indices[i] = 3;
  }
  EXPECT_EQ(our_image_data(indices), giflib_image_data(indices, 800));
}

TEST(GifLzwEncoder, WritesTheSameBytesWhenUsedAgain) {
  GifLzwEncoder encoder;
  std::string first;
  std::string second;
  encoder.encode(scattered(20000, 256), first);
  encoder.encode(scattered(20000, 256), second);
  EXPECT_EQ(first, second);
}

}  // namespace
}  // namespace apfield::detail
