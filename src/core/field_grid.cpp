#include "apfield/core/field_grid.h"

#include <cassert>
#include <cmath>

namespace apfield {
namespace {

void fill(FieldGrid& grid, const PotentialField& field) {
  grid.samples.clear();
  grid.samples.reserve(static_cast<std::size_t>(grid.columns) *
                       static_cast<std::size_t>(grid.rows));
  for (int j = 0; j < grid.rows; ++j) {
    for (int i = 0; i < grid.columns; ++i) grid.samples.push_back(sample(field, grid.point(i, j)));
  }
}

/// Points from 0 to `extent` in steps of `spacing`, the last one included when it lands on the
/// edge up to rounding.
int points_along(double extent, double spacing) {
  return static_cast<int>(std::floor(extent / spacing + 1e-9)) + 1;
}

}  // namespace

FieldGrid sample_field(const PotentialField& field, const Workspace& workspace, double spacing) {
  assert(spacing > 0.0);
  FieldGrid grid;
  grid.origin = {workspace.x_min, workspace.y_min};
  grid.spacing = spacing;
  grid.columns = points_along(workspace.x_max - workspace.x_min, spacing);
  grid.rows = points_along(workspace.y_max - workspace.y_min, spacing);
  fill(grid, field);
  return grid;
}

FieldGrid sample_field_cells(const PotentialField& field, const Workspace& workspace, int columns) {
  assert(columns > 0);
  FieldGrid grid;
  grid.spacing = (workspace.x_max - workspace.x_min) / columns;
  grid.columns = columns;
  grid.rows =
      static_cast<int>(std::ceil((workspace.y_max - workspace.y_min) / grid.spacing - 1e-9));
  grid.origin = {workspace.x_min + grid.spacing / 2, workspace.y_min + grid.spacing / 2};
  fill(grid, field);
  return grid;
}

}  // namespace apfield
