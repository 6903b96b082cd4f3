#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "apfield/core/obstacle.h"
#include "apfield/core/vec2.h"

namespace apfield {

/// A box of the plane, m: the points (x, y) with x_min <= x <= x_max and y_min <= y <= y_max.
struct Box {
  double x_min = 0.0;
  double y_min = 0.0;
  double x_max = 0.0;
  double y_max = 0.0;
};

/// Discs bucketed on a uniform grid of about one disc per cell, built once per scenario, so that
/// the terms of finite range and the collision checks look only at the discs within reach instead
/// of at every one. It answers with disc indices in ascending order, so that a sum over its answer
/// adds the same terms in the same order as a sum over every disc that skips the others.
class ObstacleIndex {
 public:
  /// An index of no discs.
  ObstacleIndex() = default;
  /// Buckets `discs`; the index keeps its own copy of them.
  explicit ObstacleIndex(std::span<const Disc> discs);

  /// How many discs the index holds: indices 0 to size() - 1 of the span it was built from.
  std::size_t size() const { return discs_.size(); }

  /// The discs it holds, in the order of the span it was built from.
  std::span<const Disc> discs() const { return discs_; }

  /// Replaces `out` with the indices, ascending, of the discs whose rim may be within `reach` of
  /// some point of `box` (reach >= 0, m; infinite for every disc). It never leaves out a disc whose
  /// clearance() from a point of the box is at most `reach`, rounding included; it may hold a few
  /// more, a little farther.
  void near(const Box& box, double reach, std::vector<std::uint32_t>& out) const;

  /// The same for the box that is the point p.
  void near(const Vec2& p, double reach, std::vector<std::uint32_t>& out) const;

  /// Appends to `out` the discs near(box, reach) holds, in no particular order and some possibly
  /// more than once: for a caller that joins the answers for many boxes and orders them once.
  void append_near(const Box& box, double reach, std::vector<std::uint32_t>& out) const;

  /// How many cells near(box, reach) looks at: what it costs.
  double cells_near(const Box& box, double reach) const;

  /// How many cells the index has.
  std::size_t cells() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

  /// Every cell's near() for its whole box: the discs any point of the cell may have within the
  /// reach, ascending, once each.
  struct CellLists {
    double reach = -1.0;               ///< the reach they were made for; -1 for none
    std::vector<std::uint32_t> start;  ///< per cell, where its discs begin in `discs`; then the end
    std::vector<std::uint32_t> discs;  ///< cell by cell
  };

  /// The cell lists for `reach` (>= 0): 4 ms for the 10,100 cells of 10,000 discs, the time of
  /// about 50,000 look-ups of a point.
  CellLists cell_lists(double reach) const;

  /// The same as near(p, reach, out), from one cell's list of `lists` where p lies in a cell and
  /// reach <= lists.reach: the same discs, ascending, once each.
  void near(const CellLists& lists, const Vec2& p, double reach,
            std::vector<std::uint32_t>& out) const;

  /// True when p is inside or on the rim of one of the discs, as touches() says.
  bool touches_any(const Vec2& p) const;

  /// The least clearance() from p to any of the discs, m: the same bits as the least over every
  /// disc; infinite without discs or for a non-finite p.
  double least_clearance(const Vec2& p) const;

  /// Per disc, in the order of the span the index was built from: the least over `points` of the
  /// squared distance from the point to the disc's centre, computed as dx * dx + dy * dy with
  /// dx = p.x - centre.x and dy = p.y - centre.y: to the bit the least a loop over every point
  /// finds when it starts from infinity and skips NaN squares.
  std::vector<double> least_squared_distances(std::span<const Vec2> points) const;

  /// The least clearance() from any of the finite `points` to any of the discs, m: the same bits
  /// as the least over the discs of the square root of least_squared_distances() less the radius;
  /// infinite without discs or finite points. It looks only at the discs near the points.
  double least_clearance(std::span<const Vec2> points) const;

 private:
  /// `reach` grown by the slack that covers the rounding of a clearance from a point of `box`:
  /// what a disc's rim is tested against.
  double grown_reach(const Box& box, double reach) const;

  /// Calls visit(d) for every disc d that may be within `reach` of `box`, in no particular order
  /// and possibly more than once.
  template <typename Visit>
  void for_each_candidate(const Box& box, double reach, Visit visit) const;

  /// Orders the discs by cell, row by row, every other row backwards, so that discs taken one
  /// after another lie near each other and the last one's nearest point is a good first bound.
  void order_by_cell();

  std::vector<Disc> discs_;
  double x0_ = 0.0, y0_ = 0.0;  ///< the grid's corner, m
  double cell_ = 1.0;           ///< the side of a cell, m
  int columns_ = 0, rows_ = 0;
  double slack_ = 0.0;  ///< added to every reach, m: more than the rounding of a clearance
  std::vector<std::uint32_t> cell_start_;  ///< per cell, where its discs begin in cell_discs_
  std::vector<std::uint32_t> cell_discs_;  ///< the discs overlapping each cell, cell by cell
  /// every disc once, by the cell of its centre, each near the one before it
  std::vector<std::uint32_t> spatial_order_;
};

/// True when p is inside or on the rim of any of `obstacles`, the first index.size() of which
/// `index` holds; the same answer as touches_any(obstacles, p).
bool touches_any(const ObstacleIndex& index, std::span<const Disc> obstacles, const Vec2& p);

}  // namespace apfield
