#include "apfield/core/swept_collision.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

namespace apfield {
namespace {

/// The distance from p to the segment from a to b, its nearest point taken as
/// nearest_boundary_point() takes it on an edge; a segment of one point is that point.
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 along = b - a;
  const double length_squared = along.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((p - a).dot(along) / length_squared, 0.0, 1.0) : 0.0;
  return (p - (a + t * along)).norm();
}

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

/// True when c and d lie strictly on opposite sides of the line through a and b.
bool strictly_apart(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double side_c = cross(b - a, c - a);
  const double side_d = cross(b - a, d - a);
  const bool c_left = side_c > 0.0;
  const bool d_left = side_d > 0.0;
  const bool c_right = side_c < 0.0;
  const bool d_right = side_d < 0.0;
  return (c_left && d_right) || (c_right && d_left);
}

/// The axis-aligned square from `low` to `high`.
struct Square {
  Vec2 low;
  Vec2 high;
};

bool contains(const Square& square, const Vec2& p) {
  return p.x() >= square.low.x() && p.x() <= square.high.x() && p.y() >= square.low.y() &&
         p.y() <= square.high.y();
}

/// True when the segment from a to b comes within `reach` of the square (inside included).
bool segment_touches(const Square& square, const Vec2& a, const Vec2& b, double reach) {
  if (contains(square, a) || contains(square, b)) return true;
  const Vec2 corners[4] = {square.low,
                           {square.high.x(), square.low.y()},
                           square.high,
                           {square.low.x(), square.high.y()}};
  for (int k = 0; k < 4; ++k) {
    if (segment_distance(a, b, corners[k], corners[(k + 1) % 4]) <= reach) return true;
  }
  return false;
}

/// The part of the segment from a to b inside the box, by Liang and Barsky's clipping; empty
/// when it misses the box.
std::optional<std::pair<Vec2, Vec2>> clipped(const Vec2& a, const Vec2& b, const Square& box) {
  const Vec2 along = b - a;
  double enter = 0.0;
  double leave = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double low = box.low[axis];
    const double high = box.high[axis];
    if (along[axis] == 0.0) {
      if (a[axis] < low || a[axis] > high) return std::nullopt;
      continue;
    }
    const double at_low = (low - a[axis]) / along[axis];
    const double at_high = (high - a[axis]) / along[axis];
    enter = std::max(enter, std::min(at_low, at_high));
    leave = std::min(leave, std::max(at_low, at_high));
    if (enter > leave) return std::nullopt;
  }
  return std::pair<Vec2, Vec2>{a + enter * along, a + leave * along};
}

/// The grid's rectangle grown by `margin` on every side.
Square grown_extent(const OccupancyGrid& grid, double margin) {
  const Workspace extent = grid_extent(grid);
  return {{extent.x_min - margin, extent.y_min - margin},
          {extent.x_max + margin, extent.y_max + margin}};
}

/// The distance from p to the grid's rectangle, 0 inside it.
double distance_outside(const OccupancyGrid& grid, const Vec2& p) {
  const Square extent = grown_extent(grid, 0.0);
  const double dx = std::max({extent.low.x() - p.x(), 0.0, p.x() - extent.high.x()});
  const double dy = std::max({extent.low.y() - p.y(), 0.0, p.y() - extent.high.y()});
  return std::sqrt(dx * dx + dy * dy);
}

bool is_obstacle(const ObstacleMap& map, std::size_t cell) {
  const Cell value = map.grid.cells[cell];
  const bool unknown_is_obstacle = map.unknown == UnknownCells::occupied;
  return value == Cell::occupied || (value == Cell::unknown && unknown_is_obstacle);
}

/// The columns (or rows) from `low` to `high` (m, along one axis) may reach, widened by one cell
/// against rounding and clamped to the grid's `cells`.
std::pair<int, int> cell_span(double low, double high, double origin, double resolution,
                              int cells) {
  const double first = std::floor((low - origin) / resolution) - 1.0;
  const double last = std::floor((high - origin) / resolution) + 1.0;
  return {static_cast<int>(std::max(first, 0.0)),
          static_cast<int>(std::min(last, static_cast<double>(cells - 1)))};
}

/// True when the piece from a to b comes within `reach` of an obstacle cell's square: every cell
/// whose square may lie that near is tested exactly.
bool piece_touches_cells(const ObstacleMap& map, const Vec2& a, const Vec2& b, double reach) {
  const OccupancyGrid& grid = map.grid;
  const double r = grid.resolution;
  const auto [column_first, column_last] =
      cell_span(std::min(a.x(), b.x()) - reach, std::max(a.x(), b.x()) + reach, grid.origin.x(), r,
                grid.width);
  const auto [row_first, row_last] =
      cell_span(std::min(a.y(), b.y()) - reach, std::max(a.y(), b.y()) + reach, grid.origin.y(), r,
                grid.height);
  for (int row = row_first; row <= row_last; ++row) {
    for (int column = column_first; column <= column_last; ++column) {
      const std::size_t cell =
          static_cast<std::size_t>(row) * static_cast<std::size_t>(grid.width) +
          static_cast<std::size_t>(column);
      if (!is_obstacle(map, cell)) continue;
      // The square as DistanceMap places it.
      const auto x = static_cast<double>(column);
      const auto y = static_cast<double>(row);
      const Square square{grid.origin + Vec2(x * r, y * r),
                          grid.origin + Vec2((x + 1) * r, (y + 1) * r)};
      if (segment_touches(square, a, b, reach)) return true;
    }
  }
  return false;
}

/// The most by which DistanceMap::clearance(p) can exceed p's true distance to the obstacle
/// cells (distance_transform.h), with a margin for the rounding of the march's points.
double overestimate(const OccupancyGrid& grid, const Vec2& p) {
  const double inside = (3.0 * std::numbers::sqrt2 - 1.0) / 2.0 * grid.resolution;
  const double rounding = 1e-9 * (grid.resolution + p.lpNorm<Eigen::Infinity>());
  return inside + 2.0 * distance_outside(grid, p) + rounding;
}

}  // namespace

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (strictly_apart(a, b, c, d) && strictly_apart(c, d, a, b)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

bool segment_touches(const Polygon& polygon, const Vec2& a, const Vec2& b, double robot_radius) {
  if (encloses(polygon, a) || encloses(polygon, b)) return true;
  const std::vector<Vec2>& v = polygon.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (segment_distance(a, b, v[i], v[(i + 1) % v.size()]) <= robot_radius) return true;
  }
  return false;
}

bool segment_touches(const ObstacleMap& map, const Vec2& a, const Vec2& b, double robot_radius) {
  const OccupancyGrid& grid = map.grid;
  const double resolution = grid.resolution;
  // Only the part within the radius of the grid's rectangle can come near a cell; a resolution
  // more keeps the clipping's rounding from cutting any of that part off.
  const auto part = clipped(a, b, grown_extent(grid, robot_radius + resolution));
  if (!part) return false;
  const Vec2 from = part->first;  // not a structured binding: Clang 14 cannot capture those
  const Vec2 along = part->second - from;
  const double length = along.norm();
  const auto at = [&](double t) { return length > 0.0 ? Vec2(from + along * (t / length)) : from; };
  double t = 0.0;  // how far along the part the march is, m
  for (;;) {
    const Vec2 x = at(t);
    const double free_run =
        map.distances.clearance(x) - robot_radius - overestimate(grid, x);  // infinite: no cells
    if (free_run > length - t) return false;
    if (free_run >= resolution) {
      t += free_run;
      continue;
    }
    const double piece_end = std::min(t + resolution, length);
    if (piece_touches_cells(map, x, at(piece_end), robot_radius)) return true;
    if (piece_end >= length) return false;
    t = piece_end;
  }
}

}  // namespace apfield
