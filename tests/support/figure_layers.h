#pragma once

#include <variant>
#include <vector>

#include "apfield/figure/figure.h"

namespace apfield::testing {

/// The axes' layers of type T, in drawing order.
template <class T>
std::vector<const T*> layers_of(const Axes& axes) {
  std::vector<const T*> found;
  for (const Layer& layer : axes.layers) {
    if (const auto* typed = std::get_if<T>(&layer)) found.push_back(typed);
  }
  return found;
}

}  // namespace apfield::testing
