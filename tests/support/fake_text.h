#pragma once

#include <string>

#include "apfield/figure/figure_layout.h"

namespace apfield::testing {

/// A stand-in for the font: 0.55 em per character, ascent 0.75 em, descent 0.25 em.
inline TextSize fake_measure(const std::string& text, double size) {
  return {0.55 * size * static_cast<double>(text.size()), 0.75 * size, 0.25 * size};
}

}  // namespace apfield::testing
