#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace apfield::detail {

/// An opaque colour as Cairo stores it in a pixel: 0x00RRGGBB (alpha ignored).
using Rgb = std::uint32_t;

/// How often each colour occurs in some images.
using ColorHistogram = std::unordered_map<Rgb, std::uint64_t>;

/// Counts the colours of an opaque Cairo ARGB32 image into `histogram`.
void count_colors(const unsigned char* pixels, int width, int height, int stride,
                  ColorHistogram& histogram);

/// At most `size` colours that stand for the histogram's: every colour itself when there are no
/// more than `size`, otherwise median cut (Heckbert), splitting at each step the box whose colours
/// lie farthest, in total, from its mean, across its widest channel at the weighted median, so
/// that rare but distinct colours (a red marker on a grey field) get their own entry. The same
/// histogram always gives the same palette.
std::vector<Rgb> median_cut_palette(const ColorHistogram& histogram, std::size_t size);

/// Maps colours to their nearest palette entry (by a perceptually weighted RGB distance), without
/// dithering. It remembers colours in a direct-mapped cache: a frame's colours repeat, and a
/// hash map's look-up cost a tenth of the GIF encoder's time.
class PaletteMapper {
 public:
  explicit PaletteMapper(std::vector<Rgb> palette);

  /// The index of the entry nearest `color` (alpha ignored).
  std::uint8_t index(Rgb color) {
    color &= 0xffffffu;
    Remembered& slot = cache_[(color * 2654435761u) >> (32 - kCacheBits)];
    if (slot.color != color) slot = {color, nearest(color)};
    return slot.index;
  }
  const std::vector<Rgb>& palette() const { return palette_; }

 private:
  static constexpr int kCacheBits = 16;

  struct Remembered {
    Rgb color = 0xffffffffu;  ///< no opaque colour: the slot is empty
    std::uint8_t index = 0;
  };

  std::uint8_t nearest(Rgb color) const;

  std::vector<Rgb> palette_;
  std::vector<Remembered> cache_;
};

}  // namespace apfield::detail
