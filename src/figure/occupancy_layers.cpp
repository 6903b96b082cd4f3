#include "occupancy_layers.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfield/core/number_format.h"
#include "apfield/figure/contours.h"
#include "apfield/figure/ticks.h"

namespace apfield::detail {
namespace {

constexpr std::uint8_t kOccupiedCategory = 0;
constexpr std::uint8_t kUnknownCategory = 1;

std::uint8_t category_of(Cell cell) {
  switch (cell) {
    case Cell::free:
      return kNoCategory;
    case Cell::occupied:
      return kOccupiedCategory;
    case Cell::unknown:
      return kUnknownCategory;
  }
  return kNoCategory;  // not reached: the switch names every cell
}

std::string unknown_label(UnknownCells unknown) {
  switch (unknown) {
    case UnknownCells::occupied:
      return "unknown (as occupied)";
    case UnknownCells::free:
      return "unknown (as free)";
  }
  return "unknown";  // not reached: the switch names every reading
}

/// Where contour lines of values from `low` to `high` go: multiples of a round step, about four
/// of them, and 0 when the values cross it.
std::vector<double> contour_levels(double low, double high) {
  std::vector<double> levels;
  if (low < 0 && high > 0) levels.push_back(0.0);
  if (!(high > 0)) return levels;
  const double step = nice_step(high / 4.5);
  for (int k = 1; k * step < high; ++k) {
    if (k * step > low) levels.push_back(k * step);
  }
  return levels;
}

}  // namespace

CategoryMap occupancy_layer(const ObstacleMap& map) {
  const OccupancyGrid& grid = map.grid;
  const double half = grid.resolution / 2;
  CategoryMap layer{.origin = grid.origin + Vec2(half, half),
                    .spacing = grid.resolution,
                    .columns = grid.width,
                    .rows = grid.height,
                    .categories = {{palette::kMapOccupied, "occupied"},
                                   {palette::kMapUnknown, unknown_label(map.unknown)}}};
  layer.cells.reserve(grid.cells.size());
  for (const Cell cell : grid.cells) layer.cells.push_back(category_of(cell));
  return layer;
}

bool in_free_cell(const Environment& environment, const Vec2& p) {
  if (!environment.map) return true;
  const OccupancyGrid& grid = environment.map->grid;
  const std::optional<CellIndex> cell = cell_of(grid, p);
  return cell && cell_at(grid, *cell) == Cell::free;
}

Heatmap clearance_heatmap(const Environment& environment, const Workspace& workspace, int columns) {
  Heatmap heatmap;
  if (environment.map) {
    const OccupancyGrid& grid = environment.map->grid;
    heatmap.spacing = grid.resolution;
    heatmap.origin = grid.origin + Vec2(grid.resolution / 2, grid.resolution / 2);
    heatmap.columns = grid.width;
    heatmap.rows = grid.height;
  } else {
    heatmap.spacing = (workspace.x_max - workspace.x_min) / columns;
    heatmap.origin = {workspace.x_min + heatmap.spacing / 2, workspace.y_min + heatmap.spacing / 2};
    heatmap.columns = columns;
    heatmap.rows =
        static_cast<int>(std::ceil((workspace.y_max - workspace.y_min) / heatmap.spacing - 1e-9));
  }
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  heatmap.values.reserve(static_cast<std::size_t>(heatmap.columns) *
                         static_cast<std::size_t>(heatmap.rows));
  for (int j = 0; j < heatmap.rows; ++j) {
    for (int i = 0; i < heatmap.columns; ++i) {
      const Vec2 p = heatmap.origin + heatmap.spacing * Vec2(i, j);
      const double clearance = least_clearance(environment, p);
      // The centre's own distance: at most 0 inside a disc, a polygon or an obstacle cell.
      const bool inside = clearance + environment.robot_radius <= 0;
      heatmap.values.push_back(inside ? std::numeric_limits<double>::quiet_NaN() : clearance);
      if (!inside && std::isfinite(clearance)) {
        low = std::min(low, clearance);
        high = std::max(high, clearance);
      }
    }
  }
  if (!(high >= low)) low = high = 0.0;
  heatmap.scale = {ColorMap::viridis, low, high > low ? high : low + 1.0, "clearance [m]"};
  return heatmap;
}

Lines clearance_contours(const Heatmap& clearance, const Stroke& stroke) {
  const ScalarGrid grid{clearance.origin, clearance.spacing, clearance.columns, clearance.rows,
                        clearance.values};
  Lines contours{.stroke = stroke};
  std::string levels;
  for (const double level : contour_levels(clearance.scale.min, clearance.scale.max)) {
    for (auto& segment : contour_segments(grid, level)) contours.polylines.push_back(segment);
    levels += (levels.empty() ? "" : ", ") + readable(level);
  }
  if (!levels.empty()) contours.label = "clearance " + levels + " m";
  return contours;
}

}  // namespace apfield::detail
