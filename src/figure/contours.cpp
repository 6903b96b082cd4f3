#include "apfield/figure/contours.h"

#include <array>
#include <cmath>

namespace apfield {
namespace {

/// Where on the edge from a (value va) to b (value vb) the level is crossed.
Vec2 crossing(const Vec2& a, const Vec2& b, double va, double vb, double level) {
  const double t = (level - va) / (vb - va);
  return a + t * (b - a);
}

}  // namespace

std::vector<std::vector<Vec2>> contour_segments(const ScalarGrid& grid, double level) {
  std::vector<std::vector<Vec2>> segments;
  for (int j = 0; j + 1 < grid.rows; ++j) {
    for (int i = 0; i + 1 < grid.columns; ++i) {
      // Corners counter-clockwise from the bottom left.
      const std::array<double, 4> v{grid.at(i, j), grid.at(i + 1, j), grid.at(i + 1, j + 1),
                                    grid.at(i, j + 1)};
      if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) &&
            std::isfinite(v[3]))) {
        continue;
      }
      const Vec2 base = grid.origin + grid.spacing * Vec2(i, j);
      const std::array<Vec2, 4> p{base, base + Vec2(grid.spacing, 0),
                                  base + Vec2(grid.spacing, grid.spacing),
                                  base + Vec2(0, grid.spacing)};
      std::vector<Vec2> hits;
      for (std::size_t edge = 0; edge < 4; ++edge) {
        const std::size_t next = (edge + 1) % 4;
        if ((v[edge] < level) != (v[next] < level)) {
          hits.push_back(crossing(p[edge], p[next], v[edge], v[next], level));
        }
      }
      if (hits.size() == 2) {
        segments.push_back(hits);
      } else if (hits.size() == 4) {
        // A saddle cell. When the centre lies on corner 0's side, corners 0 and 2 are joined
        // through it and the lines cut off corners 1 and 3; otherwise they cut off 0 and 2.
        const double centre = (v[0] + v[1] + v[2] + v[3]) / 4;
        const bool joined = (centre < level) == (v[0] < level);
        segments.push_back({hits[0], joined ? hits[1] : hits[3]});
        segments.push_back({hits[2], joined ? hits[3] : hits[1]});
      }
    }
  }
  return segments;
}

}  // namespace apfield
