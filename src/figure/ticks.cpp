#include "apfield/figure/ticks.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace apfield {
namespace {

/// The next nice step below `step`: 1 -> 0.5, 2 -> 1, 5 -> 2 (times the same power of ten).
double finer_nice_step(double step) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double mantissa = std::round(step / magnitude);
  if (mantissa >= 5) return 2 * magnitude;
  if (mantissa >= 2) return magnitude;
  return magnitude / 2;
}

}  // namespace

double nice_step(double raw_step) {
  assert(raw_step > 0.0);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    // The small slack keeps 0.2 / 0.1 = 2.0000000000000004 from jumping to the next step.
    if (factor * magnitude >= raw_step * (1 - 1e-9)) return factor * magnitude;
  }
  return 10.0 * magnitude;
}

std::string format_tick(double value, int decimals) {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.*f", std::max(decimals, 0), std::abs(value));
  std::string text = buffer.data();
  const bool is_zero = text.find_first_not_of("0.") == std::string::npos;
  return value < 0 && !is_zero ? "\u2212" + text : text;
}

Ticks nice_ticks(double min, double max, int max_count) {
  assert(min < max && max_count >= 2);
  double step = nice_step((max - min) / (max_count - 1));
  auto count_in = [&](double s) {
    return static_cast<int>(std::floor(max / s + 1e-9) - std::ceil(min / s - 1e-9)) + 1;
  };
  while (count_in(step) > max_count) step = nice_step(step * 1.0001);
  // A narrow range may hold fewer than two multiples of the step: take the next finer nice step.
  while (count_in(step) < 2) step = finer_nice_step(step);
  Ticks ticks;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  const double first = std::ceil(min / step - 1e-9);
  const double last = std::floor(max / step + 1e-9);
  for (double k = first; k <= last; k += 1.0) {
    const double value = k * step;
    ticks.values.push_back(value);
    ticks.labels.push_back(format_tick(value, decimals));
  }
  return ticks;
}

}  // namespace apfield
