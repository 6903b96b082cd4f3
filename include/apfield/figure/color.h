#pragma once

#include <string>

namespace apfield {

/// An sRGB colour with straight (not premultiplied) alpha, each channel in [0, 1].
struct Color {
  double red = 0.0;
  double green = 0.0;
  double blue = 0.0;
  double alpha = 1.0;
  bool operator==(const Color&) const = default;
};

/// The colour written as "#rrggbb" (alpha left out), as HTML and SVG spell it.
std::string to_hex(const Color& color);

/// The perceptual colour maps apfield draws with.
enum class ColorMap {
  viridis,   ///< sequential: dark blue to yellow (matplotlib's)
  coolwarm,  ///< diverging: blue through grey to red (Moreland's)
};

/// The map's colour at t in [0, 1] (clamped), interpolated linearly between its 256 entries.
Color color_at(ColorMap map, double t);

}  // namespace apfield
