#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "apfield/core/vec2.h"
#include "apfield/figure/color.h"

namespace apfield {

// A Figure is plain data in data units (metres on a workspace plot; a parameter and a metric on a
// Series plot) and points (1/72 in). It is built from a scenario and its results by
// figure_builder.h and drawn by render2d.h; neither side knows the other.

/// How a line is drawn.
struct Stroke {
  Color color;
  double width = 1.0;        ///< pt
  std::vector<double> dash;  ///< on and off lengths, pt; empty for a solid line
};

/// Values mapped to colours, with the colour bar that explains them.
struct ColorScale {
  ColorMap map = ColorMap::viridis;
  double min = 0.0;           ///< value drawn at the map's start
  double max = 1.0;           ///< value drawn at the map's end
  std::string label;          ///< colour bar label, with units
  bool clipped_low = false;   ///< some values lie below `min`: the bar ends in a triangle there
  bool clipped_high = false;  ///< some values lie above `max`: the bar ends in a triangle there
};

/// Arrows of equal length centred on their grid points: the normalised field.
struct Quiver {
  std::vector<Vec2> positions;   ///< arrow centres, m
  std::vector<Vec2> directions;  ///< unit vectors, one per position
  double length = 0.16;          ///< arrow length, m
  Color color;                   ///< used when `values` is empty
  std::vector<double> values;    ///< optional, one per arrow, coloured through `scale`
  std::optional<ColorScale> scale;
  std::string label;  ///< legend entry; empty for none
};

/// A regular grid of values drawn as coloured cells; NaN cells are left transparent.
struct Heatmap {
  Vec2 origin;           ///< centre of cell (0, 0), m
  double spacing = 0.1;  ///< cell size, m
  int columns = 0;
  int rows = 0;
  std::vector<double> values;  ///< row-major from the bottom row, already scaled (e.g. log)
  ColorScale scale;
};

/// What a closed outline stands for in the legend: a ring, the unicycle's pose glyph, or the
/// robot mark's triangle (an integrator's robot in an animation).
enum class OutlineKind { circle, pose, triangle };

/// Straight polylines in one style: contour lines, outlines.
struct Lines {
  std::vector<std::vector<Vec2>> polylines;  ///< m
  Stroke stroke;
  bool closed = false;
  Color fill{0, 0, 0, 0};  ///< drawn under the stroke when closed and not transparent
  std::string label;
  OutlineKind legend_outline = OutlineKind::circle;  ///< the legend's symbol when closed
  /// For glyphs drawn in data units (a pose): per polyline, the point it is pinned to. A magnified
  /// view (an inset) keeps each glyph its page size about its pivot. Empty for plain lines.
  std::vector<Vec2> pivots;
};

/// A trajectory: a polyline, in one colour or coloured point by point through a scale.
struct Path {
  std::vector<Vec2> points;  ///< m
  Stroke stroke;
  std::vector<double> values;  ///< optional, one per point (time, speed)
  std::optional<ColorScale> scale;
  std::string label;
  std::optional<Stroke> casing;  ///< a wider light stroke drawn under the line, so that the path
                                 ///< reads over any colour of a heat map
};

/// Filled discs in true data units.
struct Discs {
  std::vector<Vec2> centers;  ///< m
  std::vector<double> radii;  ///< m, one per centre
  Color fill;
  Stroke edge;
  std::string label;
};

/// A polyline stroked `width` data units wide with round caps and joins, in one translucent
/// colour that does not darken where the band overlaps itself: the ground a robot of diameter
/// `width` sweeps along its path.
struct Band {
  std::vector<Vec2> points;  ///< m
  double width = 0.0;        ///< m, along x; drawn only when > 0
  Color color;
  std::string label;
};

/// Marker glyphs.
enum class MarkerShape { circle, square, diamond, triangle, triangle_down, star, cross };

/// Markers of one kind at data positions, sized in points.
struct Markers {
  std::vector<Vec2> positions;  ///< m
  MarkerShape shape = MarkerShape::circle;
  double size = 8.0;  ///< pt, the glyph's diameter
  Color fill;
  Stroke edge;
  std::string label;
};

/// A raster image (a rendered 3D view) filling the axes' frame; the axes' x and y ranges give
/// the frame its aspect, so they are set to the image's size.
struct Picture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< straight RGBA, rows from the top
};

/// How a text sits on its anchor point.
enum class TextAnchor { center, left, right };

/// Short texts at data positions, each centred vertically on its point: labels drawn over a
/// picture (a 3D view's tick labels).
struct Texts {
  std::vector<Vec2> positions;
  std::vector<std::string> texts;   ///< one per position
  std::vector<TextAnchor> anchors;  ///< one per position
  double size = 9.0;                ///< pt
  Color color{0.15, 0.15, 0.15};
};

/// The cell value of a CategoryMap that has no category: the cell is left transparent.
inline constexpr std::uint8_t kNoCategory = 255;

/// One class of a CategoryMap's cells: its colour and its legend entry.
struct Category {
  Color color;
  std::string label;  ///< legend entry, shown only when some cell has this category; empty for none
};

/// A regular grid of cells, each coloured by its category (a basin map: which start points reach
/// the goal). Cells are drawn crisp, without smoothing or seams between them; a map with fewer
/// than columns * rows cells, or a spacing that is not positive, draws nothing.
struct CategoryMap {
  Vec2 origin;           ///< centre of cell (0, 0), data units
  double spacing = 0.1;  ///< cell size, data units, the same along x and y
  int columns = 0;
  int rows = 0;
  /// columns * rows indices into `categories`, row-major from the bottom row; kNoCategory (or any
  /// index without a category) leaves its cell transparent.
  std::vector<std::uint8_t> cells;
  std::vector<Category> categories;  ///< at most 255
};

/// A line through data points with a marker at each: a metric against a parameter. A point whose
/// x or y is NaN (or infinite) is a missing value: it breaks the line and has no marker. Markers
/// are drawn whole even on the frame's edge; points outside the axes' range have none.
struct Series {
  std::vector<Vec2> points;  ///< data units, in drawing order
  Stroke stroke;
  MarkerShape marker = MarkerShape::circle;
  double marker_size = 6.0;          ///< pt, the glyph's diameter; 0 for no markers
  std::optional<Color> marker_fill;  ///< the markers' inside; the stroke colour when not set
  std::string label;
};

/// How a piece of label text is set: on the baseline, or smaller and lowered or raised.
enum class Script { normal, subscript, superscript };

/// Label text in one script.
struct TextRun {
  std::string text;
  Script script = Script::normal;
  bool operator==(const TextRun&) const = default;
};

/// A label with subscripts and superscripts, as runs in reading order: "P_{obs}" is "P", then
/// "obs" set smaller and lowered.
using RichText = std::vector<TextRun>;

/// The side of its point that a label sits on; `center` puts the label's middle on the point.
enum class LabelSide {
  center,
  above,
  below,
  left,
  right,
  above_left,
  above_right,
  below_left,
  below_right,
};

/// A straight arrow with its head at `to`.
struct AnnotationArrow {
  Vec2 from;  ///< data units
  Vec2 to;    ///< data units
};

/// A point drawn as a marker glyph.
struct AnnotationPoint {
  Vec2 at;  ///< data units
  MarkerShape shape = MarkerShape::circle;
  double size = 4.5;          ///< pt, the glyph's diameter
  std::optional<Color> fill;  ///< the annotation's colour when not set
  Stroke edge{{0, 0, 0, 0}, 0.0};
};

/// A dimension line measuring from `from` to `to`: a line with a head at each end, parallel to
/// the measured segment and `offset` to its left (seen from `from`), with extension lines from the
/// two points when the offset is not zero.
struct AnnotationDimension {
  Vec2 from;            ///< data units
  Vec2 to;              ///< data units
  double offset = 0.0;  ///< data units; negative for the right side
};

/// A label alone.
struct AnnotationText {
  Vec2 at;  ///< data units
};

/// What an annotation draws besides its label.
using AnnotationShape =
    std::variant<AnnotationArrow, AnnotationPoint, AnnotationDimension, AnnotationText>;

/// One labelled element of a diagram.
struct Annotation {
  AnnotationShape shape;
  RichText label;                 ///< may be empty
  std::optional<Vec2> label_at;   ///< data units; unset: the shape's own point (an arrow's or a
                                  ///< dimension line's middle, a point, a text's position)
  std::optional<LabelSide> side;  ///< unset: to the left of an arrow or dimension line (seen from
                                  ///< its start), above right of a point, centred on a text
  Color color{0.1, 0.1, 0.1};     ///< lines, heads and text
};

/// Labelled arrows, points, dimension lines and texts in data units, drawn over the data in the
/// order given: the geometry of a diagram, or notes on a plot.
struct Annotations {
  std::vector<Annotation> items;
  double line_width = 1.0;  ///< pt
  double text_size = 11.0;  ///< pt, the size of normal script
};

/// One thing drawn on an axes; drawn in the order given.
using Layer = std::variant<Heatmap, Quiver, Lines, Discs, Path, Markers, Picture, Texts,
                           CategoryMap, Series, Annotations, Band>;

/// An axis' range and label.
struct Axis {
  double min = 0.0;
  double max = 1.0;
  std::string label;  ///< with units, e.g. "x [m]"
};

/// A corner of an axes' frame.
enum class Corner { upper_left, upper_right, lower_left, lower_right };

/// A magnified view of a region of an axes, drawn with the same layers in a box in one corner of
/// its frame, the region outlined on the frame and joined to the box (matplotlib's
/// indicate_inset_zoom). Markers, glyphs and lines keep their size on the page.
struct Inset {
  double x_min = 0.0;  ///< the region, data units
  double x_max = 1.0;
  double y_min = 0.0;
  double y_max = 1.0;
  Corner corner = Corner::upper_right;
};

/// One plot: axes with their layers.
struct Axes {
  Axis x;
  Axis y;
  bool equal_aspect = true;  ///< one metre is as long on both axes (the lab's `axis square`)
  bool decorations = true;   ///< the frame, ticks and axis labels; off for a picture
  std::string title;         ///< the panel's own title; may be empty
  std::vector<Layer> layers;
  std::optional<ColorScale> colorbar;  ///< drawn beside the axes
  std::optional<Inset> inset;
};

/// Where the legend goes.
enum class LegendPlacement {
  automatic,  ///< inside, in a corner that hides no data, else outside
  inside,     ///< in the emptiest inside corner, even if it covers something
  outside,    ///< to the right of the axes
  none,
};

/// Font sizes, pt.
struct Typography {
  double title = 14.0;
  double subtitle = 9.5;
  double panel_title = 11.0;
  double axis_label = 11.0;
  double tick_label = 9.5;
  double legend = 9.5;
};

/// A whole figure: one axes or a grid of them sharing one legend.
struct Figure {
  double width = 576.0;   ///< pt
  double height = 576.0;  ///< pt
  std::string title;
  std::string subtitle;  ///< e.g. the parameter line: model, alpha, beta, dt
  int columns = 1;       ///< panel grid; panels fill it row by row
  std::vector<Axes> panels;
  bool panel_letters = false;  ///< label panels (a), (b), ...
  LegendPlacement legend = LegendPlacement::automatic;
  Typography typography;  ///< its style's (figure_style.h)
};

}  // namespace apfield
