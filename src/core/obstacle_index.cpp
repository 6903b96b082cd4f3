#include "apfield/core/obstacle_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfield/core/potential.h"

namespace apfield {
namespace {

/// Grids larger than this many cells a side buy nothing but memory.
constexpr double kMostCellsASide = 2048.0;

/// The distance from the disc's centre to the box, 0 inside it: a lower bound of its distance to
/// any point of the box, rounded as the clearance is.
double distance_to_box(const Disc& disc, const Box& box) {
  const double dx = std::max({box.x_min - disc.center.x(), 0.0, disc.center.x() - box.x_max});
  const double dy = std::max({box.y_min - disc.center.y(), 0.0, disc.center.y() - box.y_max});
  return std::sqrt(dx * dx + dy * dy);
}

/// The largest coordinate of the box in magnitude, m.
double magnitude(const Box& box) {
  return std::max(
      {std::abs(box.x_min), std::abs(box.y_min), std::abs(box.x_max), std::abs(box.y_max)});
}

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
}

template <typename Visit>
void ObstacleIndex::for_each_candidate(const Box& box, double reach, Visit visit) const {
  if (discs_.empty()) return;
  const double grown = reach + slack_ + 1e-9 * magnitude(box);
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
      if (distance_to_box(discs_[d], box) - discs_[d].radius <= grown) visit(d);
    }
  }
}

double ObstacleIndex::cells_near(const Box& box, double reach) const {
  const double grown = reach + slack_ + 1e-9 * magnitude(box);
  const double columns =
      std::min((box.x_max - box.x_min + 2.0 * grown) / cell_ + 2.0, static_cast<double>(columns_));
  const double rows =
      std::min((box.y_max - box.y_min + 2.0 * grown) / cell_ + 2.0, static_cast<double>(rows_));
  return columns * rows;
}

void ObstacleIndex::near(const Box& box, double reach, std::vector<std::uint32_t>& out) const {
  out.clear();
  for_each_candidate(box, reach, [&out](std::uint32_t d) { out.push_back(d); });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void ObstacleIndex::near(const Vec2& p, double reach, std::vector<std::uint32_t>& out) const {
  near(Box{.x_min = p.x(), .y_min = p.y(), .x_max = p.x(), .y_max = p.y()}, reach, out);
}

bool ObstacleIndex::touches_any(const Vec2& p) const {
  bool touched = false;
  for_each_candidate(Box{.x_min = p.x(), .y_min = p.y(), .x_max = p.x(), .y_max = p.y()}, 0.0,
                     [&](std::uint32_t d) { touched = touched || touches(discs_[d], p); });
  return touched;
}

bool touches_any(const ObstacleIndex& index, std::span<const Disc> obstacles, const Vec2& p) {
  return index.touches_any(p) || touches_any(obstacles.subspan(index.size()), p);
}

}  // namespace apfield
