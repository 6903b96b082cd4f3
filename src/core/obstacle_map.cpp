#include "apfield/core/obstacle_map.h"

#include <utility>

namespace apfield {

std::shared_ptr<const ObstacleMap> make_obstacle_map(OccupancyGrid grid, UnknownCells unknown) {
  const std::vector<std::uint8_t> mask = occupied_mask(grid, unknown);
  DistanceMap distances(grid.width, grid.height, mask, CellFrame{grid.origin, grid.resolution});
  return std::make_shared<const ObstacleMap>(
      ObstacleMap{std::move(grid), unknown, std::move(distances)});
}

}  // namespace apfield
