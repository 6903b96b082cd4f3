#pragma once

#include <vector>

#include "apfield/core/vec2.h"

namespace apfield {

/// Values on a regular grid of points, row-major from the bottom row; NaN marks no value.
struct ScalarGrid {
  Vec2 origin = Vec2::Zero();  ///< the point of column 0, row 0
  double spacing = 1.0;
  int columns = 0;
  int rows = 0;
  std::vector<double> values;
  double at(int i, int j) const {
    return values[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns) +
                  static_cast<std::size_t>(i)];
  }
};

/// The line segments where the grid's bilinear interpolant crosses `level` (marching squares);
/// cells with a NaN corner are skipped. Each segment is a two-point polyline.
std::vector<std::vector<Vec2>> contour_segments(const ScalarGrid& grid, double level);

}  // namespace apfield
