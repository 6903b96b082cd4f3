#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "apfield/core/vec2.h"

namespace apfield::testing {

/// An 8-bit RGB pixel.
using Rgb = std::array<int, 3>;

/// A decoded PNG: 8-bit RGB rows from the top.
struct Pixels {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;

  /// The pixel covering page point `p` of a figure drawn at 72 dpi (1 px = 1 pt).
  Rgb at(const Vec2& p) const {
    const auto x = static_cast<std::size_t>(std::floor(p.x()));
    const auto y = static_cast<std::size_t>(std::floor(p.y()));
    const std::size_t k = 3 * (y * static_cast<std::size_t>(width) + x);
    if (k + 2 >= rgb.size()) return {-1, -1, -1};  // off the image: matches no colour
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

/// The PNG's pixels, or no pixels (a failed expectation) when libpng cannot read it.
Pixels decode_png(const std::string& bytes);

/// A PNG's pHYs chunk as libpng reads it.
struct PixelDensity {
  unsigned long x = 0;  ///< pixels per unit along x
  unsigned long y = 0;
  bool per_metre = false;  ///< the unit is the metre (else unknown: an aspect ratio only)
};

/// The PNG's pHYs chunk, or nothing when it has none or libpng cannot read it.
std::optional<PixelDensity> pixel_density(const std::string& bytes);

}  // namespace apfield::testing
