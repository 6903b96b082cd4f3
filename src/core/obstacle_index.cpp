#include "apfield/core/obstacle_index.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "apfield/core/potential.h"

namespace apfield {
namespace {

/// Grids larger than this many cells a side buy nothing but memory.
constexpr double kMostCellsASide = 2048.0;

/// Whether the disc's rim may be within `grown` of some point of the box: its centre's squared
/// distance to the box (0 inside it) against the square of grown + radius, without the square root
/// a clearance takes. The slack in `grown` exceeds the rounding of either form, so a disc whose
/// clearance from the box is at most the reach asked for always passes.
inline bool within_grown_reach(const Disc& disc, const Box& box, double grown) {
  const double dx =
      std::max(std::max(box.x_min - disc.center.x(), 0.0), disc.center.x() - box.x_max);
  const double dy =
      std::max(std::max(box.y_min - disc.center.y(), 0.0), disc.center.y() - box.y_max);
  const double bound = grown + disc.radius;
  return dx * dx + dy * dy <= bound * bound;
}

/// The largest coordinate of the box in magnitude, m.
double magnitude(const Box& box) {
  return std::max(
      {std::abs(box.x_min), std::abs(box.y_min), std::abs(box.x_max), std::abs(box.y_max)});
}

/// Two doubles in one vector register (SSE2, NEON; GCC's and Clang's vector extension): each
/// operation is the IEEE one lane by lane, so the results are those of scalar code.
using Pair = double __attribute__((vector_size(2 * sizeof(double))));

Pair load_pair(const double* from) {
  Pair pair;
  std::memcpy(&pair, from, sizeof pair);
  return pair;
}

/// Per lane, the least squared distance from (cx, cy) to a point of the box, rounded as the one to
/// a point is: rounding is monotonic and fl(a - b) = -fl(b - a), so it is never more than the
/// computed squared distance to any point in the box.
Pair least_squared_to_boxes(Pair x_min, Pair x_max, Pair y_min, Pair y_max, Pair cx, Pair cy) {
  const Pair zero{0.0, 0.0};
  const Pair left = x_min - cx;
  const Pair right = cx - x_max;
  const Pair below = y_min - cy;
  const Pair above = cy - y_max;
  const Pair wider = left > right ? left : right;
  const Pair taller = below > above ? below : above;
  const Pair dx = wider > zero ? wider : zero;
  const Pair dy = taller > zero ? taller : zero;
  return dx * dx + dy * dy;
}

/// Per lane, the squared distances computed as dx * dx + dy * dy, dx = x - cx, dy = y - cy.
Pair squared_distances(Pair x, Pair y, Pair cx, Pair cy) {
  const Pair dx = x - cx;
  const Pair dy = y - cy;
  return dx * dx + dy * dy;
}

/// Finite points in blocks of consecutive ones, each block with its bounding box: a path's
/// neighbours in time are its neighbours in space, so the boxes are tight. It finds the least
/// squared distance from a centre exactly, skipping only the blocks where no point can be nearer.
/// It starts from the block that held the last centre's least: centres taken in spatial order
/// mostly find theirs there, and the bound it gives skips nearly every other block.
class PointBlocks {
 public:
  // Inlined where it is used, so that the blocks' fields stay in registers through the search.
  [[gnu::always_inline]] explicit PointBlocks(std::span<const Vec2> points) {
    for (const Vec2& p : points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;  // its square is NaN or inf
      x_.push_back(p.x());
      y_.push_back(p.y());
    }
    if (x_.empty()) return;
    // About the square root of the count per block, so that the boxes and the blocks looked into
    // cost about the same.
    const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(x_.size())));
    block_size_ = std::max(kLeastBlockSize, (side + kStride - 1) / kStride * kStride);
    // Repeating the last point fills the last block without changing any least.
    x_.resize((x_.size() + block_size_ - 1) / block_size_ * block_size_, x_.back());
    y_.resize(x_.size(), y_.back());
    blocks_ = x_.size() / block_size_;
    for (std::size_t b = 0; b < blocks_; ++b) {
      const auto first = static_cast<std::ptrdiff_t>(b * block_size_);
      const auto last = first + static_cast<std::ptrdiff_t>(block_size_);
      const auto [x_low, x_high] = std::minmax_element(x_.begin() + first, x_.begin() + last);
      const auto [y_low, y_high] = std::minmax_element(y_.begin() + first, y_.begin() + last);
      x_min_.push_back(*x_low);
      x_max_.push_back(*x_high);
      y_min_.push_back(*y_low);
      y_max_.push_back(*y_high);
    }
    // A last box at infinity fills the last pair of boxes: no centre is ever near it.
    const double infinity = std::numeric_limits<double>::infinity();
    for (std::vector<double>* side_of_box : {&x_min_, &x_max_, &y_min_, &y_max_}) {
      side_of_box->resize(blocks_ + blocks_ % 2, infinity);
    }
    bounds_.assign(x_min_.size(), 0.0);
  }

  double least_squared_distance(const Vec2& centre) {
    if (x_.empty()) return std::numeric_limits<double>::infinity();
    const Pair cx{centre.x(), centre.x()};
    const Pair cy{centre.y(), centre.y()};
    for (std::size_t b = 0; b < bounds_.size(); b += 2) {
      const Pair bound =
          least_squared_to_boxes(load_pair(&x_min_[b]), load_pair(&x_max_[b]),
                                 load_pair(&y_min_[b]), load_pair(&y_max_[b]), cx, cy);
      std::memcpy(&bounds_[b], &bound, sizeof bound);
    }
    double least = least_in_block(seed_, cx, cy);
    for (std::size_t b = 0; b < blocks_; ++b) {
      if (!(bounds_[b] < least)) continue;
      const double here = least_in_block(b, cx, cy);
      if (here < least) {
        least = here;
        seed_ = b;
      }
    }
    return least;
  }

  /// How many blocks the finite points fill: none without one.
  std::size_t blocks() const { return blocks_; }

  /// The bounding box of block b's points.
  Box box(std::size_t b) const {
    return {.x_min = x_min_[b], .y_min = y_min_[b], .x_max = x_max_[b], .y_max = y_max_[b]};
  }

  /// The first finite point; precondition: blocks() > 0.
  Vec2 first() const { return {x_.front(), y_.front()}; }

 private:
  /// Points taken at a time: two pairs, so that two chains of minima run side by side.
  static constexpr std::size_t kStride = 4;
  static constexpr std::size_t kLeastBlockSize = 16;

  /// The least squared distance from the centre to the points of block b: a least does not depend
  /// on the order it is taken in.
  double least_in_block(std::size_t b, Pair cx, Pair cy) const {
    const double infinity = std::numeric_limits<double>::infinity();
    Pair first{infinity, infinity};
    Pair second = first;
    const double* x = x_.data() + b * block_size_;
    const double* y = y_.data() + b * block_size_;
    for (std::size_t k = 0; k < block_size_; k += kStride) {
      const Pair near = squared_distances(load_pair(x + k), load_pair(y + k), cx, cy);
      const Pair far = squared_distances(load_pair(x + k + 2), load_pair(y + k + 2), cx, cy);
      first = near < first ? near : first;
      second = far < second ? far : second;
    }
    const Pair least = first < second ? first : second;
    return least[0] < least[1] ? least[0] : least[1];
  }

  std::size_t block_size_ = kLeastBlockSize;
  std::size_t blocks_ = 0;
  std::vector<double> x_, y_;  ///< the points, the last repeated to fill the last block
  /// per block, its box; an even count, the last perhaps at infinity
  std::vector<double> x_min_, x_max_, y_min_, y_max_;
  std::vector<double> bounds_;  ///< per block, scratch: the least squared distance to its box
  std::size_t seed_ = 0;        ///< the block that held the last least
};

}  // namespace

ObstacleIndex::ObstacleIndex(std::span<const Disc> discs) : discs_(discs.begin(), discs.end()) {
  if (discs_.empty()) return;
  Box bounds{.x_min = std::numeric_limits<double>::infinity(),
             .y_min = std::numeric_limits<double>::infinity(),
             .x_max = -std::numeric_limits<double>::infinity(),
             .y_max = -std::numeric_limits<double>::infinity()};
  for (const Disc& disc : discs_) {
    bounds.x_min = std::min(bounds.x_min, disc.center.x() - disc.radius);
    bounds.y_min = std::min(bounds.y_min, disc.center.y() - disc.radius);
    bounds.x_max = std::max(bounds.x_max, disc.center.x() + disc.radius);
    bounds.y_max = std::max(bounds.y_max, disc.center.y() + disc.radius);
  }
  const double width = bounds.x_max - bounds.x_min;
  const double height = bounds.y_max - bounds.y_min;
  // About one disc per cell: a query near a point then looks at a handful of discs.
  cell_ = std::max(std::sqrt(width * height / static_cast<double>(discs_.size())),
                   std::max(width, height) / kMostCellsASide);
  if (!(cell_ > 0.0)) cell_ = 1.0;
  x0_ = bounds.x_min;
  y0_ = bounds.y_min;
  columns_ = static_cast<int>(width / cell_) + 1;
  rows_ = static_cast<int>(height / cell_) + 1;
  // A clearance is a square root and a subtraction of coordinates of this size: its rounding is a
  // few units in the last place of them, far below a nanometre per metre.
  slack_ = 1e-9 * (1.0 + magnitude(bounds));

  const auto cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  std::vector<std::uint32_t> counts(cells + 1, 0);
  auto each_cell = [&](const Disc& disc, auto act) {
    const int c0 = static_cast<int>((disc.center.x() - disc.radius - x0_) / cell_);
    const int c1 =
        std::min(columns_ - 1, static_cast<int>((disc.center.x() + disc.radius - x0_) / cell_));
    const int r0 = static_cast<int>((disc.center.y() - disc.radius - y0_) / cell_);
    const int r1 =
        std::min(rows_ - 1, static_cast<int>((disc.center.y() + disc.radius - y0_) / cell_));
    for (int row = std::max(0, r0); row <= r1; ++row) {
      for (int column = std::max(0, c0); column <= c1; ++column) {
        act(static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
            static_cast<std::size_t>(column));
      }
    }
  };
  for (const Disc& disc : discs_) each_cell(disc, [&](std::size_t cell) { ++counts[cell + 1]; });
  for (std::size_t cell = 0; cell < cells; ++cell) counts[cell + 1] += counts[cell];
  cell_start_ = counts;
  cell_discs_.resize(counts[cells]);
  for (std::size_t d = 0; d < discs_.size(); ++d) {
    each_cell(discs_[d], [&](std::size_t cell) {
      cell_discs_[counts[cell]++] = static_cast<std::uint32_t>(d);
    });
  }
  order_by_cell();
}

void ObstacleIndex::order_by_cell() {
  // Row by row, every other row backwards: each disc then lies in the cell of the one before it
  // or in a neighbouring cell. A disc is listed in every cell it overlaps and taken in the one
  // that holds its centre.
  auto cell_of = [&](double coordinate, double origin, int cells) {
    return std::clamp(static_cast<int>((coordinate - origin) / cell_), 0, cells - 1);
  };
  spatial_order_.reserve(discs_.size());
  for (int row = 0; row < rows_; ++row) {
    for (int step = 0; step < columns_; ++step) {
      const int column = row % 2 == 0 ? step : columns_ - 1 - step;
      const std::size_t cell = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                               static_cast<std::size_t>(column);
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const Vec2& centre = discs_[cell_discs_[k]].center;
        if (cell_of(centre.x(), x0_, columns_) == column &&
            cell_of(centre.y(), y0_, rows_) == row) {
          spatial_order_.push_back(cell_discs_[k]);
        }
      }
    }
  }
  assert(spatial_order_.size() == discs_.size());
}

template <typename Visit>
void ObstacleIndex::for_each_candidate(const Box& box, double reach, Visit visit) const {
  if (discs_.empty()) return;
  const double grown = grown_reach(box, reach);
  const double x_min = (box.x_min - grown - x0_) / cell_;
  const double x_max = (box.x_max + grown - x0_) / cell_;
  const double y_min = (box.y_min - grown - y0_) / cell_;
  const double y_max = (box.y_max + grown - y0_) / cell_;
  // Comparisons written so that a NaN box finds nothing and an infinite reach every cell.
  if (!(x_max >= 0.0 && y_max >= 0.0 && x_min < columns_ && y_min < rows_)) return;
  const int c0 = x_min > 0.0 ? static_cast<int>(x_min) : 0;
  const int r0 = y_min > 0.0 ? static_cast<int>(y_min) : 0;
  const int c1 = x_max < columns_ - 1 ? static_cast<int>(x_max) : columns_ - 1;
  const int r1 = y_max < rows_ - 1 ? static_cast<int>(y_max) : rows_ - 1;
  for (int row = r0; row <= r1; ++row) {
    const std::size_t first = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_);
    for (std::uint32_t k = cell_start_[first + static_cast<std::size_t>(c0)];
         k < cell_start_[first + static_cast<std::size_t>(c1) + 1]; ++k) {
      const std::uint32_t d = cell_discs_[k];
      if (within_grown_reach(discs_[d], box, grown)) visit(d);
    }
  }
}

double ObstacleIndex::cells_near(const Box& box, double reach) const {
  const double grown = grown_reach(box, reach);
  const double columns =
      std::min((box.x_max - box.x_min + 2.0 * grown) / cell_ + 2.0, static_cast<double>(columns_));
  const double rows =
      std::min((box.y_max - box.y_min + 2.0 * grown) / cell_ + 2.0, static_cast<double>(rows_));
  return columns * rows;
}

void ObstacleIndex::append_near(const Box& box, double reach,
                                std::vector<std::uint32_t>& out) const {
  for_each_candidate(box, reach, [&out](std::uint32_t d) { out.push_back(d); });
}

void ObstacleIndex::near(const Box& box, double reach, std::vector<std::uint32_t>& out) const {
  out.clear();
  append_near(box, reach, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void ObstacleIndex::near(const Vec2& p, double reach, std::vector<std::uint32_t>& out) const {
  near(Box{.x_min = p.x(), .y_min = p.y(), .x_max = p.x(), .y_max = p.y()}, reach, out);
}

double ObstacleIndex::grown_reach(const Box& box, double reach) const {
  return reach + slack_ + 1e-9 * magnitude(box);
}

ObstacleIndex::CellLists ObstacleIndex::cell_lists(double reach) const {
  CellLists lists{.reach = reach, .start = {0}, .discs = {}};
  std::vector<std::uint32_t> near_cell;
  for (int row = 0; row < rows_; ++row) {
    for (int column = 0; column < columns_; ++column) {
      const Box cell{.x_min = x0_ + column * cell_,
                     .y_min = y0_ + row * cell_,
                     .x_max = x0_ + (column + 1) * cell_,
                     .y_max = y0_ + (row + 1) * cell_};
      // The slack once more: a point that rounding puts in this cell may lie a unit in the last
      // place outside its box.
      near(cell, reach + slack_, near_cell);
      lists.discs.insert(lists.discs.end(), near_cell.begin(), near_cell.end());
      lists.start.push_back(static_cast<std::uint32_t>(lists.discs.size()));
    }
  }
  return lists;
}

void ObstacleIndex::near(const CellLists& lists, const Vec2& p, double reach,
                         std::vector<std::uint32_t>& out) const {
  const double column = (p.x() - x0_) / cell_;
  const double row = (p.y() - y0_) / cell_;
  const bool in_grid = column >= 0.0 && column < columns_ && row >= 0.0 && row < rows_;
  if (!(reach <= lists.reach) || !in_grid || discs_.empty()) {
    near(p, reach, out);
    return;
  }
  const Box point{.x_min = p.x(), .y_min = p.y(), .x_max = p.x(), .y_max = p.y()};
  // for_each_candidate()'s test on one cell's list, which holds every disc it could pass.
  const double grown = grown_reach(point, reach);
  const std::size_t cell = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                           static_cast<std::size_t>(column);
  out.clear();
  for (std::uint32_t k = lists.start[cell]; k < lists.start[cell + 1]; ++k) {
    const std::uint32_t d = lists.discs[k];
    if (within_grown_reach(discs_[d], point, grown)) out.push_back(d);
  }
}

bool ObstacleIndex::touches_any(const Vec2& p) const {
  bool touched = false;
  for_each_candidate(Box{.x_min = p.x(), .y_min = p.y(), .x_max = p.x(), .y_max = p.y()}, 0.0,
                     [&](std::uint32_t d) { touched = touched || touches(discs_[d], p); });
  return touched;
}

double ObstacleIndex::least_clearance(const Vec2& p) const {
  if (discs_.empty()) return std::numeric_limits<double>::infinity();
  const Box point{.x_min = p.x(), .y_min = p.y(), .x_max = p.x(), .y_max = p.y()};
  // Every disc left out of a reach is farther than it, so the least within a reach it does not
  // exceed is the least of all; the reach doubles until it holds one, or covers every disc.
  for (double reach = cell_;; reach *= 2.0) {
    double least = std::numeric_limits<double>::infinity();
    for_each_candidate(point, reach,
                       [&](std::uint32_t d) { least = std::min(least, clearance(discs_[d], p)); });
    if (least <= reach || !(reach < std::numeric_limits<double>::max())) return least;
  }
}

std::vector<double> ObstacleIndex::least_squared_distances(std::span<const Vec2> points) const {
  PointBlocks blocks(points);
  std::vector<double> least(discs_.size());
  for (const std::uint32_t d : spatial_order_) {
    least[d] = blocks.least_squared_distance(discs_[d].center);
  }
  return least;
}

double ObstacleIndex::least_clearance(std::span<const Vec2> points) const {
  PointBlocks blocks(points);
  if (blocks.blocks() == 0 || discs_.empty()) return std::numeric_limits<double>::infinity();
  // The least is at most the first point's, and a disc farther than that from every block's box
  // is farther from all of its points: only the discs within that reach of a box can hold it. A
  // point inside a disc has a negative clearance; a reach of 0 still holds that disc.
  const double reach = std::max(0.0, least_clearance(blocks.first()));
  std::vector<std::uint32_t> candidates;
  for (std::size_t b = 0; b < blocks.blocks(); ++b) {
    for_each_candidate(blocks.box(b), reach,
                       [&candidates](std::uint32_t d) { candidates.push_back(d); });
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  double least = std::numeric_limits<double>::infinity();
  for (const std::uint32_t d : candidates) {
    const double squared = blocks.least_squared_distance(discs_[d].center);
    least = std::min(least, std::sqrt(squared) - discs_[d].radius);
  }
  return least;
}

bool touches_any(const ObstacleIndex& index, std::span<const Disc> obstacles, const Vec2& p) {
  return index.touches_any(p) || touches_any(obstacles.subspan(index.size()), p);
}

}  // namespace apfield
