#include "apfield/figure/color.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "colormap_data.h"

namespace apfield {

std::string to_hex(const Color& color) {
  auto channel = [](double x) {
    return static_cast<int>(std::lround(std::clamp(x, 0.0, 1.0) * 255));
  };
  std::array<char, 8> text{};
  std::snprintf(text.data(), text.size(), "#%02x%02x%02x", channel(color.red), channel(color.green),
                channel(color.blue));
  return text.data();
}

Color color_at(ColorMap map, double t) {
  const auto& table = map == ColorMap::viridis ? detail::kViridis : detail::kCoolWarm;
  const double position = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 255.0;
  const auto low = static_cast<std::size_t>(std::floor(position));
  const std::size_t high = std::min<std::size_t>(low + 1, 255);
  const double f = position - static_cast<double>(low);
  auto mix = [&](std::size_t c) {
    return static_cast<double>(table[low][c]) * (1 - f) + static_cast<double>(table[high][c]) * f;
  };
  return {mix(0), mix(1), mix(2)};
}

}  // namespace apfield
