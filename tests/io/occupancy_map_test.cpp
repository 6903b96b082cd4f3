#include "apfield/io/occupancy_map.h"

#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "support/temporary_directory.h"
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

namespace apfield {
namespace {

const std::filesystem::path kMaps = std::filesystem::path(APFIELD_FIGURES_DIR) / "maps";

/// The cell map_server's trinary mode gives an 8-bit grey pixel, by its own formula.
Cell trinary(unsigned char value, double occupied_thresh, double free_thresh) {
  const double occupancy = (255.0 - value) / 255.0;
  if (occupancy > occupied_thresh) return Cell::occupied;
  if (occupancy < free_thresh) return Cell::free;
  return Cell::unknown;
}

/// Checks a real map cell by cell against the last width * height bytes of its P5 image (the
/// raster, read without the reader's header parsing), the image's top row being the grid's last.
void expect_cells_match_raster(const OccupancyGrid& grid, const std::filesystem::path& image,
                               double occupied_thresh, double free_thresh) {
  const std::string bytes = testing::read_file(image);
  const std::size_t cells =
      static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  ASSERT_GT(bytes.size(), cells);
  const std::string raster = bytes.substr(bytes.size() - cells);
  std::array<std::size_t, 3> expected{};
  std::array<std::size_t, 3> read{};
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const auto value =
          static_cast<unsigned char>(raster[static_cast<std::size_t>(y * grid.width + x)]);
      const Cell cell = trinary(value, occupied_thresh, free_thresh);
      ++expected[static_cast<std::size_t>(cell)];
      const Cell got = cell_at(grid, {.column = x, .row = grid.height - 1 - y});
      ++read[static_cast<std::size_t>(got)];
      ASSERT_EQ(got, cell) << "image pixel (" << x << ", " << y << ")";
    }
  }
  EXPECT_EQ(read, expected);
}

/// One of the real maps of figures/maps/, what its YAML file says, and its count of occupied
/// pixels (value 0), counted by `od`.
struct RealMap {
  std::string name;
  int width = 0;
  int height = 0;
  Vec2 origin;
  double occupied_thresh = 0.0;
  double free_thresh = 0.0;
  long occupied_pixels = 0;
};

class RealMaps : public ::testing::TestWithParam<RealMap> {};

TEST_P(RealMaps, ReadCellByCellAsTheirImagesSay) {
  const RealMap& real = GetParam();
  const auto map = load_occupancy_map(kMaps / (real.name + ".yaml"));
  ASSERT_TRUE(map.ok()) << to_string(map.error());
  const OccupancyGrid& grid = map.value();
  EXPECT_EQ(grid.width, real.width);
  EXPECT_EQ(grid.height, real.height);
  EXPECT_EQ(grid.resolution, 0.05);
  EXPECT_EQ(grid.origin, real.origin);
  expect_cells_match_raster(grid, kMaps / (real.name + ".pgm"), real.occupied_thresh,
                            real.free_thresh);
  EXPECT_EQ(std::count(grid.cells.begin(), grid.cells.end(), Cell::occupied), real.occupied_pixels);
}

// The TurtleBot3 world's image holds 7,903 free (254), 870 occupied (0) and 138,683 unknown (205)
// pixels; the depot's 170,587, 5,947 and 8,894.
INSTANTIATE_TEST_SUITE_P(
    OccupancyMap, RealMaps,
    ::testing::Values(RealMap{"tb3_sandbox", 384, 384, Vec2(-10.0, -10.0), 0.65, 0.196, 870},
                      RealMap{"depot", 604, 307, Vec2(0.0, 0.0), 0.65, 0.25, 5947}),
    [](const auto& test) { return test.param.name; });

/// A map of small hand-made images in a fresh folder.
class SmallMap : public testing::TemporaryDirectoryTest {
 protected:
  void write(const std::string& name, const std::string& content) {
    std::ofstream(dir_ / name, std::ios::binary) << content;
  }

  /// map.yaml naming `image`, with `extra` lines after the usual keys.
  void write_yaml(const std::string& image, const std::string& extra = "") {
    write("map.yaml", "image: " + image +
                          "\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                          extra);
  }

  /// map.yaml with the given lines only.
  void write_yaml_lines(const std::string& lines) { write("map.yaml", lines); }

  Result<OccupancyGrid, Error> load() { return load_occupancy_map(dir_ / "map.yaml"); }

  std::vector<Cell> cells(const std::string& extra = "") {
    write_yaml(image_, extra);
    const auto map = load();
    EXPECT_TRUE(map.ok()) << to_string(map.error());
    return map.ok() ? map.value().cells : std::vector<Cell>{};
  }

  std::string error() {
    const auto map = load();
    EXPECT_FALSE(map.ok());
    return map.ok() ? std::string() : to_string(map.error());
  }

  /// Writes a PNG of `width` x 1 pixels in libpng's `format` (PNG_FORMAT_GRAY, _GA, _RGB, _RGBA).
  void write_png(const std::string& name, std::uint32_t format, std::uint32_t width,
                 const std::vector<unsigned char>& pixels) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = width;
    image.height = 1;
    image.format = format;
    ASSERT_NE(png_image_write_to_file(&image, (dir_ / name).c_str(), 0, pixels.data(), 0, nullptr),
              0);
    image_ = name;
  }

  std::string image_ = "map.pgm";
};

const std::vector<Cell> kFreeOccupiedUnknown = {Cell::free, Cell::occupied, Cell::unknown};

TEST_F(SmallMap, RowZeroOfTheGridIsTheBottomRowOfTheImage) {
  write("map.pgm", "P2\n2 2\n255\n0 254\n254 254\n");
  const std::vector<Cell> grid_cells = cells();
  ASSERT_EQ(grid_cells.size(), 4U);
  // The occupied pixel is the image's top-left one: the grid's last row, at high y.
  EXPECT_EQ(grid_cells, (std::vector<Cell>{Cell::free, Cell::free, Cell::occupied, Cell::free}));
  const OccupancyGrid grid = load().value();
  EXPECT_EQ(cell_centre(grid, {.column = 0, .row = 1}), Vec2(1.25, 2.75));
}

TEST_F(SmallMap, PlainAndBinaryPgmGiveTheSameGrid) {
  write("map.pgm", "P2\n# a comment\n3 2 # and another\n255\n254 0 205\n100 200 30\n");
  const std::vector<Cell> plain = cells();
  write("map.pgm", std::string("P5 3\n#comment\n2\n255\n\xfe\x00\xcd\x64\xc8\x1e", 26));
  EXPECT_EQ(cells(), plain);
  EXPECT_EQ(plain, (std::vector<Cell>{Cell::unknown, Cell::unknown, Cell::occupied, Cell::free,
                                      Cell::occupied, Cell::unknown}));
}

TEST_F(SmallMap, SixteenBitSamplesAreReadRelativeToMaxval) {
  // 65,535 is white (free), 0 black (occupied), 40,000 of 65,535 (occupancy 0.39) unknown.
  write("map.pgm", std::string("P5\n3 1\n65535\n\xff\xff\x00\x00\x9c\x40", 19));
  EXPECT_EQ(cells(), kFreeOccupiedUnknown);
  write("map.pgm", "P2\n3 1\n1000\n1000 0 610\n");
  EXPECT_EQ(cells(), kFreeOccupiedUnknown);
}

TEST_F(SmallMap, NegateSwapsDarkAndLight) {
  write("map.pgm", "P2\n3 1\n255\n0 255 128\n");
  write_yaml("map.pgm");
  write("map.yaml",
        testing::read_file(dir_ / "map.yaml")
            .replace(testing::read_file(dir_ / "map.yaml").find("negate: 0"), 9, "negate: 1"));
  const auto map = load();
  ASSERT_TRUE(map.ok()) << to_string(map.error());
  EXPECT_EQ(map.value().cells, kFreeOccupiedUnknown);
}

TEST_F(SmallMap, ReadsGreyAndRgbPng) {
  write_png("grey.png", PNG_FORMAT_GRAY, 3, {254, 0, 205});
  EXPECT_EQ(cells(), kFreeOccupiedUnknown);
  // Colour channels are averaged: (254 + 254 + 250) / 3 is light, (0 + 30 + 0) / 3 dark.
  write_png("colour.png", PNG_FORMAT_RGB, 3, {254, 254, 250, 0, 30, 0, 205, 205, 205});
  EXPECT_EQ(cells(), kFreeOccupiedUnknown);
}

TEST_F(SmallMap, TrinaryAveragesAlphaInAndScaleMakesTransparentPixelsUnknown) {
  // White and opaque; white and transparent; black and opaque.
  write_png("alpha.png", PNG_FORMAT_GA, 3, {255, 255, 255, 0, 0, 255});
  // Trinary: the transparent white pixel averages to (3 * 255 + 0) / 4, occupancy 0.25: unknown.
  EXPECT_EQ(cells(), (std::vector<Cell>{Cell::free, Cell::unknown, Cell::occupied}));
  EXPECT_EQ(cells("mode: scale\n"), (std::vector<Cell>{Cell::free, Cell::unknown, Cell::occupied}));
  write_png("rgba.png", PNG_FORMAT_RGBA, 2, {0, 0, 0, 0, 255, 255, 255, 100});
  // Trinary: (0 + 0 + 0 + 0) / 4 is black, so occupied, and (3 * 255 + 100) / 4 light, so free;
  // scale: both partly transparent, so unknown.
  EXPECT_EQ(cells(), (std::vector<Cell>{Cell::occupied, Cell::free}));
  EXPECT_EQ(cells("mode: scale\n"), (std::vector<Cell>{Cell::unknown, Cell::unknown}));
}

TEST_F(SmallMap, ScaleClassifiesByThresholdsAndLeavesTheMiddleUnknown) {
  write("map.pgm", "P2\n4 1\n255\n255 0 128 210\n");
  EXPECT_EQ(cells("mode: scale\n"),
            (std::vector<Cell>{Cell::free, Cell::occupied, Cell::unknown, Cell::free}));
}

TEST_F(SmallMap, RawReadsOccupancyInPercent) {
  // 0 % and 10 % are free, 100 % and 70 % occupied, 50 % between, 101 and 255 no value.
  write("map.pgm", "P2\n6 1\n255\n0 10 100 70 50 255\n");
  EXPECT_EQ(cells("mode: raw\n"),
            (std::vector<Cell>{Cell::free, Cell::free, Cell::occupied, Cell::occupied,
                               Cell::unknown, Cell::unknown}));
}

TEST_F(SmallMap, RefusesAMissingImage) {
  write_yaml("absent.pgm");
  const std::string message = error();
  EXPECT_NE(message.find("map.yaml:1:8: image: "), std::string::npos) << message;
  EXPECT_NE(message.find("absent.pgm: no such file"), std::string::npos) << message;
}

TEST_F(SmallMap, RefusesMissingKeys) {
  write("map.pgm", "P2\n1 1\n255\n0\n");
  write_yaml_lines(
      "resolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.6\nfree_thresh: 0.2\n");
  EXPECT_NE(error().find("map.yaml:1:1: map file: missing required key 'image'"), std::string::npos)
      << error();
  write_yaml_lines(
      "image: map.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.6\nfree_thresh: 0.2\n");
  EXPECT_NE(error().find("resolution"), std::string::npos) << error();
}

TEST_F(SmallMap, RefusesBadNumbers) {
  write("map.pgm", "P2\n1 1\n255\n0\n");
  const std::string rest = "origin: [0, 0, 0]\nnegate: 0\n";
  write_yaml_lines("image: map.pgm\nresolution: 0\n" + rest +
                   "occupied_thresh: 0.6\nfree_thresh: 0.2\n");
  EXPECT_NE(error().find("map.yaml:2:13: resolution: must be > 0, got 0"), std::string::npos)
      << error();
  write_yaml_lines("image: map.pgm\nresolution: 1\n" + rest +
                   "occupied_thresh: 1.5\nfree_thresh: 0.2\n");
  EXPECT_NE(error().find("map.yaml:5:18: occupied_thresh: must be from 0 to 1"), std::string::npos)
      << error();
  write_yaml_lines("image: map.pgm\nresolution: 1\n" + rest +
                   "occupied_thresh: 0.6\nfree_thresh: -0.1\n");
  EXPECT_NE(error().find("map.yaml:6:14: free_thresh: must be from 0 to 1"), std::string::npos)
      << error();
  write_yaml_lines("image: map.pgm\nresolution: 1\n" + rest +
                   "occupied_thresh: 0.3\nfree_thresh: 0.4\n");
  EXPECT_NE(error().find("map.yaml:6:14: free_thresh: must be less than occupied_thresh (0.3)"),
            std::string::npos)
      << error();
  write_yaml_lines(
      "image: map.pgm\nresolution: 1\norigin: [0, 0, 0.5]\nnegate: 0\n"
      "occupied_thresh: 0.6\nfree_thresh: 0.2\n");
  EXPECT_NE(error().find("map.yaml:3:9: origin: a rotated map (yaw 0.5 rad) is not supported yet"),
            std::string::npos)
      << error();
  write_yaml("map.pgm", "mode: fancy\n");
  EXPECT_NE(error().find("mode"), std::string::npos) << error();
}

/// Each malformed image with a part of the message it must give, after the image's name.
struct BadImage {
  std::string content;
  std::string message;
};

TEST_F(SmallMap, RefusesMalformedImages) {
  const std::vector<BadImage> cases = {
      {"P5\n3 2\n255\nab", "map.pgm: is truncated or malformed: row 1 of 2 ends early"},
      {"P5\n3 2\n255\nabcde", "row 2 of 2 ends early"},
      {"P5\n3 2", "map.pgm: ends before its maxval"},
      {"P5\n3 x 255\n", "is malformed: expected its height, a whole number, and found 'x'"},
      {"P5\n3 2\n0\n", "its maxval is 0"},
      {"P5\n3 2\n70000\n", "its maxval is more than 65535"},
      {"P5\n1 1\n255abc", "no whitespace after its maxval"},
      {"P2\n2 1\n255\n1", "row 1 of 1 ends before its sample"},
      {"P2\n2 1\n255\n1 300", "row 1 of 1 is malformed: its sample is more than 255"},
      {"P2\n2 1\n255\n1 -3", "expected its sample, a whole number, and found '-'"},
      {std::string("P5\n2 1\n1000\n\x03\xe9\x00\x00", 16),
       "has a sample of 1001, above the maxval 1000"},
      {"P5\n0 5\n255\n", "has no pixels (0 x 5)"},
      {"P5\n100000 100000\n255\n",
       "claims 100000 x 100000 pixels, more than the limit of 16000000"},
      {"P5\n99999999999999999999 1\n255\n", "its width is more than 16000001"},
      {"P6\n1 1\n255\nabc", "is not a PGM image (it does not start with P5 or P2)"},
      {"hello", "is neither a PGM (P5 or P2) nor a PNG image"},
      {"\x89PNG\r\n\x1a\nnot really", "is a corrupt PNG"},
      {"\x89PNx", "is not a PNG image"},
  };
  write_yaml("map.pgm");
  for (const BadImage& bad : cases) {
    write("map.pgm", bad.content);
    const std::string message = error();
    EXPECT_NE(message.find(bad.message), std::string::npos) << bad.content << " gave: " << message;
    EXPECT_NE(message.find("map.pgm: "), std::string::npos) << message;
  }
}

TEST_F(SmallMap, RefusesATruncatedPng) {
  write_png("whole.png", PNG_FORMAT_GRAY, 3, {254, 0, 205});
  const std::string bytes = testing::read_file(dir_ / "whole.png");
  write("cut.png", bytes.substr(0, bytes.size() - 20));
  write_yaml("cut.png");
  EXPECT_NE(error().find("cut.png: is truncated or corrupt"), std::string::npos) << error();
}

TEST_F(SmallMap, RefusesAPngClaimingTooManyCells) {
  write_png("whole.png", PNG_FORMAT_GRAY, 3, {254, 0, 205});
  std::string bytes = testing::read_file(dir_ / "whole.png");
  // IHDR's width (bytes 16 to 19) and height (20 to 23) set to 100,000, its CRC (29 to 32) fixed.
  const std::string side("\x00\x01\x86\xa0", 4);
  bytes.replace(16, 4, side).replace(20, 4, side);
  const auto crc =
      static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17));
  for (int i = 0; i < 4; ++i) {
    bytes[static_cast<std::size_t>(29 + i)] = static_cast<char>(crc >> (24 - 8 * i) & 0xff);
  }
  write("huge.png", bytes);
  write_yaml("huge.png");
  EXPECT_NE(error().find("huge.png: claims 100000 x 100000 pixels, more than the limit"),
            std::string::npos)
      << error();
}

TEST_F(SmallMap, RefusesAMissingOrInvalidYamlFile) {
  EXPECT_NE(error().find("map.yaml: no such file"), std::string::npos) << error();
  write_yaml_lines("image: [unclosed\n");
  EXPECT_NE(error().find("not valid YAML"), std::string::npos) << error();
  write_yaml_lines("- a list\n");
  EXPECT_NE(error().find("expected a map_server mapping"), std::string::npos) << error();
}

}  // namespace
}  // namespace apfield
