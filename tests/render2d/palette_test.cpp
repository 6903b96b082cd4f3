#include "palette.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace apfield::detail {
namespace {

std::int64_t distance(Rgb a, Rgb b) {
  std::int64_t d = 0;
  for (int shift : {16, 8, 0}) {
    const std::int64_t delta = static_cast<std::int64_t>((a >> shift) & 0xff) -
                               static_cast<std::int64_t>((b >> shift) & 0xff);
    d += delta * delta;
  }
  return d;
}

Rgb grey(std::uint32_t level) { return level << 16 | level << 8 | level; }

TEST(MedianCutPalette, KeepsEveryColourWhenThereAreFewEnough) {
  ColorHistogram histogram{{0xffffff, 100000}, {0x0a3d8c, 900}, {0xd62728, 12}};
  const std::vector<Rgb> palette = median_cut_palette(histogram, 255);
  EXPECT_EQ(palette, (std::vector<Rgb>{0x0a3d8c, 0xd62728, 0xffffff}));  // sorted, exact
}

TEST(MedianCutPalette, GivesARareDistinctColourItsOwnEntry) {
  // 256 greys of an anti-aliased field in large numbers, and a red marker of 30 pixels: more
  // colours than entries, so two greys must share one, and the red must not.
  ColorHistogram histogram;
  for (std::uint32_t level = 0; level < 256; ++level) histogram[grey(level)] = 5000;
  histogram[0xd62728] = 30;
  const std::vector<Rgb> palette = median_cut_palette(histogram, 255);
  ASSERT_EQ(palette.size(), 255u);
  EXPECT_NE(std::find(palette.begin(), palette.end(), Rgb{0xd62728}), palette.end());
  PaletteMapper mapper(palette);
  for (std::uint32_t level = 0; level < 256; ++level) {
    const Rgb chosen = palette[mapper.index(grey(level))];
    EXPECT_LE(distance(chosen, grey(level)), 3) << level;  // within one level
  }
}

TEST(MedianCutPalette, SpreadsFewEntriesEvenlyOverManyColours) {
  ColorHistogram histogram;
  for (std::uint32_t level = 0; level < 256; ++level) histogram[grey(level)] = 5000;
  const std::vector<Rgb> palette = median_cut_palette(histogram, 16);
  ASSERT_EQ(palette.size(), 16u);
  PaletteMapper mapper(palette);
  for (std::uint32_t level = 0; level < 256; ++level) {
    const Rgb chosen = palette[mapper.index(grey(level))];
    EXPECT_LE(distance(chosen, grey(level)), 3 * 9 * 9) << level;  // within 9 of 16 levels
  }
}

TEST(MedianCutPalette, DependsOnTheHistogramAloneNotItsOrder) {
  ColorHistogram forward;
  ColorHistogram backward;
  for (std::uint32_t k = 0; k < 5000; ++k) forward[k * 2654435761u & 0xffffff] = k % 17 + 1;
  for (std::uint32_t k = 5000; k-- > 0;) backward[k * 2654435761u & 0xffffff] = k % 17 + 1;
  EXPECT_EQ(median_cut_palette(forward, 255), median_cut_palette(backward, 255));
  EXPECT_EQ(median_cut_palette(forward, 255).size(), 255u);
}

TEST(PaletteMapper, MapsToTheNearestEntryWithoutDithering) {
  PaletteMapper mapper({0x000000, 0xffffff, 0x0000ff});
  EXPECT_EQ(mapper.index(0x101010), 0);
  EXPECT_EQ(mapper.index(0xf0f0f0), 1);
  EXPECT_EQ(mapper.index(0x2020e0), 2);
  EXPECT_EQ(mapper.index(0xff101010), 0);  // alpha is ignored
  EXPECT_EQ(mapper.index(0x101010), 0);    // and the same colour maps the same way again
}

/// The nearest entry by the mapper's weighted distance (2, 4, 3 for red, green, blue), the
/// first of equals.
std::uint8_t nearest_by_search(const std::vector<Rgb>& palette, Rgb color) {
  std::size_t best = 0;
  std::int64_t best_distance = -1;
  for (std::size_t i = 0; i < palette.size(); ++i) {
    std::int64_t d = 0;
    for (auto [shift, weight] : {std::pair{16, 2}, std::pair{8, 4}, std::pair{0, 3}}) {
      const std::int64_t delta = static_cast<std::int64_t>((color >> shift) & 0xff) -
                                 static_cast<std::int64_t>((palette[i] >> shift) & 0xff);
      d += weight * delta * delta;
    }
    if (best_distance < 0 || d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return static_cast<std::uint8_t>(best);
}

TEST(PaletteMapper, MapsColoursThatShareARememberedSlotEachToItsOwnEntry) {
  std::vector<Rgb> palette;
  for (std::uint32_t k = 0; k < 255; ++k) palette.push_back(k * 2654435761u & 0xffffff);
  PaletteMapper mapper(palette);
  // 20,000 colours in 65,536 slots share some thousands of them, twice over: slots are
  // overwritten, and no colour may be given another's entry.
  std::vector<Rgb> colors;
  for (std::uint32_t k = 0; k < 20000; ++k) colors.push_back(k * 40503u & 0xffffff);
  for (int pass = 0; pass < 2; ++pass) {
    for (Rgb color : colors) {
      ASSERT_EQ(mapper.index(color), nearest_by_search(palette, color)) << std::hex << color;
    }
  }
}

TEST(CountColors, CountsEveryPixelOfTheImageAndNoPadding) {
  // Two rows of three pixels, with one word of padding a row that must not be counted.
  const std::vector<std::uint32_t> pixels{0xff000001, 0xff000001, 0xff000002, 0xdeadbeef,
                                          0xff000002, 0xff000002, 0xff000002, 0xdeadbeef};
  ColorHistogram histogram;
  count_colors(reinterpret_cast<const unsigned char*>(pixels.data()), 3, 2, 16, histogram);
  EXPECT_EQ(histogram.size(), 2u);
  EXPECT_EQ(histogram[1], 2u);
  EXPECT_EQ(histogram[2], 4u);
}

}  // namespace
}  // namespace apfield::detail
