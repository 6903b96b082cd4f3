#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "apfield/figure/color.h"

/// How colours look to readers with a colour vision deficiency, for the figure tests' ΔE checks.
namespace apfield::testing {

/// A linear-RGB transform of a colour vision deficiency.
using Matrix = std::array<std::array<double, 3>, 3>;

/// Machado, Oliveira and Fernandes (2009), severity 1, applied to linear RGB.
inline constexpr Matrix kDeuteranopia{{{0.367322, 0.860646, -0.227968},
                                       {0.280085, 0.672501, 0.047413},
                                       {-0.011820, 0.042940, 0.968881}}};
/// Machado, Oliveira and Fernandes (2009), severity 1.
inline constexpr Matrix kProtanopia{{{0.152286, 1.052583, -0.204868},
                                     {0.114503, 0.786281, 0.099216},
                                     {-0.003882, -0.048116, 1.051998}}};
/// A greyscale print: every channel the relative luminance (Rec. 709).
inline constexpr Matrix kGreyscale{
    {{0.2126, 0.7152, 0.0722}, {0.2126, 0.7152, 0.0722}, {0.2126, 0.7152, 0.0722}}};

/// An sRGB channel in linear light.
inline double to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

/// CIELAB (D65) of a linear RGB colour.
inline std::array<double, 3> lab(const std::array<double, 3>& rgb) {
  const double x = 0.4124564 * rgb[0] + 0.3575761 * rgb[1] + 0.1804375 * rgb[2];
  const double y = 0.2126729 * rgb[0] + 0.7151522 * rgb[1] + 0.0721750 * rgb[2];
  const double z = 0.0193339 * rgb[0] + 0.1191920 * rgb[1] + 0.9503041 * rgb[2];
  auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(x / 0.95047), fy = f(y), fz = f(z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

/// The colour as a reader with `deficiency` sees it, in CIELAB.
inline std::array<double, 3> seen(const Color& color, const Matrix& deficiency) {
  const std::array<double, 3> linear{to_linear(color.red), to_linear(color.green),
                                     to_linear(color.blue)};
  std::array<double, 3> simulated{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) simulated[i] += deficiency[i][j] * linear[j];
    simulated[i] = std::clamp(simulated[i], 0.0, 1.0);
  }
  return lab(simulated);
}

/// The CIE76 ΔE between two colours as a reader with `deficiency` sees them.
inline double difference(const Color& a, const Color& b, const Matrix& deficiency) {
  const auto p = seen(a, deficiency);
  const auto q = seen(b, deficiency);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

/// The least CIE76 ΔE between any two of the colours as a reader with `deficiency` sees them.
inline double least_difference(const std::vector<Color>& colors, const Matrix& deficiency) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < colors.size(); ++a) {
    for (std::size_t b = a + 1; b < colors.size(); ++b) {
      least = std::min(least, difference(colors[a], colors[b], deficiency));
    }
  }
  return least;
}

}  // namespace apfield::testing
