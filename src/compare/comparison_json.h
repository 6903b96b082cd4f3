#pragma once

#include <nlohmann/json.hpp>

#include "apfield/compare/image_compare.h"

namespace apfield::detail {

/// The tolerance as comparison_json and summary.json write it.
nlohmann::ordered_json tolerance_json(const CompareTolerance& tolerance);

/// Size, rms and pixel counts, as comparison_json and summary.json write them.
nlohmann::ordered_json measurements_json(const Comparison& comparison);

}  // namespace apfield::detail
