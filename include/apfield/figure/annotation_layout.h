#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "apfield/core/result.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_layout.h"

namespace apfield {

/// Why a label does not parse, and where: `offset` counts bytes from the label's start.
struct RichTextError {
  std::size_t offset = 0;
  std::string message;
};

/// Parses TeX-like label markup: `_x` and `^x` set one character lowered or raised, `_{...}` and
/// `^{...}` a group ("P_{obs}", "x^2"); `\_`, `\^`, `\{`, `\}` and `\\` are the characters
/// themselves. Groups do not nest. Fails on an unbalanced brace, an empty or nested group, or a
/// marker with nothing after it.
Result<RichText, RichTextError> parse_rich_text(std::string_view markup);

/// The text of a label without its markup, runs joined: what a legend or a search would read.
std::string plain_text(const RichText& text);

/// A run of a laid-out label: its text at its own size, with its baseline's left end relative to
/// the label's origin (the normal script's baseline at the label's left edge), pt, y down.
struct PlacedRun {
  std::string text;
  double size = 0.0;
  double x = 0.0;
  double baseline = 0.0;  ///< positive below the normal baseline (subscripts), negative above
};

/// A label set in its runs, and the room it takes around its origin.
struct RichTextLayout {
  std::vector<PlacedRun> runs;
  double width = 0.0;
  double ascent = 0.0;   ///< above the normal baseline, superscripts included
  double descent = 0.0;  ///< below it, subscripts included
};

/// Sub- and superscripts are set at this fraction of the normal size.
inline constexpr double kScriptScale = 0.7;
/// A subscript's baseline sits this fraction of the normal size below the normal one.
inline constexpr double kSubscriptDrop = 0.22;
/// A superscript's baseline sits this fraction of the normal size above the normal one.
inline constexpr double kSuperscriptRise = 0.38;

/// Lays out a label at `size` pt, measuring each run with `measure`.
RichTextLayout layout_rich_text(const RichText& text, double size, const MeasureText& measure);

/// A label placed on the page: its runs, its origin (the normal baseline's left end) and its box.
struct PlacedLabel {
  RichTextLayout text;
  Vec2 origin;
  Rect box;
  Color color;
};

/// A point of an annotation as drawn: a marker glyph at a page position.
struct PlacedPoint {
  Vec2 center;  ///< pt
  MarkerShape shape = MarkerShape::circle;
  double size = 0.0;
  Color fill;
  Stroke edge;
};

/// A straight line of an annotation on the page.
struct PlacedSegment {
  Vec2 from;  ///< pt
  Vec2 to;    ///< pt
  Color color;
};

/// An arrowhead's triangle on the page: tip first.
struct PlacedHead {
  std::array<Vec2, 3> corners;  ///< pt
  Color color;
};

/// An Annotations layer resolved to what is drawn, in page coordinates: what the renderer draws
/// and what an inside legend must not cover.
struct AnnotationShapes {
  std::vector<PlacedSegment> segments;
  std::vector<PlacedHead> heads;
  std::vector<PlacedPoint> points;
  std::vector<PlacedLabel> labels;
};

/// An arrowhead's length along its line, pt, for a line `line_width` pt wide.
double arrowhead_length(double line_width);

/// Places every element and label of `annotations` over the axes laid out as `layout`.
AnnotationShapes place_annotations(const Annotations& annotations, const AxesLayout& layout,
                                   const MeasureText& measure);

}  // namespace apfield
