#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "apfield/figure/figure.h"
#include "apfield/figure/ticks.h"

namespace apfield {

/// A rectangle on the page, pt, y growing downwards (Cairo's convention).
struct Rect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
  double right() const { return x + width; }
  double bottom() const { return y + height; }
  bool contains(const Rect& inner) const;
  bool intersects(const Rect& other) const;
};

/// How much room a line of text takes, pt.
struct TextSize {
  double width = 0.0;
  double ascent = 0.0;   ///< above the baseline
  double descent = 0.0;  ///< below the baseline
  double height() const { return ascent + descent; }
};

/// Measures one line of text at a font size in pt; the renderer supplies the real font's metrics.
using MeasureText = std::function<TextSize(const std::string& text, double size)>;

/// Layout lengths, pt: the screen's, set around its 9.5 pt tick labels, and scaled with a
/// figure's text by spacing_for().
struct Spacing {
  double page_padding = 8.0;
  double tick_length = 4.0;
  double tick_label_gap = 3.0;
  double label_gap = 5.0;
  double colorbar_gap = 10.0;
  double colorbar_width = 12.0;
  double colorbar_triangle = 10.0;  ///< the height of a clipped end's triangle
  double legend_padding = 6.0;
  double legend_symbol_width = 24.0;
  double legend_gap = 12.0;
  double legend_column_gap = 14.0;
};

/// The screen's spacing scaled by the ratio of `type`'s tick labels to the screen's: exactly the
/// screen's for the screen's typography.
Spacing spacing_for(const Typography& type);

/// What a legend entry shows beside its label.
enum class LegendSymbol {
  line,
  marker,
  disc,
  arrow,
  outline,
  pose,
  patch,   ///< a filled swatch with a thin darker edge: a CategoryMap's category
  series,  ///< the line with its marker in the middle: a Series
};

/// One legend entry, taken from a labelled layer.
struct LegendItem {
  std::string label;
  LegendSymbol symbol = LegendSymbol::line;
  Stroke stroke;
  Color fill;
  MarkerShape shape = MarkerShape::circle;
  double marker_size = 8.0;  ///< pt
};

/// Where an axes' inset landed on the page.
struct InsetLayout {
  Rect box;      ///< the inset's frame
  Rect outline;  ///< the magnified region, outlined on the axes' frame
  std::vector<std::pair<Vec2, Vec2>> connectors;  ///< from the outline's corners to the box's
  /// The region, data units, made drawable (see drawable_range()).
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
};

/// Where one axes landed on the page.
struct AxesLayout {
  Spacing spacing;  ///< the figure's
  Rect cell;        ///< the grid cell the axes, its labels and colour bar live in
  Rect frame;       ///< the plotting area
  Rect extent;      ///< the frame with its tick labels, axis labels, heading and colour bar
  Ticks x_ticks;
  Ticks y_ticks;
  std::optional<Rect> colorbar;  ///< the bar's gradient; a clipped end's triangle lies beyond it
  Ticks colorbar_ticks;
  /// The colour bar's label in the lines it is set in, one beside the other: two when one line
  /// would be longer than the bar (see colorbar_label_lines()).
  std::vector<std::string> colorbar_label;
  /// Data range of the frame: the axes' range, made drawable (see drawable_range()).
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  double colorbar_min = 0.0, colorbar_max = 1.0;  ///< the colour bar's range, made drawable
  std::optional<InsetLayout> inset;               ///< when the axes has an inset

  /// A data point's position on the page.
  Vec2 to_page(const Vec2& p) const;
  /// A length in data units (m) as drawn along x, pt.
  double to_page_length(double length) const { return length * frame.width / (x_max - x_min); }
};

/// Where everything of a figure goes.
struct FigureLayout {
  Typography typography;                 ///< the figure's own
  Spacing spacing;                       ///< spacing_for(typography)
  std::optional<double> title_baseline;  ///< pt from the top
  std::optional<double> subtitle_baseline;
  std::vector<AxesLayout> panels;
  std::vector<LegendItem> legend_items;
  std::optional<Rect> legend;        ///< the legend box, when there is a legend
  std::vector<Vec2> legend_anchors;  ///< per item: the symbol's left end, on the row's centre line
};

/// The legend's entries: one per distinct label over all panels' layers, in order of appearance
/// (a CategoryMap gives one per labelled category that some cell uses), then sorted by kind.
std::vector<LegendItem> legend_items(const Figure& figure);

/// A colour bar's label as the lines it is set in: the label itself if it is no longer than
/// `length` pt at `size` pt, else two lines, broken before its last parenthesis (a clipping note,
/// "(clipped above 2.78)") or, without one, at the space nearest its middle.
std::vector<std::string> colorbar_label_lines(const std::string& label, double size, double length,
                                              const MeasureText& measure);

/// An axis range as layout and drawing use it, always with min < max so that ticks and the
/// data-to-page mapping never divide by zero: an empty range (min == max, e.g. a Series whose
/// points share one y, or a single point) is widened by 5 % of the value each way (by 0.5 about
/// 0), a reversed one is swapped, and a non-finite one becomes [0, 1].
std::pair<double, double> drawable_range(double min, double max);

/// Places titles, axes, ticks, colour bars and the legend so that all text fits inside the page
/// and nothing overlaps. Precondition: the figure has at least one panel and positive size. Axis
/// and colour bar ranges pass through drawable_range(), so any range can be laid out.
FigureLayout layout_figure(const Figure& figure, const MeasureText& measure);

/// The page rectangles that a panel's data occupies (arrows, path and series segments, markers,
/// discs, the whole frame for a heat map, the grid's rectangle for a category map, annotations
/// with their labels, an inset's box and connectors): what an inside legend must not cover.
std::vector<Rect> occupied_areas(const Axes& axes, const AxesLayout& layout,
                                 const MeasureText& measure);

/// The inset's box as an axes of its own, showing the region: what its layers are drawn over.
/// Precondition: `layout.inset`.
AxesLayout inset_view(const AxesLayout& layout);

/// How many times larger the inset shows the data than the axes does. Precondition: `layout.inset`.
double inset_magnification(const AxesLayout& layout);

/// The axes' layers as the inset draws them: the same, with what is sized on the page kept at its
/// page size at `magnification` (field arrows, and glyphs pinned to pivots, shrink by it in data
/// units); markers and line widths are in points already.
std::vector<Layer> inset_layers(const std::vector<Layer>& layers, double magnification);

}  // namespace apfield
