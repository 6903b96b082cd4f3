#include "placement.h"

#include "apfield/core/number_format.h"

namespace apfield::detail {
namespace {

/// A point the file gives, as written.
std::string point_text(const Vec2& p) {
  return "(" + shortest(p.x()) + ", " + shortest(p.y()) + ")";
}

/// A point apfield computed, rounded for reading.
std::string computed_point_text(const Vec2& p) {
  return "(" + readable(p.x()) + ", " + readable(p.y()) + ")";
}

std::string obstacle_name(std::size_t index) { return "obstacles[" + std::to_string(index) + "]"; }

/// p is `distance` m from `what`'s surface (`inside` when within it), no more than the robot's
/// radius `radius`.
std::string too_near(const Vec2& p, const std::string& what, double distance, double radius,
                     bool inside) {
  if (inside) return point_text(p) + " is inside " + what;
  if (distance <= 0.0) return point_text(p) + " touches " + what;
  const std::string than = distance < radius ? "less than" : "no more than";
  return point_text(p) + " is " + readable(distance) + " m from " + what + ", " + than +
         " the robot's radius " + shortest(radius) + " m";
}

std::optional<std::string> disc_contact(const Environment& environment, const Vec2& p) {
  const double r = environment.robot_radius;
  for (std::size_t i = 0; i < environment.obstacles.size(); ++i) {
    const Disc& disc = environment.obstacles[i];
    if (!touches(grown(disc, r), p)) continue;
    const std::string what = obstacle_name(i) + " (centre " + point_text(disc.center) +
                             ", radius " + shortest(disc.radius) + ")";
    return too_near(p, what, clearance(disc, p), r, touches(disc, p));
  }
  return std::nullopt;
}

std::optional<std::string> polygon_contact(const Environment& environment, const Vec2& p) {
  const double r = environment.robot_radius;
  for (std::size_t i = 0; i < environment.polygons.size(); ++i) {
    const Polygon& polygon = environment.polygons[i];
    const double distance = clearance(polygon, p);
    if (distance > r) continue;
    const std::string what = obstacle_name(environment.obstacles.size() + i) + " (a polygon)";
    return too_near(p, what, distance, r, encloses(polygon, p));
  }
  return std::nullopt;
}

std::optional<std::string> map_contact(const ObstacleMap& map, double r, const Vec2& p) {
  if (const auto index = cell_of(map.grid, p)) {
    const std::string where = " cell of the map (column " + std::to_string(index->column) +
                              ", row " + std::to_string(index->row) + " from the bottom)";
    const Cell cell = cell_at(map.grid, *index);
    if (cell == Cell::occupied) return point_text(p) + " is in an occupied" + where;
    if (cell == Cell::unknown && map.unknown == UnknownCells::occupied) {
      return point_text(p) + " is in an unknown" + where +
             ", an obstacle unless the scenario says map: {unknown: free}";
    }
  } else if (map.unknown == UnknownCells::occupied) {
    // Beyond its edge a map says nothing, as its unknown cells do.
    const Workspace extent = grid_extent(map.grid);
    return point_text(p) + " is outside the map, whose cells cover [" + readable(extent.x_min) +
           ", " + readable(extent.x_max) + "] x [" + readable(extent.y_min) + ", " +
           readable(extent.y_max) +
           "]: unknown space, an obstacle unless the scenario says map: {unknown: free}";
  }
  const auto nearest = map.distances.nearest(p);
  if (!nearest || nearest->clearance > r) return std::nullopt;
  return too_near(p, "the map's obstacle cell at " + computed_point_text(nearest->point),
                  nearest->clearance, r, false);
}

}  // namespace

std::optional<std::string> placement_problem(const Environment& environment, const Vec2& p) {
  if (auto problem = disc_contact(environment, p)) return problem;
  if (auto problem = polygon_contact(environment, p)) return problem;
  if (environment.map) return map_contact(*environment.map, environment.robot_radius, p);
  return std::nullopt;
}

}  // namespace apfield::detail
