#include "apfield/figure/figure_layout.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <variant>

#include "apfield/core/overloaded.h"
#include "apfield/figure/annotation_layout.h"

namespace apfield {
namespace {

/// The space a tick label set needs: the widest label and one line's height.
TextSize widest(const Ticks& ticks, double size, const MeasureText& measure) {
  TextSize largest;
  for (const std::string& label : ticks.labels) {
    const TextSize text = measure(label, size);
    largest.width = std::max(largest.width, text.width);
    largest.ascent = std::max(largest.ascent, text.ascent);
    largest.descent = std::max(largest.descent, text.descent);
  }
  return largest;
}

int tick_budget(double length, double spacing) {
  return std::clamp(static_cast<int>(length / spacing), 2, 11);
}

/// Ticks along a horizontal axis `length` pt long whose labels do not run into each other: wide
/// labels (large or many-decimal values of an arbitrary axis) thin the ticks out, down to two.
Ticks spaced_ticks(double min, double max, double length, double label_size,
                   const MeasureText& measure) {
  for (int budget = tick_budget(length, 60.0);; --budget) {
    Ticks ticks = nice_ticks(min, max, budget);
    const double widest_label = widest(ticks, label_size, measure).width;
    const double pitch = ticks.values.size() < 2
                             ? length
                             : (ticks.values[1] - ticks.values[0]) * length / (max - min);
    if (budget <= 2 || pitch >= widest_label + 6.0) return ticks;
  }
}

/// An inset's box takes this fraction of the frame's shorter side along its longer side.
constexpr double kInsetFraction = 0.4;
/// Space between an inset's box and the frame's edges, pt.
constexpr double kInsetMargin = 8.0;

bool on_left(Corner corner) {
  switch (corner) {
    case Corner::upper_left:
    case Corner::lower_left:
      return true;
    case Corner::upper_right:
    case Corner::lower_right:
      return false;
  }
  return false;
}

bool on_top(Corner corner) {
  switch (corner) {
    case Corner::upper_left:
    case Corner::upper_right:
      return true;
    case Corner::lower_left:
    case Corner::lower_right:
      return false;
  }
  return false;
}

/// Lines joining corresponding corners of two rectangles, leaving out those that would cross
/// either one's inside: two for boxes apart diagonally, as matplotlib's indicate_inset_zoom draws.
std::vector<std::pair<Vec2, Vec2>> corner_connectors(const Rect& from, const Rect& to) {
  std::vector<std::pair<Vec2, Vec2>> lines;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Vec2 a{sx < 0 ? from.x : from.right(), sy < 0 ? from.y : from.bottom()};
      const Vec2 b{sx < 0 ? to.x : to.right(), sy < 0 ? to.y : to.bottom()};
      const double outward_x = (b.x() - a.x()) * sx;
      const double outward_y = (b.y() - a.y()) * sy;
      // Both inward: into `from`'s inside; both outward: into `to`'s inside at the far end.
      if ((outward_x < 0 && outward_y < 0) || (outward_x > 0 && outward_y > 0)) continue;
      lines.emplace_back(a, b);
    }
  }
  return lines;
}

InsetLayout place_inset(const Inset& inset, const AxesLayout& layout) {
  InsetLayout placed;
  std::tie(placed.x_min, placed.x_max) = drawable_range(inset.x_min, inset.x_max);
  std::tie(placed.y_min, placed.y_max) = drawable_range(inset.y_min, inset.y_max);
  const Vec2 top_left = layout.to_page({placed.x_min, placed.y_max});
  const Vec2 bottom_right = layout.to_page({placed.x_max, placed.y_min});
  placed.outline = {top_left.x(), top_left.y(), bottom_right.x() - top_left.x(),
                    bottom_right.y() - top_left.y()};
  const Rect& f = layout.frame;
  const double longest = kInsetFraction * std::min(f.width, f.height);
  const double aspect = placed.outline.width / placed.outline.height;
  const double width = aspect >= 1 ? longest : longest * aspect;
  const double height = aspect >= 1 ? longest / aspect : longest;
  placed.box = {on_left(inset.corner) ? f.x + kInsetMargin : f.right() - kInsetMargin - width,
                on_top(inset.corner) ? f.y + kInsetMargin : f.bottom() - kInsetMargin - height,
                width, height};
  placed.connectors = corner_connectors(placed.outline, placed.box);
  return placed;
}

/// Margins around a frame, pt.
struct Margins {
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;
};

/// The colour bar beside `frame`: as tall as the frame, less a triangle at each clipped end.
Rect colorbar_rect(const ColorScale& scale, const Rect& frame, const Spacing& space) {
  Rect bar{frame.right() + space.colorbar_gap, frame.y, space.colorbar_width, frame.height};
  if (scale.clipped_high) {
    bar.y += space.colorbar_triangle;
    bar.height -= space.colorbar_triangle;
  }
  if (scale.clipped_low) bar.height -= space.colorbar_triangle;
  bar.height = std::max(bar.height, 1.0);
  return bar;
}

class PanelLayouter {
 public:
  PanelLayouter(const Axes& axes, const Typography& typography, const MeasureText& measure)
      : axes_(axes), type_(typography), space_(spacing_for(typography)), measure_(measure) {}

  AxesLayout place(const Rect& cell, bool lettered) const {
    AxesLayout layout;
    layout.spacing = space_;
    layout.cell = cell;
    std::tie(layout.x_min, layout.x_max) = drawable_range(axes_.x.min, axes_.x.max);
    std::tie(layout.y_min, layout.y_max) = drawable_range(axes_.y.min, axes_.y.max);
    if (axes_.colorbar) {
      std::tie(layout.colorbar_min, layout.colorbar_max) =
          drawable_range(axes_.colorbar->min, axes_.colorbar->max);
    }
    // Ticks depend on the frame's size and the margins on the ticks' labels: two rounds settle it.
    Rect frame{cell.x, cell.y, cell.width * 0.8, cell.height * 0.8};
    for (int round = 0; round < 2; ++round) {
      set_ticks(layout, frame);
      frame = fit_frame(layout, cell, margins(layout, lettered));
    }
    set_ticks(layout, frame);
    layout.frame = frame;
    const Margins m = margins(layout, lettered);
    layout.extent = {frame.x - m.left, frame.y - m.top, frame.width + m.left + m.right,
                     frame.height + m.top + m.bottom};
    if (axes_.colorbar) layout.colorbar = colorbar_rect(*axes_.colorbar, frame, space_);
    if (axes_.inset) layout.inset = place_inset(*axes_.inset, layout);
    return layout;
  }

 private:
  void set_ticks(AxesLayout& layout, const Rect& frame) const {
    layout.x_ticks =
        spaced_ticks(layout.x_min, layout.x_max, frame.width, type_.tick_label, measure_);
    layout.y_ticks = nice_ticks(layout.y_min, layout.y_max, tick_budget(frame.height, 45.0));
    if (axes_.colorbar) {
      layout.colorbar_ticks =
          nice_ticks(layout.colorbar_min, layout.colorbar_max, tick_budget(frame.height, 40.0));
      layout.colorbar_label =
          colorbar_label_lines(axes_.colorbar->label, type_.axis_label, frame.height, measure_);
    }
  }

  Margins margins(const AxesLayout& layout, bool lettered) const {
    if (!axes_.decorations) return picture_margins(layout, lettered);
    const TextSize x_labels = widest(layout.x_ticks, type_.tick_label, measure_);
    const TextSize y_labels = widest(layout.y_ticks, type_.tick_label, measure_);
    Margins m;
    m.left = space_.tick_length + space_.tick_label_gap + y_labels.width;
    if (!axes_.y.label.empty())
      m.left += space_.label_gap + measure_(axes_.y.label, type_.axis_label).height();
    m.bottom = space_.tick_length + space_.tick_label_gap + x_labels.height();
    if (!axes_.x.label.empty()) {
      m.bottom += space_.label_gap + measure_(axes_.x.label, type_.axis_label).height();
    }
    // The outermost tick labels are centred on the frame's edges and must not leave the cell.
    const double first_x_label = measure_(layout.x_ticks.labels.front(), type_.tick_label).width;
    const double last_x_label = measure_(layout.x_ticks.labels.back(), type_.tick_label).width;
    m.left = std::max(m.left, first_x_label / 2 + 2.0);
    m.right = last_x_label / 2 + 2.0;
    m.top = y_labels.height() / 2 + 2.0;
    if (!axes_.title.empty() || lettered) {
      const std::string heading = axes_.title.empty() ? "(a)" : axes_.title;
      m.top = std::max(m.top, measure_(heading, type_.panel_title).height() + space_.label_gap);
    }
    if (axes_.colorbar) {
      const TextSize labels = widest(layout.colorbar_ticks, type_.tick_label, measure_);
      double bar = space_.colorbar_gap + space_.colorbar_width + space_.tick_length +
                   space_.tick_label_gap + labels.width;
      bar += colorbar_label_width(layout);
      m.right = std::max(m.right, bar);
    }
    return m;
  }

  /// The room the colour bar's label takes beside the bar's tick labels: its lines side by side.
  double colorbar_label_width(const AxesLayout& layout) const {
    if (layout.colorbar_label.empty()) return 0.0;
    const double line = measure_(layout.colorbar_label.front(), type_.axis_label).height();
    return space_.label_gap + line * static_cast<double>(layout.colorbar_label.size());
  }

  /// A picture has no ticks or axis labels: room for its heading and colour bar only.
  Margins picture_margins(const AxesLayout& layout, bool lettered) const {
    Margins m{2.0, 2.0, 2.0, 2.0};
    if (!axes_.title.empty() || lettered) {
      const std::string heading = axes_.title.empty() ? "(a)" : axes_.title;
      m.top = measure_(heading, type_.panel_title).height() + space_.label_gap;
    }
    if (axes_.colorbar) {
      const TextSize labels = widest(layout.colorbar_ticks, type_.tick_label, measure_);
      m.right = space_.colorbar_gap + space_.colorbar_width + space_.tick_length +
                space_.tick_label_gap + labels.width;
      m.right += colorbar_label_width(layout);
    }
    return m;
  }

  Rect fit_frame(const AxesLayout& layout, const Rect& cell, const Margins& m) const {
    Rect frame{cell.x + m.left, cell.y + m.top, cell.width - m.left - m.right,
               cell.height - m.top - m.bottom};
    frame.width = std::max(frame.width, 1.0);
    frame.height = std::max(frame.height, 1.0);
    if (axes_.equal_aspect) {
      const double data_ratio = (layout.y_max - layout.y_min) / (layout.x_max - layout.x_min);
      if (frame.height / frame.width > data_ratio) {
        const double height = frame.width * data_ratio;
        frame.y += (frame.height - height) / 2;
        frame.height = height;
      } else {
        const double width = frame.height / data_ratio;
        frame.x += (frame.width - width) / 2;
        frame.width = width;
      }
    }
    return frame;
  }

  const Axes& axes_;
  const Typography& type_;
  Spacing space_;
  const MeasureText& measure_;
};

/// The legend's items laid out in a grid of `columns`, filled row by row.
struct LegendGrid {
  Spacing spacing;
  int columns = 1;
  std::vector<double> column_widths;  ///< each column as wide as its own widest entry
  double row_height = 0.0;
  std::size_t count = 0;

  int rows() const { return (static_cast<int>(count) + columns - 1) / columns; }
  Rect size() const {
    double width = 2 * spacing.legend_padding + (columns - 1) * spacing.legend_column_gap;
    for (double column : column_widths) width += column;
    return {0.0, 0.0, width, 2 * spacing.legend_padding + rows() * row_height};
  }
  std::vector<Vec2> anchors(const Rect& box) const {
    std::vector<double> lefts{box.x + spacing.legend_padding};
    for (std::size_t c = 1; c < column_widths.size(); ++c) {
      lefts.push_back(lefts.back() + column_widths[c - 1] + spacing.legend_column_gap);
    }
    std::vector<Vec2> points;
    for (std::size_t i = 0; i < count; ++i) {
      const auto column = i % static_cast<std::size_t>(columns);
      const auto row = static_cast<double>(i / static_cast<std::size_t>(columns));
      points.push_back({lefts[column], box.y + spacing.legend_padding + (row + 0.5) * row_height});
    }
    return points;
  }
};

/// The legend's entries in `columns` columns, filled row by row; each column only as wide as the
/// entries in it, so that a narrow page still fits two columns of short labels.
LegendGrid legend_grid(const std::vector<LegendItem>& items, const Typography& type,
                       const MeasureText& measure, int columns) {
  const Spacing spacing = spacing_for(type);
  LegendGrid grid{.spacing = spacing,
                  .columns = std::clamp(columns, 1, static_cast<int>(items.size())),
                  .count = items.size()};
  grid.column_widths.assign(static_cast<std::size_t>(grid.columns), 0.0);
  double row = 0.0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const TextSize text = measure(items[i].label, type.legend);
    double& column = grid.column_widths[i % grid.column_widths.size()];
    column = std::max(column, spacing.legend_symbol_width + spacing.legend_padding + text.width);
    row = std::max(row, text.height());
  }
  grid.row_height = row * 1.45;
  return grid;
}

/// The legend in the most columns that fit across `width`.
LegendGrid widest_fitting_grid(const std::vector<LegendItem>& items, const Typography& type,
                               const MeasureText& measure, double width) {
  for (int columns = static_cast<int>(items.size()); columns > 1; --columns) {
    LegendGrid grid = legend_grid(items, type, measure, columns);
    if (grid.size().width <= width) return grid;
  }
  return legend_grid(items, type, measure, 1);
}

std::array<Rect, 4> inside_corners(const Rect& frame, const Rect& size) {
  const double inset = 6.0;
  const double left = frame.x + inset;
  const double right = frame.right() - inset - size.width;
  const double top = frame.y + inset;
  const double bottom = frame.bottom() - inset - size.height;
  // Preferred order: top right, top left, bottom right, bottom left.
  return {{{right, top, size.width, size.height},
           {left, top, size.width, size.height},
           {right, bottom, size.width, size.height},
           {left, bottom, size.width, size.height}}};
}

std::size_t overlaps(const Rect& box, const std::vector<Rect>& occupied) {
  return static_cast<std::size_t>(std::count_if(
      occupied.begin(), occupied.end(), [&box](const Rect& r) { return box.intersects(r); }));
}

/// The inside corner covering the least data (the first such in the preferred order), with the
/// number of occupied areas it covers.
std::pair<Rect, std::size_t> emptiest_corner(const Axes& axes, const AxesLayout& layout,
                                             const Rect& size, const MeasureText& measure) {
  const std::vector<Rect> occupied = occupied_areas(axes, layout, measure);
  std::pair<Rect, std::size_t> best{{}, std::numeric_limits<std::size_t>::max()};
  for (const Rect& corner : inside_corners(layout.frame, size)) {
    const std::size_t covered = overlaps(corner, occupied);
    if (covered < best.second) best = {corner, covered};
  }
  return best;
}

Rect marker_box(const Vec2& page, double size) {
  return {page.x() - size / 2, page.y() - size / 2, size, size};
}

Rect segment_box(const Vec2& a, const Vec2& b, double width) {
  const double left = std::min(a.x(), b.x()) - width / 2;
  const double top = std::min(a.y(), b.y()) - width / 2;
  return {left, top, std::abs(a.x() - b.x()) + width, std::abs(a.y() - b.y()) + width};
}

bool is_point(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// A long slanted line as short pieces: one box around all of it would claim the empty space
/// beside it.
void add_line_areas(const Vec2& a, const Vec2& b, double width, std::vector<Rect>& areas) {
  constexpr double kPiece = 12.0;  // pt
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kPiece)));
  for (int k = 0; k < pieces; ++k) {
    areas.push_back(segment_box(a + (b - a) * (static_cast<double>(k) / pieces),
                                a + (b - a) * (static_cast<double>(k + 1) / pieces), width));
  }
}

void add_annotation_areas(const Annotations& annotations, const AxesLayout& layout,
                          const MeasureText& measure, std::vector<Rect>& areas) {
  const AnnotationShapes shapes = place_annotations(annotations, layout, measure);
  for (const PlacedSegment& segment : shapes.segments)
    add_line_areas(segment.from, segment.to, annotations.line_width, areas);
  for (const PlacedHead& head : shapes.heads) {
    const auto [left, right] =
        std::minmax({head.corners[0].x(), head.corners[1].x(), head.corners[2].x()});
    const auto [top, bottom] =
        std::minmax({head.corners[0].y(), head.corners[1].y(), head.corners[2].y()});
    areas.push_back({left, top, right - left, bottom - top});
  }
  for (const PlacedPoint& point : shapes.points)
    areas.push_back(marker_box(point.center, point.size));
  for (const PlacedLabel& label : shapes.labels) areas.push_back(label.box);
}

/// The page rectangle a category map's cells cover, within the frame.
std::optional<Rect> grid_box(const CategoryMap& map, const AxesLayout& layout) {
  if (map.columns <= 0 || map.rows <= 0 || !(map.spacing > 0) || !is_point(map.origin))
    return std::nullopt;
  const Vec2 half(map.spacing / 2, map.spacing / 2);
  const Vec2 far(map.spacing * (map.columns - 1), map.spacing * (map.rows - 1));
  const Vec2 a = layout.to_page(map.origin - half);
  const Vec2 b = layout.to_page(map.origin + far + half);
  const double left = std::max(std::min(a.x(), b.x()), layout.frame.x);
  const double right = std::min(std::max(a.x(), b.x()), layout.frame.right());
  const double top = std::max(std::min(a.y(), b.y()), layout.frame.y);
  const double bottom = std::min(std::max(a.y(), b.y()), layout.frame.bottom());
  if (right <= left || bottom <= top) return std::nullopt;
  return Rect{left, top, right - left, bottom - top};
}

void add_series_areas(const Series& series, const AxesLayout& layout, std::vector<Rect>& areas) {
  for (std::size_t k = 0; k < series.points.size(); ++k) {
    if (!is_point(series.points[k])) continue;
    const Vec2 page = layout.to_page(series.points[k]);
    if (series.marker_size > 0) areas.push_back(marker_box(page, series.marker_size));
    if (k > 0 && is_point(series.points[k - 1])) {
      areas.push_back(segment_box(layout.to_page(series.points[k - 1]), page, series.stroke.width));
    }
  }
}

/// A legend's swatch of an area's colour, edged in a darker shade of it.
LegendItem swatch(const Color& c) {
  const Color edge{0.6 * c.red, 0.6 * c.green, 0.6 * c.blue};
  return {.symbol = LegendSymbol::patch, .stroke = {edge, 0.6}, .fill = c};
}

/// Legend entries for the labelled categories that some cell uses, in category order.
std::vector<LegendItem> category_items(const CategoryMap& map) {
  std::vector<bool> used(map.categories.size(), false);
  for (const std::uint8_t cell : map.cells) {
    if (cell != kNoCategory && cell < used.size()) used[cell] = true;
  }
  std::vector<LegendItem> items;
  for (std::size_t k = 0; k < map.categories.size(); ++k) {
    const Category& category = map.categories[k];
    if (!used[k] || category.label.empty()) continue;
    LegendItem item = swatch(category.color);
    item.label = category.label;
    items.push_back(std::move(item));
  }
  return items;
}

/// A colour drawn on the legend's white box: light or translucent colours (arrows drawn over a
/// heat map) would vanish there, so they become a mid grey.
Color on_white(const Color& color) {
  const double lightness = 0.2126 * color.red + 0.7152 * color.green + 0.0722 * color.blue;
  return lightness > 0.8 || color.alpha < 0.9 ? Color{0.45, 0.45, 0.45} : color;
}

/// The legend entry of closed outlines shows what they stand for; of open lines, a line.
LegendItem lines_item(const Lines& lines) {
  if (!lines.closed) {
    // Contour lines drawn light over a heat map would vanish on the legend's white.
    const Stroke stroke{on_white(lines.stroke.color), lines.stroke.width, lines.stroke.dash};
    return {.symbol = LegendSymbol::line, .stroke = stroke, .fill = lines.fill};
  }
  switch (lines.legend_outline) {
    case OutlineKind::circle:
      return {.symbol = LegendSymbol::outline, .stroke = lines.stroke, .fill = lines.fill};
    case OutlineKind::pose:
      return {.symbol = LegendSymbol::pose, .stroke = lines.stroke, .fill = lines.fill};
    case OutlineKind::triangle:
      return {.symbol = LegendSymbol::marker,
              .stroke = {lines.stroke.color, 0.8},
              .fill = lines.fill,
              .shape = MarkerShape::triangle,
              .marker_size = 11.0};
  }
  return {.stroke = lines.stroke};  // not reached: the switch names every kind
}

void shift(AxesLayout& panel, double dx, double dy) {
  for (Rect* rect : {&panel.cell, &panel.frame, &panel.extent}) {
    rect->x += dx;
    rect->y += dy;
  }
  if (panel.colorbar) {
    panel.colorbar->x += dx;
    panel.colorbar->y += dy;
  }
}

double frame_area(const std::vector<AxesLayout>& panels) {
  double area = 0.0;
  for (const AxesLayout& panel : panels) area += panel.frame.width * panel.frame.height;
  return area;
}

/// The smallest rectangle holding one part of every panel: its `extent` or its `frame`.
Rect bounds_of(const std::vector<AxesLayout>& panels, Rect AxesLayout::*part) {
  const Rect& first = panels.front().*part;
  double left = first.x, top = first.y, right = first.right(), bottom = first.bottom();
  for (const AxesLayout& panel : panels) {
    const Rect& rect = panel.*part;
    left = std::min(left, rect.x);
    top = std::min(top, rect.y);
    right = std::max(right, rect.right());
    bottom = std::max(bottom, rect.bottom());
  }
  return {left, top, right - left, bottom - top};
}

/// Legend entries that the band beneath the panels holds, whatever the legend: more than the
/// set's largest legend (ten entries).
constexpr int kReservedLegendEntries = 12;
/// At most this many rows: on a page too narrow for three columns a larger legend makes its own
/// room rather than every figure giving up its plotting area.
constexpr int kMostReservedLegendRows = 4;
/// Label width, in em of the legend's text, of the columns the band beneath is counted in: about
/// the set's typical longest label ("goal tolerance (0.1 m)").
constexpr double kReferenceLabelEms = 14.0;
/// Label width, in em of the legend's text, that the column beside the panels holds: the set's
/// longest labels ("not reached in time · 50.7 %") with a little to spare.
constexpr double kReservedLabelEms = 16.0;

/// The height of the band beneath the panels `width` pt wide, pt: kReservedLegendEntries in
/// columns of kReferenceLabelEms, rows of `grid`'s height, which comes from the font's line, not
/// from its labels.
double reserved_band_height(const LegendGrid& grid, const Typography& type, double width) {
  const Spacing& spacing = grid.spacing;
  const double column = spacing.legend_symbol_width + spacing.legend_padding +
                        kReferenceLabelEms * type.legend + spacing.legend_column_gap;
  const int columns = std::max(
      1,
      static_cast<int>((width - 2 * spacing.legend_padding + spacing.legend_column_gap) / column));
  const int rows =
      std::min(kMostReservedLegendRows, (kReservedLegendEntries + columns - 1) / columns);
  return 2 * spacing.legend_padding + rows * grid.row_height;
}

/// The width of the column beside the panels, pt: one legend column of kReservedLabelEms.
double reserved_band_width(const Typography& type) {
  const Spacing spacing = spacing_for(type);
  return 3 * spacing.legend_padding + spacing.legend_symbol_width + kReservedLabelEms * type.legend;
}

}  // namespace

std::vector<std::string> colorbar_label_lines(const std::string& label, double size, double length,
                                              const MeasureText& measure) {
  if (label.empty()) return {};
  if (measure(label, size).width <= length) return {label};
  std::size_t cut = label.rfind(" (");
  if (cut == std::string::npos || cut == 0) {
    cut = std::string::npos;
    for (std::size_t k = label.find(' '); k != std::string::npos; k = label.find(' ', k + 1)) {
      const auto from_middle = [&](std::size_t at) {
        return std::abs(static_cast<double>(at) - 0.5 * static_cast<double>(label.size()));
      };
      if (cut == std::string::npos || from_middle(k) < from_middle(cut)) cut = k;
    }
  }
  if (cut == std::string::npos || cut == 0) return {label};
  return {label.substr(0, cut), label.substr(cut + 1)};
}

std::pair<double, double> drawable_range(double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max)) return {0.0, 1.0};
  if (min > max) std::swap(min, max);
  // Also nearly empty: a span lost in the values' rounding would give ticks no step can count.
  if (max - min > 1e-9 * std::max(std::abs(min), std::abs(max))) return {min, max};
  const double middle = min / 2 + max / 2;
  const double half = middle == 0.0 ? 0.5 : 0.05 * std::abs(middle);
  return {middle - half, middle + half};
}

bool Rect::contains(const Rect& inner) const {
  return inner.x >= x - 1e-9 && inner.y >= y - 1e-9 && inner.right() <= right() + 1e-9 &&
         inner.bottom() <= bottom() + 1e-9;
}

bool Rect::intersects(const Rect& other) const {
  return x < other.right() && other.x < right() && y < other.bottom() && other.y < bottom();
}

Vec2 AxesLayout::to_page(const Vec2& p) const {
  return {frame.x + (p.x() - x_min) / (x_max - x_min) * frame.width,
          frame.bottom() - (p.y() - y_min) / (y_max - y_min) * frame.height};
}

std::vector<Rect> occupied_areas(const Axes& axes, const AxesLayout& layout,
                                 const MeasureText& measure) {
  std::vector<Rect> areas;
  if (layout.inset) {
    areas.push_back(layout.inset->box);
    for (const auto& [from, to] : layout.inset->connectors) add_line_areas(from, to, 1.0, areas);
  }
  for (const Layer& layer : axes.layers) {
    std::visit(
        overloaded{
            [&](const Heatmap&) { areas.push_back(layout.frame); },
            [&](const Picture&) { areas.push_back(layout.frame); },
            [&](const Quiver& quiver) {
              const double length = layout.to_page_length(quiver.length);
              for (const Vec2& p : quiver.positions)
                areas.push_back(marker_box(layout.to_page(p), length));
            },
            [&](const Path& path) {
              for (std::size_t k = 1; k < path.points.size(); ++k) {
                areas.push_back(segment_box(layout.to_page(path.points[k - 1]),
                                            layout.to_page(path.points[k]), path.stroke.width));
              }
            },
            [&](const Lines& lines) {
              for (const auto& polyline : lines.polylines) {
                for (std::size_t k = 1; k < polyline.size(); ++k) {
                  areas.push_back(segment_box(layout.to_page(polyline[k - 1]),
                                              layout.to_page(polyline[k]), lines.stroke.width));
                }
              }
            },
            [&](const Band& band) {
              const double width = layout.to_page_length(band.width);
              for (std::size_t k = 1; k < band.points.size(); ++k) {
                areas.push_back(segment_box(layout.to_page(band.points[k - 1]),
                                            layout.to_page(band.points[k]), width));
              }
            },
            [&](const Discs& discs) {
              for (std::size_t i = 0; i < discs.centers.size(); ++i) {
                areas.push_back(marker_box(layout.to_page(discs.centers[i]),
                                           2 * layout.to_page_length(discs.radii[i])));
              }
            },
            [&](const Markers& markers) {
              for (const Vec2& p : markers.positions)
                areas.push_back(marker_box(layout.to_page(p), markers.size));
            },
            [&](const CategoryMap& map) {
              if (const auto box = grid_box(map, layout)) areas.push_back(*box);
            },
            [&](const Series& series) { add_series_areas(series, layout, areas); },
            [&](const Annotations& annotations) {
              add_annotation_areas(annotations, layout, measure, areas);
            },
            // Texts label a Picture, whose frame is already taken.
            [](const Texts&) {},
        },
        layer);
  }
  return areas;
}

std::vector<LegendItem> legend_items(const Figure& figure) {
  std::vector<LegendItem> items;
  std::set<std::string> seen;
  auto add = [&](const std::string& label, LegendItem item) {
    if (label.empty() || !seen.insert(label).second) return;
    item.label = label;
    items.push_back(std::move(item));
  };
  for (const Axes& axes : figure.panels) {
    for (const Layer& layer : axes.layers) {
      std::visit(
          overloaded{
              [&](const Quiver& quiver) {
                add(quiver.label,
                    {.symbol = LegendSymbol::arrow, .stroke = {on_white(quiver.color), 1.0}});
              },
              [&](const Path& path) {
                add(path.label, {.symbol = LegendSymbol::line, .stroke = path.stroke});
              },
              [&](const Lines& lines) { add(lines.label, lines_item(lines)); },
              [&](const Discs& discs) {
                add(discs.label,
                    {.symbol = LegendSymbol::disc, .stroke = discs.edge, .fill = discs.fill});
              },
              [&](const Markers& markers) {
                add(markers.label, {.symbol = LegendSymbol::marker,
                                    .stroke = markers.edge,
                                    .fill = markers.fill,
                                    .shape = markers.shape,
                                    .marker_size = std::min(markers.size, 12.0)});
              },
              [&](const Series& series) {
                add(series.label, {.symbol = LegendSymbol::series,
                                   .stroke = series.stroke,
                                   .fill = series.marker_fill.value_or(series.stroke.color),
                                   .shape = series.marker,
                                   .marker_size = std::min(series.marker_size, 12.0)});
              },
              [&](const CategoryMap& map) {
                for (const LegendItem& item : category_items(map)) add(item.label, item);
              },
              [&](const Band& band) { add(band.label, swatch(band.color)); },
              // A heat map is explained by its colour bar; pictures, texts and annotations by
              // themselves.
              [](const Heatmap&) {},
              [](const Picture&) {},
              [](const Texts&) {},
              [](const Annotations&) {},
          },
          layer);
    }
  }
  // Trajectories and series first, then markers, then shapes and categories, the field last: what
  // readers look for first.
  auto rank = [](const LegendItem& item) {
    switch (item.symbol) {
      case LegendSymbol::line:
      case LegendSymbol::series:
        return 0;
      case LegendSymbol::marker:
        return 1;
      case LegendSymbol::outline:
      case LegendSymbol::pose:
      case LegendSymbol::disc:
      case LegendSymbol::patch:
        return 2;
      case LegendSymbol::arrow:
        return 3;
    }
    return 3;
  };
  std::stable_sort(items.begin(), items.end(),
                   [&rank](const LegendItem& a, const LegendItem& b) { return rank(a) < rank(b); });
  return items;
}

AxesLayout inset_view(const AxesLayout& layout) {
  assert(layout.inset);
  const InsetLayout& inset = *layout.inset;
  AxesLayout view;
  view.cell = view.frame = view.extent = inset.box;
  view.x_min = inset.x_min;
  view.x_max = inset.x_max;
  view.y_min = inset.y_min;
  view.y_max = inset.y_max;
  return view;
}

double inset_magnification(const AxesLayout& layout) {
  assert(layout.inset);
  return layout.inset->box.width / layout.inset->outline.width;
}

std::vector<Layer> inset_layers(const std::vector<Layer>& layers, double magnification) {
  std::vector<Layer> magnified;
  for (const Layer& layer : layers) {
    magnified.push_back(
        std::visit(overloaded{
                       [&](const Quiver& quiver) -> Layer {
                         Quiver kept = quiver;
                         kept.length /= magnification;
                         return kept;
                       },
                       [&](const Lines& lines) -> Layer {
                         if (lines.pivots.size() != lines.polylines.size()) return lines;
                         Lines kept = lines;
                         for (std::size_t k = 0; k < kept.polylines.size(); ++k) {
                           for (Vec2& point : kept.polylines[k]) {
                             point = kept.pivots[k] + (point - kept.pivots[k]) / magnification;
                           }
                         }
                         return kept;
                       },
                       [](const Heatmap& map) -> Layer { return map; },
                       [](const Discs& discs) -> Layer { return discs; },
                       [](const Path& path) -> Layer { return path; },
                       [](const Markers& markers) -> Layer { return markers; },
                       [](const Picture& picture) -> Layer { return picture; },
                       [](const Texts& texts) -> Layer { return texts; },
                       [](const CategoryMap& map) -> Layer { return map; },
                       [](const Series& series) -> Layer { return series; },
                       [](const Annotations& annotations) -> Layer { return annotations; },
                       [](const Band& band) -> Layer { return band; },
                   },
                   layer));
  }
  return magnified;
}

Spacing spacing_for(const Typography& type) {
  const double scale = type.tick_label / Typography{}.tick_label;
  const Spacing screen;
  return {.page_padding = screen.page_padding * scale,
          .tick_length = screen.tick_length * scale,
          .tick_label_gap = screen.tick_label_gap * scale,
          .label_gap = screen.label_gap * scale,
          .colorbar_gap = screen.colorbar_gap * scale,
          .colorbar_width = screen.colorbar_width * scale,
          .colorbar_triangle = screen.colorbar_triangle * scale,
          .legend_padding = screen.legend_padding * scale,
          .legend_symbol_width = screen.legend_symbol_width * scale,
          .legend_gap = screen.legend_gap * scale,
          .legend_column_gap = screen.legend_column_gap * scale};
}

FigureLayout layout_figure(const Figure& figure, const MeasureText& measure) {
  assert(!figure.panels.empty() && figure.width > 0 && figure.height > 0);
  FigureLayout layout;
  layout.typography = figure.typography;
  layout.spacing = spacing_for(figure.typography);
  const Spacing& space = layout.spacing;
  const Typography& type = layout.typography;
  Rect content{space.page_padding, space.page_padding, figure.width - 2 * space.page_padding,
               figure.height - 2 * space.page_padding};
  auto take_line = [&](const std::string& text, double size) {
    const TextSize line = measure(text, size);
    const double baseline = content.y + line.ascent;
    content.y += line.height() + 3.0;
    content.height -= line.height() + 3.0;
    return baseline;
  };
  // A title or parameter line wider than the page is set smaller, so that it is never clipped,
  // on a line as tall as the style's: the panels stay where they are in every figure of a set.
  const auto fitted = [&](const std::string& text, double size) {
    const double width = measure(text, size).width;
    return width > content.width ? size * content.width / width : size;
  };
  if (!figure.title.empty()) {
    layout.typography.title = fitted(figure.title, type.title);
    layout.title_baseline = take_line(figure.title, figure.typography.title);
  }
  if (!figure.subtitle.empty()) {
    layout.typography.subtitle = fitted(figure.subtitle, type.subtitle);
    layout.subtitle_baseline = take_line(figure.subtitle, figure.typography.subtitle);
  }
  if (layout.title_baseline || layout.subtitle_baseline) {
    content.y += 4.0;
    content.height -= 4.0;
  }

  layout.legend_items =
      figure.legend == LegendPlacement::none ? std::vector<LegendItem>{} : legend_items(figure);
  const bool has_legend = !layout.legend_items.empty();
  auto place_panels = [&](const Rect& area) {
    const int columns =
        std::max(1, std::min(figure.columns, static_cast<int>(figure.panels.size())));
    const int rows = (static_cast<int>(figure.panels.size()) + columns - 1) / columns;
    std::vector<AxesLayout> panels;
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
      const int column = static_cast<int>(i) % columns;
      const int row = static_cast<int>(i) / columns;
      const Rect cell{area.x + area.width * column / columns, area.y + area.height * row / rows,
                      area.width / columns, area.height / rows};
      panels.push_back(
          PanelLayouter(figure.panels[i], type, measure).place(cell, figure.panel_letters));
    }
    return panels;
  };
  if (!has_legend) {
    layout.panels = place_panels(content);
    return layout;
  }

  const LegendGrid column = legend_grid(layout.legend_items, type, measure, 1);
  if (figure.legend != LegendPlacement::outside && figure.panels.size() == 1) {
    layout.panels = place_panels(content);
    const auto [corner, covered] =
        emptiest_corner(figure.panels[0], layout.panels[0], column.size(), measure);
    if (layout.panels[0].frame.contains(corner) &&
        (covered == 0 || figure.legend == LegendPlacement::inside)) {
      layout.legend = corner;
      layout.legend_anchors = column.anchors(corner);
      return layout;
    }
  }

  // Outside, in a band reserved by page and style alone, so that every figure of a set gets the
  // same frames whatever its legend holds: beneath the panels or beside them, whichever leaves
  // the larger plotting area.
  const LegendGrid row = widest_fitting_grid(layout.legend_items, type, measure, content.width);
  const double reserved_height = reserved_band_height(row, type, content.width);
  const double reserved_width = reserved_band_width(type);
  const auto beneath_area = [&](double band) {
    return Rect{content.x, content.y, content.width, content.height - band - space.legend_gap};
  };
  const auto beside_area = [&](double band) {
    return Rect{content.x, content.y, content.width - band - space.legend_gap, content.height};
  };
  const auto beneath_is_larger = [&](double beneath, double beside) {
    return frame_area(place_panels(beneath_area(beneath))) >
           frame_area(place_panels(beside_area(beside))) * 1.02;
  };
  bool beneath = beneath_is_larger(reserved_height, reserved_width);
  double beneath_band = reserved_height;
  double beside_band = reserved_width;
  // A legend larger than its band never runs over the panels: it gets the room it needs, on the
  // side that then leaves the larger plotting area, beside only while it fits the page's height.
  if (beneath ? row.size().height > reserved_height : column.size().width > reserved_width) {
    beneath_band = std::max(reserved_height, row.size().height);
    beside_band = column.size().width;
    beneath = column.size().height > content.height || beneath_is_larger(beneath_band, beside_band);
  }
  if (beneath) {
    const double band = beneath_band;
    layout.panels = place_panels(beneath_area(band));
    const Rect group = bounds_of(layout.panels, &AxesLayout::extent);
    const double slack = std::max(0.0, content.bottom() - group.bottom() - space.legend_gap - band);
    for (AxesLayout& panel : layout.panels) shift(panel, 0.0, slack / 2);
    // Centred under the frames, top-aligned in the band: the same anchor for every legend.
    const Rect frames = bounds_of(layout.panels, &AxesLayout::frame);
    const Rect size = row.size();
    Rect legend{frames.x + (frames.width - size.width) / 2,
                group.bottom() + slack / 2 + space.legend_gap, size.width, size.height};
    legend.x = std::clamp(legend.x, content.x, content.right() - legend.width);
    layout.legend = legend;
    layout.legend_anchors = row.anchors(legend);
  } else {
    const double band = beside_band;
    layout.panels = place_panels(beside_area(band));
    const Rect group = bounds_of(layout.panels, &AxesLayout::extent);
    const double slack = std::max(0.0, content.right() - group.right() - space.legend_gap - band);
    for (AxesLayout& panel : layout.panels) shift(panel, slack / 2, 0.0);
    // Left-aligned in the band, level with the panels' top unless that would run it off the
    // page's foot.
    const Rect size = column.size();
    Rect legend{group.right() + slack / 2 + space.legend_gap, layout.panels.front().frame.y,
                size.width, size.height};
    legend.y = std::max(content.y, std::min(legend.y, content.bottom() - legend.height));
    layout.legend = legend;
    layout.legend_anchors = column.anchors(legend);
  }
  return layout;
}

}  // namespace apfield
