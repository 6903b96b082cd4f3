#include "apfield/core/occupancy_grid.h"

#include <cassert>
#include <cmath>
#include <cstddef>

namespace apfield {
namespace {

std::size_t offset_of(const OccupancyGrid& grid, CellIndex index) {
  assert(index.column >= 0 && index.column < grid.width);
  assert(index.row >= 0 && index.row < grid.height);
  return static_cast<std::size_t>(index.row) * static_cast<std::size_t>(grid.width) +
         static_cast<std::size_t>(index.column);
}

}  // namespace

Cell cell_at(const OccupancyGrid& grid, CellIndex index) {
  return grid.cells[offset_of(grid, index)];
}

Vec2 cell_centre(const OccupancyGrid& grid, CellIndex index) {
  return grid.origin + grid.resolution * Vec2(index.column + 0.5, index.row + 0.5);
}

std::optional<CellIndex> cell_of(const OccupancyGrid& grid, const Vec2& point) {
  const Vec2 cells = (point - grid.origin) / grid.resolution;
  const double column = std::floor(cells.x());
  const double row = std::floor(cells.y());
  const bool inside = column >= 0.0 && column < grid.width && row >= 0.0 && row < grid.height;
  if (!inside) return std::nullopt;
  return CellIndex{static_cast<int>(column), static_cast<int>(row)};
}

Workspace grid_extent(const OccupancyGrid& grid) {
  return {.x_min = grid.origin.x(),
          .x_max = grid.origin.x() + grid.width * grid.resolution,
          .y_min = grid.origin.y(),
          .y_max = grid.origin.y() + grid.height * grid.resolution};
}

std::vector<std::uint8_t> occupied_mask(const OccupancyGrid& grid, UnknownCells unknown) {
  const bool unknown_is_obstacle = unknown == UnknownCells::occupied;
  std::vector<std::uint8_t> mask(grid.cells.size());
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    const bool obstacle =
        grid.cells[i] == Cell::occupied || (grid.cells[i] == Cell::unknown && unknown_is_obstacle);
    mask[i] = obstacle ? 1 : 0;
  }
  return mask;
}

}  // namespace apfield
