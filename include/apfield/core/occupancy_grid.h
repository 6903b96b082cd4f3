#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "apfield/core/vec2.h"
#include "apfield/core/workspace.h"

namespace apfield {

/// What a map says about one cell.
enum class Cell : std::uint8_t { free, occupied, unknown };

/// How cells a map leaves unknown are treated when the map becomes obstacles.
enum class UnknownCells : std::uint8_t { occupied, free };

/// A column and row of an OccupancyGrid; row 0 is the bottom row (lowest world y).
struct CellIndex {
  int column = 0;
  int row = 0;
};

/// A map of square cells, as ROS's map_server describes one. Rows are stored bottom first: row 0
/// holds the cells of lowest world y, next to `origin`, so that row and y grow together (an
/// image's row 0 is its top row, and becomes the grid's row height - 1).
struct OccupancyGrid {
  int width = 0;               ///< cells per row (columns, along x)
  int height = 0;              ///< rows (along y)
  double resolution = 1.0;     ///< side of a cell, m; > 0
  Vec2 origin = Vec2::Zero();  ///< world position of the bottom-left corner of cell (0, 0), m
  std::vector<Cell> cells;     ///< width * height cells, row by row from the bottom row up
};

/// The cell at `index`. Precondition: the index lies in the grid.
Cell cell_at(const OccupancyGrid& grid, CellIndex index);

/// World position of the centre of the cell at `index`, m.
Vec2 cell_centre(const OccupancyGrid& grid, CellIndex index);

/// The cell holding world point `point`, or nothing outside the grid. A point on an edge between
/// two cells belongs to the one above or to the right.
std::optional<CellIndex> cell_of(const OccupancyGrid& grid, const Vec2& point);

/// The rectangle the grid covers, m.
Workspace grid_extent(const OccupancyGrid& grid);

/// The grid as an obstacle mask in the same order as `cells` (bottom row first): 1 where a cell
/// is an obstacle (occupied, or unknown under UnknownCells::occupied), 0 elsewhere.
std::vector<std::uint8_t> occupied_mask(const OccupancyGrid& grid, UnknownCells unknown);

}  // namespace apfield
