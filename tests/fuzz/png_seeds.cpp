// Writes the PNG fuzzer's hand-made seeds into the folder given: a small image of every colour
// type and bit depth that compare converts, with transparency, palettes and ancillary chunks; the
// shapes at the edges of its row window (one pixel, one row, one column); and files it refuses
// (interlaced, truncated). The snapshot goldens are the other seeds: real figures, but all RGB.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <png.h>

namespace {

struct Seed {
  const char* name;
  int color_type;
  int bit_depth;
  std::uint32_t width;
  std::uint32_t height;
  bool transparency = false;  ///< a tRNS chunk
  bool interlaced = false;    ///< Adam7, which compare refuses
  bool ancillary = false;     ///< gAMA, sBIT, bKGD, pHYs and text chunks, which compare ignores
  bool stored = false;        ///< zlib level 0: mutations reach the pixels, not only the stream
  double keep = 1.0;          ///< the fraction of the file kept: below 1, a truncated file
};

const Seed kSeeds[] = {
    {"grey1", PNG_COLOR_TYPE_GRAY, 1, 17, 5},
    {"grey2", PNG_COLOR_TYPE_GRAY, 2, 9, 4},
    {"grey4_trns", PNG_COLOR_TYPE_GRAY, 4, 7, 3, true},
    {"grey8_trns", PNG_COLOR_TYPE_GRAY, 8, 12, 6, true},
    {"grey16", PNG_COLOR_TYPE_GRAY, 16, 5, 5},
    {"grey_alpha8", PNG_COLOR_TYPE_GRAY_ALPHA, 8, 6, 6},
    {"grey_alpha16", PNG_COLOR_TYPE_GRAY_ALPHA, 16, 4, 3},
    {"rgb8_ancillary", PNG_COLOR_TYPE_RGB, 8, 8, 8, false, false, true, true},
    {"rgb8_trns", PNG_COLOR_TYPE_RGB, 8, 5, 4, true},
    {"rgb16_trns", PNG_COLOR_TYPE_RGB, 16, 4, 4, true},
    {"rgba8_stored", PNG_COLOR_TYPE_RGBA, 8, 6, 5, false, false, false, true},
    {"rgba16", PNG_COLOR_TYPE_RGBA, 16, 3, 3},
    {"palette1", PNG_COLOR_TYPE_PALETTE, 1, 16, 2},
    {"palette2_trns", PNG_COLOR_TYPE_PALETTE, 2, 8, 3, true},
    {"palette4_trns", PNG_COLOR_TYPE_PALETTE, 4, 5, 5, true},
    {"palette8", PNG_COLOR_TYPE_PALETTE, 8, 10, 10},
    {"one_pixel", PNG_COLOR_TYPE_RGB, 8, 1, 1},
    {"one_row", PNG_COLOR_TYPE_RGBA, 8, 40, 1},
    {"one_column", PNG_COLOR_TYPE_GRAY, 8, 1, 40},
    {"interlaced", PNG_COLOR_TYPE_RGB, 8, 8, 8, false, true},
    {"truncated", PNG_COLOR_TYPE_RGB, 8, 20, 20, false, false, false, true, 0.6},
};

void append_to(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flush_nothing(png_structp) {}

void add_palette(png_structp png, png_infop info, const Seed& seed) {
  const int entries = 1 << seed.bit_depth;
  std::vector<png_color> palette(static_cast<std::size_t>(entries));
  for (int i = 0; i < entries; ++i) {
    palette[static_cast<std::size_t>(i)] = {static_cast<png_byte>(i * 71),
                                            static_cast<png_byte>(i * 13),
                                            static_cast<png_byte>(255 - i * 29)};
  }
  png_set_PLTE(png, info, palette.data(), entries);
  if (seed.transparency) {
    const png_byte alpha[] = {0, 128, 255};
    png_set_tRNS(png, info, alpha, 3, nullptr);
  }
}

void add_ancillary(png_structp png, png_infop info) {
  png_set_gAMA(png, info, 0.45455);
  png_color_8 significant{.red = 5, .green = 6, .blue = 5};
  png_set_sBIT(png, info, &significant);
  png_color_16 background{.red = 10, .green = 20, .blue = 30};
  png_set_bKGD(png, info, &background);
  png_set_pHYs(png, info, 3937, 3937, PNG_RESOLUTION_METER);
  char key_title[] = "Title";
  char title[] = "a seed";
  char key_comment[] = "Comment";
  char comment[] = "compressed text, which compare skips";
  png_text text[] = {
      {.compression = PNG_TEXT_COMPRESSION_NONE, .key = key_title, .text = title},
      {.compression = PNG_TEXT_COMPRESSION_zTXt, .key = key_comment, .text = comment},
  };
  png_set_text(png, info, text, 2);
}

std::vector<unsigned char> encode(const Seed& seed) {
  std::vector<unsigned char> encoded;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) return {};
  png_set_write_fn(png, &encoded, append_to, flush_nothing);
  png_set_IHDR(png, info, seed.width, seed.height, seed.bit_depth, seed.color_type,
               seed.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (seed.stored) png_set_compression_level(png, 0);
  if (seed.color_type == PNG_COLOR_TYPE_PALETTE) add_palette(png, info, seed);
  if (seed.transparency && seed.color_type != PNG_COLOR_TYPE_PALETTE) {
    png_color_16 key{.red = 200, .green = 100, .blue = 50, .gray = 3};
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  if (seed.ancillary) add_ancillary(png, info);
  png_write_info(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  std::vector<png_byte> pixels(row_bytes * seed.height);
  // Any bytes are valid samples, and every palette has an entry for every index.
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<png_byte>(i * 37 + i / 7);
  std::vector<png_bytep> rows(seed.height);
  for (std::uint32_t y = 0; y < seed.height; ++y) rows[y] = pixels.data() + row_bytes * y;
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  encoded.resize(static_cast<std::size_t>(static_cast<double>(encoded.size()) * seed.keep));
  return encoded;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " FOLDER\n";
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  std::filesystem::create_directories(folder);
  for (const Seed& seed : kSeeds) {
    const std::vector<unsigned char> bytes = encode(seed);
    const std::filesystem::path path = folder / (std::string(seed.name) + ".png");
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (bytes.empty() || !out) {
      std::cerr << path.string() << ": cannot be written\n";
      return 1;
    }
  }
  return 0;
}
