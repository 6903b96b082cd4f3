#pragma once

#include <memory>

#include "apfield/core/distance_transform.h"
#include "apfield/core/occupancy_grid.h"

namespace apfield {

/// An occupancy map as one obstacle of a scenario: the grid as read (for drawing, and for telling
/// unknown cells from occupied ones) and the distance map of its obstacle cells, built once.
struct ObstacleMap {
  OccupancyGrid grid;
  UnknownCells unknown = UnknownCells::occupied;  ///< whether unknown cells are obstacles
  DistanceMap distances;  ///< of occupied_mask(grid, unknown), placed as the grid is
};

/// Builds the map's distance map. Precondition: the grid's sides are at most
/// kMaxDistanceTransformSide and its resolution is > 0.
std::shared_ptr<const ObstacleMap> make_obstacle_map(OccupancyGrid grid, UnknownCells unknown);

}  // namespace apfield
