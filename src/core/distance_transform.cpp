#include "apfield/core/distance_transform.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "platform.h"

namespace apfield {
namespace {

/// The distance, in rows, of a column without occupied cells: larger than any real one.
constexpr std::int32_t kNoRowDistance = std::numeric_limits<std::int32_t>::max() - 1;

std::size_t at(int row, int width, int column) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(column);
}

/// The first pass: per cell, the distance in rows to the nearest occupied cell of its column
/// (into `rows_away`) and that cell's row (into `nearest_row`). It sweeps the whole grid from row 0
/// to the last and back, a row at a time, so that the inner loops run along memory. On a tie the
/// sweep back keeps what the first one found: the lesser row.
void column_pass(int width, int height, std::span<const std::uint8_t> occupied,
                 std::vector<std::int32_t>& rows_away, std::vector<std::int32_t>& nearest_row) {
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      const std::size_t cell = at(row, width, column);
      const bool from_above =
          row > 0 && rows_away[cell - static_cast<std::size_t>(width)] < kNoRowDistance;
      if (occupied[cell] != 0) {
        rows_away[cell] = 0;
        nearest_row[cell] = row;
      } else if (from_above) {
        rows_away[cell] = rows_away[cell - static_cast<std::size_t>(width)] + 1;
        nearest_row[cell] = nearest_row[cell - static_cast<std::size_t>(width)];
      } else {
        rows_away[cell] = kNoRowDistance;
        nearest_row[cell] = -1;
      }
    }
  }
  for (int row = height - 2; row >= 0; --row) {
    for (int column = 0; column < width; ++column) {
      const std::size_t cell = at(row, width, column);
      const std::size_t below = cell + static_cast<std::size_t>(width);
      if (rows_away[below] < kNoRowDistance && rows_away[below] + 1 < rows_away[cell]) {
        rows_away[cell] = rows_away[below] + 1;
        nearest_row[cell] = nearest_row[below];
      }
    }
  }
}

/// `size` zeros, in huge pages where the system gives them: a map's grid is megabytes, and on a
/// virtual machine faulting it in 4 KiB pages took as long as the transform itself.
std::vector<std::int32_t> huge_page_vector(std::size_t size) {
  std::vector<std::int32_t> values;
  values.reserve(size);
  detail::advise_huge_pages(values.data(), size * sizeof(std::int32_t));
  values.resize(size);
  return values;
}

/// ⌊numerator / denominator⌋ for denominator > 0 (C++ division truncates towards 0).
std::int32_t floor_divide(std::int32_t numerator, std::int32_t denominator) {
  const std::int32_t quotient = numerator / denominator;
  const bool rounded_up = numerator % denominator != 0 && numerator < 0;
  return rounded_up ? quotient - 1 : quotient;
}

/// The parabolas of one row, one per column with an occupied cell (the same columns in every
/// row): parabola k is (x - columns[k])² + height_squared[k]. Every value and breakpoint fits an
/// int32 for sides up to kMaxDistanceTransformSide, where the division is the quicker one.
struct RowParabolas {
  std::span<const std::int32_t> columns;  ///< ascending
  std::vector<std::int32_t> height_squared;
  std::vector<std::int32_t> source_cell;  ///< the occupied cell each parabola stands for

  std::int32_t value(std::int32_t parabola, std::int32_t x) const {
    const std::int32_t dx = x - columns[static_cast<std::size_t>(parabola)];
    return dx * dx + height_squared[static_cast<std::size_t>(parabola)];
  }
  /// The last integer x at which parabola `left` is at most parabola `right` (left < right): where
  /// they are equal the one of the lesser column wins.
  std::int32_t last_win(std::int32_t left, std::int32_t right) const {
    const std::int32_t l = columns[static_cast<std::size_t>(left)];
    const std::int32_t r = columns[static_cast<std::size_t>(right)];
    const std::int32_t numerator = (r - l) * (r + l) +
                                   height_squared[static_cast<std::size_t>(right)] -
                                   height_squared[static_cast<std::size_t>(left)];
    return floor_divide(numerator, 2 * (r - l));
  }
};

/// The lower envelope of a row's parabolas over x = 0 … width - 1, reused row after row.
struct Envelope {
  std::vector<std::int32_t> parabola;  ///< its parabolas, left to right
  std::vector<std::int32_t> start;     ///< the first integer x at which each one is the least
  std::size_t size = 0;
};

/// Builds the envelope left to right: a new parabola removes those it is strictly below at the
/// point where they begin to win, so that the one of lesser column stays where two are equal.
void build_envelope(const RowParabolas& row, std::int32_t width, Envelope& envelope) {
  const auto count = static_cast<std::int32_t>(row.columns.size());
  envelope.parabola[0] = 0;
  envelope.start[0] = 0;
  std::size_t top = 0;  // the last parabola of the envelope so far
  for (std::int32_t next = 1; next < count; ++next) {
    while (row.value(envelope.parabola[top], envelope.start[top]) >
           row.value(next, envelope.start[top])) {
      if (top == 0) break;
      --top;
    }
    const bool replaces_all = top == 0 && row.value(envelope.parabola[0], 0) > row.value(next, 0);
    if (replaces_all) {
      envelope.parabola[0] = next;
      continue;
    }
    const std::int32_t begins = row.last_win(envelope.parabola[top], next) + 1;
    if (begins < width) {
      ++top;
      envelope.parabola[top] = next;
      envelope.start[top] = begins;
    }
  }
  envelope.size = top + 1;
}

/// The second pass over one row: the least of the column distances (which the first pass left in
/// the row's squared_distance, and their rows in its nearest) combined with the distance along
/// the row, and the occupied cell it comes from.
void row_pass(int row, RowParabolas& parabolas, Envelope& envelope, CellDistances& out) {
  const int width = out.width;
  for (std::size_t k = 0; k < parabolas.columns.size(); ++k) {
    const std::size_t cell = at(row, width, parabolas.columns[k]);
    const std::int32_t rows_away = out.squared_distance[cell];
    parabolas.height_squared[k] = rows_away * rows_away;
    parabolas.source_cell[k] =
        static_cast<std::int32_t>(at(out.nearest[cell], width, parabolas.columns[k]));
  }
  build_envelope(parabolas, width, envelope);
  const std::size_t first = at(row, width, 0);
  std::size_t piece = 0;
  for (std::int32_t x = 0; x < width; ++x) {
    while (piece + 1 < envelope.size && envelope.start[piece + 1] <= x) ++piece;
    const std::int32_t parabola = envelope.parabola[piece];
    out.squared_distance[first + static_cast<std::size_t>(x)] = parabolas.value(parabola, x);
    out.nearest[first + static_cast<std::size_t>(x)] =
        parabolas.source_cell[static_cast<std::size_t>(parabola)];
  }
}

}  // namespace

CellDistances distance_transform(int width, int height, std::span<const std::uint8_t> occupied) {
  assert(width >= 0 && height >= 0);
  assert(width <= kMaxDistanceTransformSide && height <= kMaxDistanceTransformSide);
  assert(occupied.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const std::size_t cells = occupied.size();
  CellDistances out{.width = width,
                    .height = height,
                    .squared_distance = huge_page_vector(cells),
                    .nearest = huge_page_vector(cells)};
  // The column pass leaves its distances in squared_distance and its rows in nearest, which the
  // row pass overwrites row by row.
  column_pass(width, height, occupied, out.squared_distance, out.nearest);
  std::vector<std::int32_t> occupied_columns;
  for (int column = 0; column < width && height > 0; ++column) {
    if (out.squared_distance[at(0, width, column)] < kNoRowDistance) {
      occupied_columns.push_back(column);
    }
  }
  if (occupied_columns.empty()) {
    std::fill(out.squared_distance.begin(), out.squared_distance.end(), kNoSquaredDistance);
    std::fill(out.nearest.begin(), out.nearest.end(), kNoOccupiedCell);
    return out;
  }
  const std::size_t count = occupied_columns.size();
  RowParabolas parabolas{.columns = occupied_columns,
                         .height_squared = std::vector<std::int32_t>(count),
                         .source_cell = std::vector<std::int32_t>(count)};
  Envelope envelope{.parabola = std::vector<std::int32_t>(count),
                    .start = std::vector<std::int32_t>(count)};
  for (int row = 0; row < height; ++row) row_pass(row, parabolas, envelope, out);
  return out;
}

DistanceMap::DistanceMap(int width, int height, std::span<const std::uint8_t> occupied,
                         const CellFrame& frame)
    : width_(width),
      height_(height),
      frame_(frame),
      nearest_(distance_transform(width, height, occupied).nearest) {
  assert(frame.resolution > 0);
}

DistanceMap::GridCell DistanceMap::cell_of(const Vec2& p) const {
  // Clamped as doubles, before the conversion, which a far or NaN coordinate would overflow; NaN
  // goes to 0 (every comparison with it is false).
  const auto index_along = [&](double coordinate, double origin, int cells) {
    const double position = std::floor((coordinate - origin) / frame_.resolution);
    const double last = static_cast<double>(cells - 1);
    return position >= 0.0 ? static_cast<int>(std::min(position, last)) : 0;
  };
  return {.column = index_along(p.x(), frame_.origin.x(), width_),
          .row = index_along(p.y(), frame_.origin.y(), height_)};
}

NearestOccupied DistanceMap::from_square(std::int32_t cell, const Vec2& p) const {
  const auto column = static_cast<double>(cell % width_);
  const auto row = static_cast<double>(cell / width_);
  const double r = frame_.resolution;
  const Vec2 low = frame_.origin + Vec2(column * r, row * r);
  const Vec2 high = frame_.origin + Vec2((column + 1) * r, (row + 1) * r);
  const Vec2 point(std::clamp(p.x(), low.x(), high.x()), std::clamp(p.y(), low.y(), high.y()));
  const Vec2 offset = p - point;
  return {.cell = cell, .point = point, .offset = offset, .clearance = offset.norm()};
}

std::optional<NearestOccupied> DistanceMap::nearest(const Vec2& p) const {
  if (nearest_.empty() || nearest_.front() == kNoOccupiedCell) return std::nullopt;
  const GridCell home = cell_of(p);
  std::optional<NearestOccupied> best;
  for (int row = std::max(home.row - 1, 0); row <= std::min(home.row + 1, height_ - 1); ++row) {
    for (int column = std::max(home.column - 1, 0); column <= std::min(home.column + 1, width_ - 1);
         ++column) {
      const NearestOccupied candidate = from_square(nearest_[at(row, width_, column)], p);
      const bool nearer = !best || candidate.clearance < best->clearance;
      const bool tied_lower =
          best && candidate.clearance == best->clearance && candidate.cell < best->cell;
      if (nearer || tied_lower) best = candidate;
    }
  }
  return best;
}

double DistanceMap::clearance(const Vec2& p) const {
  const std::optional<NearestOccupied> found = nearest(p);
  return found ? found->clearance : std::numeric_limits<double>::infinity();
}

std::optional<Vec2> DistanceMap::away(const Vec2& p) const {
  const std::optional<NearestOccupied> found = nearest(p);
  if (!found || !(found->clearance > 0.0)) return std::nullopt;
  return Vec2(found->offset / found->clearance);
}

}  // namespace apfield
