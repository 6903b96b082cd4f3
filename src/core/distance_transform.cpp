#include "apfield/core/distance_transform.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace apfield {
namespace {

/// The distance, in rows, of a column without occupied cells: larger than any real one, and small
/// enough that adding 1 and squaring stays inside an int64.
constexpr std::int32_t kNoRowDistance = std::numeric_limits<std::int32_t>::max() - 1;

std::size_t at(int row, int width, int column) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(column);
}

/// The first pass: per cell, the distance in rows to the nearest occupied cell of its column
/// (into `rows_away`) and that cell's row (into `nearest_row`). It sweeps down then up the whole
/// grid a row at a time, so that the inner loops run along memory. On a tie the upward sweep
/// keeps what the downward one found: the lesser row.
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

/// ⌊numerator / denominator⌋ for denominator > 0 (C++ division truncates towards 0).
std::int64_t floor_divide(std::int64_t numerator, std::int64_t denominator) {
  const std::int64_t quotient = numerator / denominator;
  const bool rounded_up = numerator % denominator != 0 && numerator < 0;
  return rounded_up ? quotient - 1 : quotient;
}

/// The parabolas of one row: parabola c is (x - c)² + height_squared[c], one per column with an
/// occupied cell (the same columns in every row).
struct RowParabolas {
  std::span<const std::int32_t> columns;  ///< ascending
  std::span<const std::int64_t> height_squared;

  std::int64_t value(std::int32_t parabola, std::int64_t x) const {
    const std::int64_t dx = x - columns[static_cast<std::size_t>(parabola)];
    return dx * dx + height_squared[static_cast<std::size_t>(parabola)];
  }
  /// The last integer x at which parabola `left` is at most parabola `right` (left < right): where
  /// they are equal the one of the lesser column wins.
  std::int64_t last_win(std::int32_t left, std::int32_t right) const {
    const std::int64_t l = columns[static_cast<std::size_t>(left)];
    const std::int64_t r = columns[static_cast<std::size_t>(right)];
    const std::int64_t numerator = r * r - l * l + height_squared[static_cast<std::size_t>(right)] -
                                   height_squared[static_cast<std::size_t>(left)];
    return floor_divide(numerator, 2 * (r - l));
  }
};

/// Scratch space of the row pass, reused row after row.
struct Envelope {
  std::vector<std::int32_t> parabola;  ///< the parabolas of the lower envelope, left to right
  std::vector<std::int64_t> start;     ///< the first integer x at which each one is the least
};

/// The lower envelope of the row's parabolas over x = 0 … width - 1, built left to right: a new
/// parabola removes those it is strictly below at the point where they begin to win, so that the
/// one of lesser column stays where two are equal.
void build_envelope(const RowParabolas& row, int width, Envelope& envelope) {
  envelope.parabola.clear();
  envelope.start.clear();
  const auto count = static_cast<std::int32_t>(row.columns.size());
  for (std::int32_t next = 0; next < count; ++next) {
    while (!envelope.parabola.empty() &&
           row.value(envelope.parabola.back(), envelope.start.back()) >
               row.value(next, envelope.start.back())) {
      envelope.parabola.pop_back();
      envelope.start.pop_back();
    }
    if (envelope.parabola.empty()) {
      envelope.parabola.push_back(next);
      envelope.start.push_back(0);
      continue;
    }
    const std::int64_t begins = row.last_win(envelope.parabola.back(), next) + 1;
    if (begins < width) {
      envelope.parabola.push_back(next);
      envelope.start.push_back(begins);
    }
  }
}

/// The second pass over one row: the least of the column distances combined with the distance
/// along the row, and the occupied cell it comes from.
void row_pass(int row, int width, std::span<const std::int32_t> occupied_columns,
              std::span<const std::int32_t> nearest_row, std::vector<std::int64_t>& height_squared,
              Envelope& envelope, CellDistances& out) {
  height_squared.clear();
  for (const std::int32_t column : occupied_columns) {
    const auto rows_away = static_cast<std::int64_t>(out.squared_distance[at(row, width, column)]);
    height_squared.push_back(rows_away * rows_away);
  }
  const RowParabolas parabolas{.columns = occupied_columns, .height_squared = height_squared};
  build_envelope(parabolas, width, envelope);
  std::size_t piece = envelope.parabola.size() - 1;
  for (int x = width - 1; x >= 0; --x) {
    while (envelope.start[piece] > x) --piece;
    const std::int32_t parabola = envelope.parabola[piece];
    const std::int32_t column = occupied_columns[static_cast<std::size_t>(parabola)];
    const std::size_t cell = at(row, width, x);
    out.squared_distance[cell] = static_cast<std::int32_t>(parabolas.value(parabola, x));
    out.nearest[cell] =
        static_cast<std::int32_t>(at(nearest_row[static_cast<std::size_t>(column)], width, column));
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
                    .squared_distance = std::vector<std::int32_t>(cells),
                    .nearest = std::vector<std::int32_t>(cells)};
  // The column pass leaves its distances in squared_distance, which the row pass overwrites row
  // by row, and its rows in nearest_rows.
  std::vector<std::int32_t> nearest_rows(cells);
  column_pass(width, height, occupied, out.squared_distance, nearest_rows);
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
  std::vector<std::int64_t> height_squared;
  Envelope envelope;
  for (int row = 0; row < height; ++row) {
    const std::span<const std::int32_t> row_nearest(nearest_rows.data() + at(row, width, 0),
                                                    static_cast<std::size_t>(width));
    row_pass(row, width, occupied_columns, row_nearest, height_squared, envelope, out);
  }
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
