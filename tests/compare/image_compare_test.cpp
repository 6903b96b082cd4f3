#include "apfield/compare/image_compare.h"

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <vector>

#include "png_rows.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

namespace apfield {
namespace {

namespace fs = std::filesystem;

/// An RGB image in memory, row-major.
struct Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<unsigned char> rgb;
  unsigned char* at(std::uint32_t x, std::uint32_t y) {
    return rgb.data() + 3 * (std::size_t{y} * width + x);
  }
};

Image read_image(const fs::path& path) {
  auto reader = detail::PngRowReader::open(path);
  if (!reader) throw std::runtime_error(reader.error());
  Image image{reader.value()->width(), reader.value()->height(), {}};
  std::vector<unsigned char> rgba(std::size_t{4} * image.width);
  for (std::uint32_t y = 0; y < image.height; ++y) {
    if (auto error = reader.value()->read_row(rgba.data())) throw std::runtime_error(*error);
    for (std::uint32_t x = 0; x < image.width; ++x) {
      for (std::size_t c = 0; c < 3; ++c) image.rgb.push_back(rgba[4 * x + c]);
    }
  }
  return image;
}

void write_image(const fs::path& path, const Image& image) {
  auto writer = detail::PngRowWriter::open(path, image.width, image.height);
  ASSERT_TRUE(writer.ok()) << writer.error();
  for (std::uint32_t y = 0; y < image.height; ++y) {
    ASSERT_FALSE(writer.value()->write_row(image.rgb.data() + 3 * std::size_t{y} * image.width));
  }
  ASSERT_FALSE(writer.value()->finish());
}

/// A PNG of another colour type or depth, written with libpng directly: `fill` gives each
/// sample's value.
void write_png(const fs::path& path, std::uint32_t width, std::uint32_t height, int color_type,
               int bit_depth,
               const std::function<unsigned(std::uint32_t, std::uint32_t, int)>& fill) {
  FILE* file = std::fopen(path.c_str(), "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const int channels = color_type == PNG_COLOR_TYPE_GRAY ? 1 : 3;
  const int bytes = bit_depth / 8;
  std::vector<unsigned char> row(std::size_t{width} * static_cast<std::size_t>(channels * bytes));
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) {
        const unsigned value = fill(x, y, c);
        const std::size_t at =
            (x * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)) *
            static_cast<std::size_t>(bytes);
        if (bytes == 2) {
          row[at] = static_cast<unsigned char>(value >> 8);
          row[at + 1] = static_cast<unsigned char>(value & 0xff);
        } else {
          row[at] = static_cast<unsigned char>(value);
        }
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

const fs::path kGolden = fs::path(APFIELD_SNAPSHOTS_DIR) / "fig05_unicycle_trajectory.png";

class CompareTest : public testing::TemporaryDirectoryTest {
 protected:
  Result<Comparison, Error> compare(const fs::path& actual, CompareTolerance tolerance = {},
                                    std::optional<fs::path> diff = std::nullopt) {
    return compare_png_files(kGolden, actual, tolerance, diff);
  }
};

TEST_F(CompareTest, AnImageEqualsItself) {
  const auto result = compare(kGolden);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result.value().passed);
  EXPECT_EQ(result.value().rms, 0.0);
  EXPECT_EQ(result.value().diff_pixels, 0u);
  EXPECT_EQ(result.value().width, 800u);
}

// The guard: a golden altered by a few pixels must fail, with the numbers the change implies.
TEST_F(CompareTest, AFewChangedPixelsFailWithTheRightNumbers) {
  Image image = read_image(kGolden);
  std::uint64_t squares = 0;
  for (std::uint32_t x = 100; x < 105; ++x) {  // five pixels of the white margin turned red
    unsigned char* p = image.at(x, 100);
    ASSERT_EQ(p[0], 255);
    squares += 255u * 255u * 2u;  // green and blue drop from 255 to 0
    p[1] = p[2] = 0;
  }
  write_image(dir_ / "altered.png", image);
  const auto result = compare(dir_ / "altered.png", {}, dir_ / "diff.png");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_FALSE(result.value().passed);
  EXPECT_EQ(result.value().diff_pixels, 5u);
  EXPECT_NEAR(result.value().rms, std::sqrt(static_cast<double>(squares) / (800.0 * 800.0 * 3.0)),
              1e-12);
  EXPECT_DOUBLE_EQ(result.value().diff_ratio, 5.0 / (800 * 800));
  EXPECT_EQ(comparison_line("altered", result.value(), {}),
            "altered: FAIL rms=0.582 (tol 0), 5 px (0.00%) differ (max 0)");

  const Image diff = read_image(dir_ / "diff.png");
  EXPECT_EQ(diff.width, 3u * 800u + 12u);  // expected | actual | difference, with two gaps
  Image composite = diff;
  const unsigned char* marked = composite.at(2 * 806 + 102, 100);
  EXPECT_GT(marked[0], 200);  // red in the difference panel
  EXPECT_LT(marked[1], 50);

  const auto tolerated = compare(dir_ / "altered.png", {.rms = 0.6, .max_diff_pixels = 5});
  EXPECT_TRUE(tolerated.value().passed);
}

TEST_F(CompareTest, AShiftedMarkerFails) {
  Image image = read_image(kGolden);
  const Image original = image;
  // Move a 40 x 40 block around the start marker (2, 1) six pixels to the right.
  for (std::uint32_t y = 560; y < 600; ++y) {
    for (std::uint32_t x = 240; x < 280; ++x) {
      std::copy_n(const_cast<Image&>(original).at(x, y), 3, image.at(x + 6, y));
    }
  }
  write_image(dir_ / "shifted.png", image);
  const auto result = compare(dir_ / "shifted.png");
  ASSERT_TRUE(result.ok());
  EXPECT_FALSE(result.value().passed);
  EXPECT_GT(result.value().diff_pixels, 20u);
  EXPECT_GT(result.value().rms, 0.5);  // beyond the snapshot tests' tolerance
}

TEST_F(CompareTest, AntiAliasedEdgePixelsAreNotCounted) {
  // Black | grey edge | white: only the edge column differs, by a shade.
  Image a{9, 9, std::vector<unsigned char>(9 * 9 * 3)};
  Image b = a;
  for (std::uint32_t y = 0; y < 9; ++y) {
    for (std::uint32_t x = 0; x < 9; ++x) {
      const unsigned char value = x < 4 ? 0 : x == 4 ? 128 : 255;
      std::fill_n(a.at(x, y), 3, value);
      std::fill_n(b.at(x, y), 3, x == 4 ? 60 : value);
    }
  }
  write_image(dir_ / "a.png", a);
  write_image(dir_ / "b.png", b);
  const auto result = compare_png_files(dir_ / "a.png", dir_ / "b.png", {});
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.value().diff_pixels, 0u);
  EXPECT_EQ(result.value().antialiased_pixels, 9u);
  EXPECT_FALSE(result.value().passed);  // the RMS still sees the change
}

TEST_F(CompareTest, ReadsGreyAnd16BitImagesAsTheColoursTheyHold) {
  const auto grey = [](std::uint32_t x, std::uint32_t, int) { return x * 20u; };
  write_png(dir_ / "grey8.png", 10, 4, PNG_COLOR_TYPE_GRAY, 8, grey);
  write_png(dir_ / "rgb16.png", 10, 4, PNG_COLOR_TYPE_RGB, 16,
            [](std::uint32_t x, std::uint32_t, int) { return x * 20u * 257u; });
  const auto result = compare_png_files(dir_ / "grey8.png", dir_ / "rgb16.png", {});
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result.value().passed);
  EXPECT_EQ(result.value().rms, 0.0);
}

TEST_F(CompareTest, ASizeMismatchFailsNamingBothSizes) {
  Image image = read_image(kGolden);
  image.height = 600;
  image.rgb.resize(std::size_t{3} * 800 * 600);
  write_image(dir_ / "short.png", image);
  const auto result = compare(dir_ / "short.png");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::runtime_failure);
  EXPECT_EQ(result.error().message, "sizes differ: expected 800 x 800 px, actual 800 x 600 px");
}

TEST_F(CompareTest, UnreadableInputsAreNamed) {
  std::ofstream(dir_ / "empty.png").close();
  std::ofstream(dir_ / "text.png") << "not an image\n";
  {
    std::ifstream golden(kGolden, std::ios::binary);
    std::vector<char> head(5000);
    golden.read(head.data(), static_cast<std::streamsize>(head.size()));
    std::ofstream(dir_ / "truncated.png", std::ios::binary).write(head.data(), 5000);
  }
  const std::pair<const char*, const char*> cases[] = {
      {"missing.png", "no such file"},
      {"empty.png", "is empty, not a PNG"},
      {"text.png", "is not a PNG file"},
      {"truncated.png", "is truncated or corrupt"},
  };
  for (const auto& [file, message] : cases) {
    const auto result = compare(dir_ / file);
    ASSERT_FALSE(result.ok()) << file;
    EXPECT_EQ(result.error().kind, ErrorKind::bad_input) << file;
    EXPECT_NE(result.error().message.find(message), std::string::npos) << result.error().message;
    EXPECT_NE(result.error().message.find(file), std::string::npos) << result.error().message;
  }
  const auto directory = compare(dir_);
  ASSERT_FALSE(directory.ok());
  EXPECT_NE(directory.error().message.find("not a regular file"), std::string::npos);
}

TEST_F(CompareTest, RefusesAnImageClaimingToBeHuge) {
  // A valid signature and header chunk claiming 100,000 x 100,000 px, and nothing else.
  std::string png("\x89PNG\r\n\x1a\n", 8);
  const std::array<unsigned char, 17> ihdr{'I', 'H',  'D',  'R', 0, 1, 0x86, 0xa0, 0,
                                           1,   0x86, 0xa0, 8,   2, 0, 0,    0};
  png += std::string("\0\0\0\x0d", 4);
  png.append(reinterpret_cast<const char*>(ihdr.data()), ihdr.size());
  const auto crc = static_cast<std::uint32_t>(crc32(0, ihdr.data(), ihdr.size()));
  for (int shift = 24; shift >= 0; shift -= 8) png += static_cast<char>((crc >> shift) & 0xff);
  std::ofstream(dir_ / "huge.png", std::ios::binary) << png;
  const auto result = compare(dir_ / "huge.png");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::bad_input);
  EXPECT_NE(result.error().message.find("100000 x 100000 px, more than the limit"),
            std::string::npos)
      << result.error().message;
}

TEST_F(CompareTest, ComparesTenThousandPixelsSquareRowByRow) {
  Image white{10'000, 1, std::vector<unsigned char>(3 * 10'000, 255)};
  for (const char* name : {"a.png", "b.png"}) {
    auto writer = detail::PngRowWriter::open(dir_ / name, 10'000, 10'000);
    ASSERT_TRUE(writer.ok());
    for (int y = 0; y < 10'000; ++y) ASSERT_FALSE(writer.value()->write_row(white.rgb.data()));
    ASSERT_FALSE(writer.value()->finish());
  }
  const auto result = compare_png_files(dir_ / "a.png", dir_ / "b.png", {});
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result.value().passed);
  EXPECT_EQ(result.value().width, 10'000u);
}

TEST(ComparisonJson, NamesMetricToleranceAndVerdict) {
  const Comparison failed{
      .width = 4, .height = 4, .rms = 3.25, .diff_pixels = 2, .diff_ratio = 0.125};
  const std::string json = comparison_json("fig", failed, {.rms = 0.5});
  EXPECT_NE(json.find("\"verdict\": \"fail\""), std::string::npos);
  EXPECT_NE(json.find("\"rms\": 3.25"), std::string::npos);
  EXPECT_NE(json.find("\"max_diff_pixels\": 0"), std::string::npos);
}

}  // namespace
}  // namespace apfield
