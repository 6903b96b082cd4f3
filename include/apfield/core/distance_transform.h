#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "apfield/core/vec2.h"

namespace apfield {

/// The index of no cell: the nearest occupied cell of a grid that has none.
inline constexpr std::int32_t kNoOccupiedCell = -1;
/// The squared distance of a cell of a grid without occupied cells: none is reachable.
inline constexpr std::int32_t kNoSquaredDistance = std::numeric_limits<std::int32_t>::max();
/// The longest side distance_transform() takes, cells: the largest squared distance,
/// 2 * 32767², and the largest index, 32767², both fit an int32.
inline constexpr int kMaxDistanceTransformSide = 32767;

/// The exact Euclidean distance transform of a grid of cells, row-major, row 0 first: for every
/// cell, the squared distance in cells between its centre and the nearest occupied cell's centre,
/// and which occupied cell that is (its index, row * width + column).
///
/// Ties: of the occupied cells equally near a cell, the one with the least column, and of those
/// the one with the least row. Occupied cells have distance 0 and are their own nearest. A grid
/// without occupied cells has kNoSquaredDistance and kNoOccupiedCell everywhere.
struct CellDistances {
  int width = 0;                               ///< columns
  int height = 0;                              ///< rows
  std::vector<std::int32_t> squared_distance;  ///< per cell, cells²
  std::vector<std::int32_t> nearest;           ///< per cell, index of the nearest occupied cell
};

/// Computes the distance transform of `occupied` (width * height cells, row-major, row 0 first;
/// a non-zero value is an occupied cell) with Felzenszwalb and Huttenlocher's two passes, in
/// integers, so exactly: distances along each column, then the lower envelope of parabolas along
/// each row (Meijster's integer form of the envelope's breakpoints).
/// Preconditions: 0 <= width, height <= kMaxDistanceTransformSide; occupied.size() is
/// width * height.
CellDistances distance_transform(int width, int height, std::span<const std::uint8_t> occupied);

/// Where a grid of square cells lies in the plane: cell (column i, row j) is the square
/// [x0 + i r, x0 + (i + 1) r] × [y0 + j r, y0 + (j + 1) r], with (x0, y0) the origin and r the
/// resolution; row 0 is the bottom one, as in ROS's nav_msgs/OccupancyGrid.
struct CellFrame {
  Vec2 origin = Vec2::Zero();  ///< the outer corner of cell (0, 0), the lowest x and y, m
  double resolution = 1.0;     ///< the side of a cell, m, > 0
};

/// The nearest occupied point of a map, as DistanceMap::nearest() finds it for a point p.
struct NearestOccupied {
  std::int32_t cell = kNoOccupiedCell;  ///< the occupied cell (row * width + column)
  Vec2 point = Vec2::Zero();            ///< the point of that cell's square nearest p, m
  Vec2 offset = Vec2::Zero();  ///< p - point, m: the rim vector of a disc; zero in the cell
  double clearance = 0.0;      ///< |offset|, m
};

/// The distance from points of the plane to the occupied cells of a map, built once per map.
///
/// For a point p it takes the cell p lies in (the nearest cell of the grid for a point outside
/// it; a point on an edge between cells lies in the one above or to the right) and its eight
/// neighbours, their nearest occupied cells by the distance transform, and of those the one whose
/// square is nearest p (on a tie the least index), with the exact vector from the nearest point of
/// that square to p. The square, not its centre: the clearance is then 0 on the obstacle's
/// surface and grows continuously from it, as a disc's distance from its rim does, so the
/// repulsive shapes apply to `offset` as they do to a disc's rim vector. Its gradient is the exact
/// gradient of the distance to that square, offset / clearance; away from the medial axis, where
/// the square chosen does not change under a small move, that is the gradient of clearance()
/// itself.
///
/// The clearance is never less than the true distance to the union of the occupied squares, and
/// equal to it whenever the chosen square is a nearest one: on random maps for all but about 4 in
/// 100,000 points inside the grid, which were at most 0.18 cells farther. It never exceeds the
/// true distance by (3√2 - 1) / 2 ≈ 1.62 cells or more inside the grid (p is within √2/2 of its
/// cell's centre, whose own nearest occupied cell is a candidate, and a square lies between the
/// discs of radii 1/2 and √2/2 round its centre).
class DistanceMap {
 public:
  /// A map without occupied cells.
  DistanceMap() = default;
  /// Builds the map of `occupied` (as distance_transform() takes it) placed by `frame`.
  /// Preconditions: those of distance_transform(); frame.resolution > 0.
  DistanceMap(int width, int height, std::span<const std::uint8_t> occupied,
              const CellFrame& frame);

  /// The nearest occupied point seen from p (m); none when the map has no occupied cell. A
  /// non-finite p gives a non-finite offset.
  std::optional<NearestOccupied> nearest(const Vec2& p) const;

  /// The distance from p (m) to nearest()'s point, m; infinite without occupied cells.
  double clearance(const Vec2& p) const;

  /// The unit vector from nearest()'s point towards p, the direction in which the clearance
  /// grows; none without occupied cells or where the clearance is 0 (p in an occupied cell).
  std::optional<Vec2> away(const Vec2& p) const;

  /// Columns of the grid (0 for a map built without a grid).
  int width() const { return width_; }
  /// Rows of the grid.
  int height() const { return height_; }
  /// Where the grid lies in the plane.
  const CellFrame& frame() const { return frame_; }
  /// Per cell (row-major, row 0 first), the occupied cell nearest its centre, from which
  /// nearest() takes its candidates: for code that looks many points up at once and must find
  /// what nearest() finds. All kNoOccupiedCell (or empty) without occupied cells.
  std::span<const std::int32_t> nearest_cells() const { return nearest_; }

 private:
  struct GridCell {
    int column = 0;
    int row = 0;
  };
  /// The cell p lies in, the nearest cell for p outside the grid.
  GridCell cell_of(const Vec2& p) const;
  /// The nearest point of occupied cell `cell`'s square to p.
  NearestOccupied from_square(std::int32_t cell, const Vec2& p) const;

  int width_ = 0;
  int height_ = 0;
  CellFrame frame_;
  std::vector<std::int32_t> nearest_;  ///< per cell, its nearest occupied cell
};

}  // namespace apfield
