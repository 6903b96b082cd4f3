#pragma once

#include <array>

namespace apfield::detail {

/// matplotlib's viridis: perceptually uniform, readable in grey and by colour-blind readers.
extern const std::array<std::array<float, 3>, 256> kViridis;
/// matplotlib's coolwarm (Moreland's diverging map): blue - grey - red.
extern const std::array<std::array<float, 3>, 256> kCoolWarm;

}  // namespace apfield::detail
