#pragma once

#include <optional>
#include <vector>

#include "apfield/core/potential.h"
#include "apfield/core/scenario.h"

namespace apfield {

/// U and grad U sampled on a regular grid of points (the lab's meshgrid).
struct FieldGrid {
  Vec2 origin = Vec2::Zero();  ///< the point (0, 0) of the grid, m
  double spacing = 0.2;        ///< distance between neighbouring points, m
  int columns = 0;
  int rows = 0;
  std::vector<std::optional<FieldSample>> samples;  ///< row-major from the bottom row; empty
                                                    ///< inside obstacles

  /// The grid point in column i, row j.
  Vec2 point(int i, int j) const { return origin + spacing * Vec2(i, j); }
  /// The sample at column i, row j.
  const std::optional<FieldSample>& at(int i, int j) const {
    return samples[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns) +
                   static_cast<std::size_t>(i)];
  }
};

/// Samples the field at every point from (x_min, y_min) in steps of `spacing` up to and including
/// the workspace's far edges (0:0.2:10 gives 51 points a side, as the lab's draw_field does).
/// Precondition: spacing > 0.
FieldGrid sample_field(const PotentialField& field, const Workspace& workspace, double spacing);

/// The same at the centres of square cells covering the workspace, `columns` across and as many
/// rows as cover its height (for heat maps: grid.spacing is the cell size).
FieldGrid sample_field_cells(const PotentialField& field, const Workspace& workspace, int columns);

}  // namespace apfield
