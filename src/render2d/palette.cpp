#include "palette.h"

#include <algorithm>
#include <array>
#include <cassert>

namespace apfield::detail {
namespace {

int channel(Rgb color, std::size_t c) { return static_cast<int>((color >> (16 - 8 * c)) & 0xff); }

/// Weights of red, green and blue in colour distances: the eye tells greens apart best.
constexpr std::array<std::int64_t, 3> kWeights{2, 4, 3};

struct Entry {
  Rgb color;
  std::uint64_t count;
};

/// A run of entries [first, last) of the working array: one box of colour space.
struct Box {
  std::size_t first = 0;
  std::size_t last = 0;
  double error = 0.0;      ///< weighted squared distance of its colours from their mean
  std::size_t widest = 0;  ///< the channel with the largest weighted variance
};

Box measure(const std::vector<Entry>& entries, std::size_t first, std::size_t last) {
  Box box{first, last};
  std::array<double, 3> sum{};
  std::array<double, 3> square{};
  double total = 0;
  for (std::size_t i = first; i < last; ++i) {
    const auto weight = static_cast<double>(entries[i].count);
    total += weight;
    for (std::size_t c = 0; c < 3; ++c) {
      const double value = channel(entries[i].color, c);
      sum[c] += weight * value;
      square[c] += weight * value * value;
    }
  }
  double widest = -1;
  for (std::size_t c = 0; c < 3; ++c) {
    const double variance =
        static_cast<double>(kWeights[c]) * (square[c] - sum[c] * sum[c] / total);
    box.error += variance;
    if (variance > widest) {
      widest = variance;
      box.widest = c;
    }
  }
  // A box of one colour cannot be split, however many pixels it has.
  if (last - first < 2) box.error = 0;
  return box;
}

Rgb mean_color(const std::vector<Entry>& entries, const Box& box) {
  std::array<double, 3> sum{};
  double total = 0;
  for (std::size_t i = box.first; i < box.last; ++i) {
    const auto weight = static_cast<double>(entries[i].count);
    total += weight;
    for (std::size_t c = 0; c < 3; ++c) sum[c] += weight * channel(entries[i].color, c);
  }
  Rgb color = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto value = static_cast<Rgb>(std::clamp(static_cast<int>(sum[c] / total + 0.5), 0, 255));
    color |= value << (16 - 8 * c);
  }
  return color;
}

std::int64_t distance(Rgb a, Rgb b) {
  std::int64_t d = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const std::int64_t delta = channel(a, c) - channel(b, c);
    d += kWeights[c] * delta * delta;
  }
  return d;
}

}  // namespace

void count_colors(const unsigned char* pixels, int width, int height, int stride,
                  ColorHistogram& histogram) {
  for (int y = 0; y < height; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(pixels + static_cast<std::ptrdiff_t>(y) * stride);
    // A run of one colour is counted with one look-up: a frame's field and margins are long runs.
    int x = 0;
    while (x < width) {
      const Rgb color = row[x] & 0xffffffu;
      int end = x + 1;
      while (end < width && (row[end] & 0xffffffu) == color) ++end;
      histogram[color] += static_cast<std::uint64_t>(end - x);
      x = end;
    }
  }
}

std::vector<Rgb> median_cut_palette(const ColorHistogram& histogram, std::size_t size) {
  assert(size > 0);
  std::vector<Entry> entries;
  entries.reserve(histogram.size());
  for (const auto& [color, count] : histogram) entries.push_back({color, count});
  // The hash map's order is not the same everywhere: sort, so that the palette is.
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.color < b.color; });
  if (entries.size() <= size) {
    std::vector<Rgb> palette;
    for (const Entry& entry : entries) palette.push_back(entry.color);
    return palette;
  }
  std::vector<Box> boxes{measure(entries, 0, entries.size())};
  while (boxes.size() < size) {
    const auto worst = std::max_element(
        boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.error < b.error; });
    if (worst->error <= 0) break;
    const Box box = *worst;
    const auto begin = entries.begin() + static_cast<std::ptrdiff_t>(box.first);
    const auto end = entries.begin() + static_cast<std::ptrdiff_t>(box.last);
    std::sort(begin, end, [c = box.widest](const Entry& a, const Entry& b) {
      const int ca = channel(a.color, c);
      const int cb = channel(b.color, c);
      return ca != cb ? ca < cb : a.color < b.color;
    });
    std::uint64_t total = 0;
    for (auto it = begin; it != end; ++it) total += it->count;
    std::uint64_t below = 0;
    std::size_t split = box.first + 1;
    for (std::size_t i = box.first; i + 1 < box.last; ++i) {
      below += entries[i].count;
      split = i + 1;
      if (2 * below >= total) break;
    }
    *worst = measure(entries, box.first, split);
    boxes.push_back(measure(entries, split, box.last));
  }
  std::vector<Rgb> palette;
  for (const Box& box : boxes) palette.push_back(mean_color(entries, box));
  return palette;
}

PaletteMapper::PaletteMapper(std::vector<Rgb> palette)
    : palette_(std::move(palette)), cache_(std::size_t{1} << kCacheBits) {
  assert(!palette_.empty() && palette_.size() <= 256);
}

std::uint8_t PaletteMapper::nearest(Rgb color) const {
  std::size_t best = 0;
  std::int64_t best_distance = distance(color, palette_[0]);
  for (std::size_t i = 1; i < palette_.size() && best_distance > 0; ++i) {
    const std::int64_t d = distance(color, palette_[i]);
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return static_cast<std::uint8_t>(best);
}

}  // namespace apfield::detail
