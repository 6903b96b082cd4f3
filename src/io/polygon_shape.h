#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "apfield/core/vec2.h"

namespace apfield::detail {

/// The most vertices one polygon obstacle may have: its simplicity check compares every pair of
/// edges.
inline constexpr std::size_t kMaxPolygonVertices = 1'000;

/// What keeps `vertices` (finite, in either orientation, the last joined to the first) from being
/// a simple polygon: fewer than 3 of them, two consecutive ones
/// equal, two edges that cross or touch other than at the vertex they share ("edges 1 and 4 cross
/// at (3.2, 1.5)"; edge k runs from vertex k to the next), or all of them on one line (no area).
/// None when it is one. Precondition: at most kMaxPolygonVertices vertices.
std::optional<std::string> polygon_problem(std::span<const Vec2> vertices);

}  // namespace apfield::detail
