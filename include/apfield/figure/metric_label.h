#pragma once

#include <string_view>

#include "apfield/core/metric.h"

namespace apfield {

/// How a plot's axis names the metric, with its unit: "path length [m]".
std::string_view metric_axis_label(Metric metric);

}  // namespace apfield
