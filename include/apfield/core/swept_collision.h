#pragma once

#include "apfield/core/obstacle.h"
#include "apfield/core/obstacle_map.h"
#include "apfield/core/vec2.h"

namespace apfield {

// Whether a robot of radius r whose centre moves along the segment from a to b overlaps or
// touches an obstacle at some point of the move: what the swept collision check asks of the
// polygons and the map (discs are checked through the obstacle index, obstacle_index.h).

/// The least distance between the segments from a to b and from c to d, m: 0 where they meet.
/// Either may be a single point (its ends equal).
double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// True when the segment from a to b comes within `robot_radius` (m, >= 0) of an edge of the
/// polygon, or an end of it lies inside: exactly the segments along which touches_any() would
/// find a point touching it (to the rounding of the distances).
bool segment_touches(const Polygon& polygon, const Vec2& a, const Vec2& b, double robot_radius);

/// True when the segment from a to b comes within `robot_radius` (m, >= 0) of an obstacle cell's
/// square: the true distance to the union of the squares, which DistanceMap::clearance() never
/// underestimates, so a segment this accepts ends at a point that does not touch the map either.
///
/// It marches along the segment from a: at a point x whose clearance is c, no point within
/// c - r - delta of x is within r of an obstacle cell, delta = (3√2 - 1)/2 resolutions + twice
/// the distance from x to the grid's rectangle (the most by which the clearance exceeds the true
/// distance, DistanceMap; the true distance changes by at most the distance moved), so the march
/// skips that far. Where that is less than a resolution it tests the next piece of the segment,
/// a resolution long, against every obstacle cell within r of it, exactly: it never steps over a
/// cell, however thin the wall and however long the step.
bool segment_touches(const ObstacleMap& map, const Vec2& a, const Vec2& b, double robot_radius);

}  // namespace apfield
