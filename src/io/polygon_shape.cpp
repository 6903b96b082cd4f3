#include "polygon_shape.h"

#include <algorithm>
#include <cassert>

#include "apfield/core/number_format.h"

namespace apfield::detail {
namespace {

struct Segment {
  Vec2 from;
  Vec2 to;
};

/// Twice the signed area of the triangle a, b, c: > 0 when c is left of the line from a to b.
double orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// p lies in the bounding box of the segment (so, when collinear with it, on the segment).
bool within_box(const Segment& s, const Vec2& p) {
  return std::min(s.from.x(), s.to.x()) <= p.x() && p.x() <= std::max(s.from.x(), s.to.x()) &&
         std::min(s.from.y(), s.to.y()) <= p.y() && p.y() <= std::max(s.from.y(), s.to.y());
}

/// A point the two segments share, if they share any.
std::optional<Vec2> common_point(const Segment& s, const Segment& t) {
  const double o1 = orientation(s.from, s.to, t.from);
  const double o2 = orientation(s.from, s.to, t.to);
  const double o3 = orientation(t.from, t.to, s.from);
  const double o4 = orientation(t.from, t.to, s.to);
  const bool t_straddles_s = (o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0);
  const bool s_straddles_t = (o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0);
  if (t_straddles_s && s_straddles_t) return s.from + (o3 / (o3 - o4)) * (s.to - s.from);
  // They touch, if at all, at an end of one lying on the other.
  if (o1 == 0.0 && within_box(s, t.from)) return t.from;
  if (o2 == 0.0 && within_box(s, t.to)) return t.to;
  if (o3 == 0.0 && within_box(t, s.from)) return s.from;
  if (o4 == 0.0 && within_box(t, s.to)) return s.to;
  return std::nullopt;
}

std::string point_text(const Vec2& p) {
  return "(" + readable(p.x()) + ", " + readable(p.y()) + ")";
}

std::string crossing(std::size_t i, std::size_t j, const Vec2& at) {
  return "edges " + std::to_string(i) + " and " + std::to_string(j) + " cross at " +
         point_text(at) + "; a polygon's edges may meet only at the vertex two neighbours share";
}

/// Adjacent edges share a vertex; they overlap beyond it only when the second turns straight back
/// along the first.
bool folds_back(const Segment& first, const Segment& second) {
  const Vec2 a = first.to - first.from;
  const Vec2 b = second.to - second.from;
  return orientation(first.from, first.to, second.to) == 0.0 && a.dot(b) < 0.0;
}

std::optional<std::string> crossing_problem(std::span<const Vec2> vertices) {
  const std::size_t n = vertices.size();
  const auto edge = [&](std::size_t k) { return Segment{vertices[k], vertices[(k + 1) % n]}; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    if (folds_back(edge(i), edge(next))) {
      return "edges " + std::to_string(std::min(i, next)) + " and " +
             std::to_string(std::max(i, next)) + " fold back along each other at vertex " +
             std::to_string(next) + " " + point_text(vertices[next]);
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // they share vertex 0
      if (const auto at = common_point(edge(i), edge(j))) return crossing(i, j, *at);
    }
  }
  return std::nullopt;
}

/// Every vertex on the line through the first two (which differ): the polygon has no area.
bool collinear(std::span<const Vec2> vertices) {
  return std::all_of(vertices.begin() + 2, vertices.end(), [&](const Vec2& v) {
    return orientation(vertices[0], vertices[1], v) == 0.0;
  });
}

}  // namespace

std::optional<std::string> polygon_problem(std::span<const Vec2> vertices) {
  const std::size_t n = vertices.size();
  if (n < 3) return "has " + std::to_string(n) + " vertices; a polygon needs at least 3";
  assert(n <= kMaxPolygonVertices);
  for (std::size_t k = 0; k < n; ++k) {
    if (vertices[k] == vertices[(k + 1) % n]) {
      return "vertices " + std::to_string(k) + " and " + std::to_string((k + 1) % n) +
             " are the same point " + point_text(vertices[k]) + "; remove one";
    }
  }
  if (collinear(vertices)) return "has no area: its vertices lie on one line";
  return crossing_problem(vertices);
}

}  // namespace apfield::detail
