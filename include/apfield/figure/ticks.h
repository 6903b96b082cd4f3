#pragma once

#include <string>
#include <vector>

namespace apfield {

/// Tick positions on an axis and their labels.
struct Ticks {
  std::vector<double> values;
  std::vector<std::string> labels;
};

/// "Nice" ticks for [min, max]: a step of 1, 2 or 5 times a power of ten, chosen so that at most
/// `max_count` ticks fall inside the range, except that there are always at least two (a narrow
/// range may then get three), labels printed with just enough decimals to tell them apart.
/// Precondition: min < max, max_count >= 2.
Ticks nice_ticks(double min, double max, int max_count);

/// The smallest step of 1, 2 or 5 times a power of ten that is >= raw_step (> 0).
double nice_step(double raw_step);

/// `value` with `decimals` digits after the point; negatives use the typographic minus sign,
/// and -0 prints as 0.
std::string format_tick(double value, int decimals);

}  // namespace apfield
