#pragma once

#include "apfield/core/obstacle_map.h"
#include "apfield/core/potential.h"
#include "apfield/core/workspace.h"
#include "apfield/figure/figure.h"

namespace apfield::detail {

// The layers a figure draws from a scenario's map and from the clearance of its obstacles,
// for the workspace maps of figure_parts.h.

/// The map's cells at its resolution: occupied cells dark, unknown ones light grey, free ones
/// transparent (the axes' white, or a heat map under them), with a legend entry for occupied and
/// for unknown cells when the map has some. Unknown cells are named with how the map counts them.
CategoryMap occupancy_layer(const ObstacleMap& map);

/// True when p lies in a free cell of the environment's map, or there is no map. A point outside
/// the grid is not in a free cell: nothing is known there.
bool in_free_cell(const Environment& environment, const Vec2& p);

/// The clearance least_clearance(environment, p) at the centres of the map's cells, or without a
/// map of `columns` square cells across the workspace (as sample_field_cells lays them out); NaN
/// where the robot's centre lies in an obstacle. Its scale runs from the least value to the
/// greatest, viridis, labelled "clearance [m]".
Heatmap clearance_heatmap(const Environment& environment, const Workspace& workspace, int columns);

/// A few contour lines of the clearance at round levels (and at 0, where the robot's rim touches,
/// when the heat map reaches below it), labelled in the legend with their levels.
Lines clearance_contours(const Heatmap& clearance, const Stroke& stroke);

}  // namespace apfield::detail
