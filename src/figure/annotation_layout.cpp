#include "apfield/figure/annotation_layout.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "apfield/core/overloaded.h"

namespace apfield {
namespace {

/// The bytes of the UTF-8 character that starts with `lead`.
std::size_t utf8_length(char lead) {
  const auto byte = static_cast<unsigned char>(lead);
  if ((byte & 0xE0u) == 0xC0u) return 2;
  if ((byte & 0xF0u) == 0xE0u) return 3;
  if ((byte & 0xF8u) == 0xF0u) return 4;
  return 1;
}

constexpr std::string_view kEscapable = "_^{}\\";

/// Collects runs, merging neighbours of one script.
class RunBuilder {
 public:
  void add(Script script, std::string_view text) {
    if (text.empty()) return;
    if (!runs_.empty() && runs_.back().script == script) {
      runs_.back().text += text;
    } else {
      runs_.push_back({std::string(text), script});
    }
  }
  RichText take() { return std::move(runs_); }

 private:
  RichText runs_;
};

/// Reads the `{...}` group starting at `open`; returns its text and the offset after its `}`.
Result<std::pair<std::string, std::size_t>, RichTextError> read_group(std::string_view markup,
                                                                      std::size_t open) {
  std::string group;
  std::size_t i = open + 1;
  while (i < markup.size() && markup[i] != '}') {
    const char c = markup[i];
    if (c == '{' || c == '_' || c == '^') {
      return RichTextError{i, "sub- and superscript groups do not nest; write \\" +
                                  std::string(1, c) + " for the character itself"};
    }
    if (c == '\\') {
      if (i + 1 >= markup.size() || kEscapable.find(markup[i + 1]) == std::string_view::npos) {
        return RichTextError{i, "'\\' escapes only _, ^, {, } and \\"};
      }
      group += markup[i + 1];
      i += 2;
      continue;
    }
    group += c;
    ++i;
  }
  if (i >= markup.size()) return RichTextError{open, "this '{' is never closed"};
  if (group.empty()) return RichTextError{open, "an empty group: put the script's text in {}"};
  return std::pair{std::move(group), i + 1};
}

/// The side a label takes when it sits off a line going along `normal` (a page direction, y down).
LabelSide side_along(const Vec2& normal) {
  constexpr std::array<LabelSide, 8> kOctants{
      LabelSide::right, LabelSide::above_right, LabelSide::above, LabelSide::above_left,
      LabelSide::left,  LabelSide::below_left,  LabelSide::below, LabelSide::below_right};
  const double angle = std::atan2(-normal.y(), normal.x());
  const auto octant = static_cast<int>(std::lround(angle / (std::numbers::pi / 4)));
  return kOctants[static_cast<std::size_t>((octant + 8) % 8)];
}

/// The label's origin when its box sits on `side` of `point`, `gap` pt away.
Vec2 label_origin(const RichTextLayout& text, const Vec2& point, LabelSide side, double gap) {
  const double height = text.ascent + text.descent;
  auto left_edge = [&](int horizontal) {
    return horizontal < 0   ? point.x() - gap - text.width
           : horizontal > 0 ? point.x() + gap
                            : point.x() - text.width / 2;
  };
  auto top_edge = [&](int vertical) {
    return vertical < 0   ? point.y() - gap - height
           : vertical > 0 ? point.y() + gap
                          : point.y() - height / 2;
  };
  int horizontal = 0;  // -1 left of the point, +1 right
  int vertical = 0;    // -1 above, +1 below
  switch (side) {
    case LabelSide::center:
      break;
    case LabelSide::above:
      vertical = -1;
      break;
    case LabelSide::below:
      vertical = 1;
      break;
    case LabelSide::left:
      horizontal = -1;
      break;
    case LabelSide::right:
      horizontal = 1;
      break;
    case LabelSide::above_left:
      horizontal = vertical = -1;
      break;
    case LabelSide::above_right:
      horizontal = 1;
      vertical = -1;
      break;
    case LabelSide::below_left:
      horizontal = -1;
      vertical = 1;
      break;
    case LabelSide::below_right:
      horizontal = vertical = 1;
      break;
  }
  return {left_edge(horizontal), top_edge(vertical) + text.ascent};
}

Vec2 unit(const Vec2& v) {
  const double norm = v.norm();
  return norm > 0 ? Vec2(v / norm) : Vec2(1, 0);
}

/// The page direction of a data vector at a data point: y flips, unequal axis scales stretch it.
Vec2 page_vector(const AxesLayout& layout, const Vec2& at, const Vec2& direction) {
  return layout.to_page(at + direction) - layout.to_page(at);
}

/// The left normal of the segment from `from` to `to`, in data units, unit length.
Vec2 left_normal(const Vec2& from, const Vec2& to) {
  const Vec2 along = unit(to - from);
  return {-along.y(), along.x()};
}

/// A line on the page ending in a head at `tip`: the shaft stops inside the head so that its
/// butt never shows past the tip.
void add_headed_line(AnnotationShapes& shapes, const Vec2& tail, const Vec2& tip, bool head_at_tail,
                     double line_width, const Color& color) {
  const double length = arrowhead_length(line_width);
  const double half_width = 0.36 * length;
  const Vec2 along = unit(tip - tail);
  const Vec2 normal{-along.y(), along.x()};
  auto head = [&](const Vec2& point, const Vec2& direction) {
    const Vec2 base = point - direction * length;
    shapes.heads.push_back(
        {{point, base + normal * half_width, base - normal * half_width}, color});
  };
  head(tip, along);
  if (head_at_tail) head(tail, -along);
  const Vec2 start = head_at_tail ? Vec2(tail + along * (0.8 * length)) : tail;
  shapes.segments.push_back({start, tip - along * (0.8 * length), color});
}

struct ShapePlacement {
  Vec2 label_point;  ///< data units
  LabelSide side;
  double gap;  ///< pt between the point and the label's box
};

ShapePlacement place_shape(const AnnotationShape& shape, const Annotation& annotation,
                           const AxesLayout& layout, double line_width, AnnotationShapes& shapes) {
  constexpr double kGap = 3.0;
  return std::visit(
      overloaded{
          [&](const AnnotationArrow& arrow) {
            add_headed_line(shapes, layout.to_page(arrow.from), layout.to_page(arrow.to), false,
                            line_width, annotation.color);
            const Vec2 middle = (arrow.from + arrow.to) / 2;
            const Vec2 normal = left_normal(arrow.from, arrow.to);
            return ShapePlacement{middle, side_along(page_vector(layout, middle, normal)), kGap};
          },
          [&](const AnnotationPoint& point) {
            shapes.points.push_back({layout.to_page(point.at), point.shape, point.size,
                                     point.fill.value_or(annotation.color), point.edge});
            return ShapePlacement{point.at, LabelSide::above_right, kGap + point.size * 0.35};
          },
          [&](const AnnotationDimension& dimension) {
            const Vec2 normal =
                left_normal(dimension.from, dimension.to) * (dimension.offset < 0 ? -1.0 : 1.0);
            const Vec2 shift = left_normal(dimension.from, dimension.to) * dimension.offset;
            const Vec2 from = layout.to_page(dimension.from + shift);
            const Vec2 to = layout.to_page(dimension.to + shift);
            if (dimension.offset != 0.0) {
              // Extension lines from just off each measured point to just past the dimension line.
              for (const Vec2& measured : {dimension.from, dimension.to}) {
                const Vec2 start = layout.to_page(measured);
                const Vec2 end = layout.to_page(measured + shift);
                const Vec2 out = unit(end - start);
                shapes.segments.push_back({start + out * 2.0, end + out * 3.0, annotation.color});
              }
            }
            add_headed_line(shapes, from, to, true, line_width, annotation.color);
            const Vec2 middle = (dimension.from + dimension.to) / 2 + shift;
            return ShapePlacement{middle, side_along(page_vector(layout, middle, normal)), kGap};
          },
          [&](const AnnotationText& text) {
            return ShapePlacement{text.at, LabelSide::center, kGap};
          },
      },
      shape);
}

}  // namespace

Result<RichText, RichTextError> parse_rich_text(std::string_view markup) {
  RunBuilder runs;
  std::size_t i = 0;
  while (i < markup.size()) {
    const char c = markup[i];
    if (c == '\\') {
      if (i + 1 >= markup.size() || kEscapable.find(markup[i + 1]) == std::string_view::npos) {
        return RichTextError{i, "'\\' escapes only _, ^, {, } and \\"};
      }
      runs.add(Script::normal, markup.substr(i + 1, 1));
      i += 2;
    } else if (c == '{' || c == '}') {
      return RichTextError{i, std::string("a '") + c + "' outside _{...} or ^{...}; write \\" + c +
                                  " for the character itself"};
    } else if (c == '_' || c == '^') {
      const Script script = c == '_' ? Script::subscript : Script::superscript;
      if (i + 1 >= markup.size()) {
        return RichTextError{i, std::string("'") + c + "' needs a character or a {group} after it"};
      }
      if (markup[i + 1] == '{') {
        auto group = read_group(markup, i + 1);
        if (!group) return group.error();
        runs.add(script, group.value().first);
        i = group.value().second;
      } else {
        const char next = markup[i + 1];
        if (next == '}' || next == '_' || next == '^' || next == '\\') {
          return RichTextError{i + 1, std::string("'") + c + "' takes one plain character or a " +
                                          "{group}; write " + c + "{...}"};
        }
        const std::size_t length = std::min(utf8_length(next), markup.size() - i - 1);
        runs.add(script, markup.substr(i + 1, length));
        i += 1 + length;
      }
    } else {
      runs.add(Script::normal, markup.substr(i, 1));
      ++i;
    }
  }
  return runs.take();
}

std::string plain_text(const RichText& text) {
  std::string plain;
  for (const TextRun& run : text) plain += run.text;
  return plain;
}

RichTextLayout layout_rich_text(const RichText& text, double size, const MeasureText& measure) {
  RichTextLayout layout;
  for (const TextRun& run : text) {
    const double run_size = run.script == Script::normal ? size : size * kScriptScale;
    const double baseline = run.script == Script::subscript     ? kSubscriptDrop * size
                            : run.script == Script::superscript ? -kSuperscriptRise * size
                                                                : 0.0;
    const TextSize measured = measure(run.text, run_size);
    layout.runs.push_back({run.text, run_size, layout.width, baseline});
    layout.width += measured.width;
    layout.ascent = std::max(layout.ascent, measured.ascent - baseline);
    layout.descent = std::max(layout.descent, measured.descent + baseline);
  }
  return layout;
}

double arrowhead_length(double line_width) { return std::max(7.0, 5.0 * line_width); }

AnnotationShapes place_annotations(const Annotations& annotations, const AxesLayout& layout,
                                   const MeasureText& measure) {
  AnnotationShapes shapes;
  for (const Annotation& annotation : annotations.items) {
    const ShapePlacement placement =
        place_shape(annotation.shape, annotation, layout, annotations.line_width, shapes);
    if (annotation.label.empty()) continue;
    PlacedLabel label{layout_rich_text(annotation.label, annotations.text_size, measure),
                      {},
                      {},
                      annotation.color};
    const Vec2 point = layout.to_page(annotation.label_at.value_or(placement.label_point));
    label.origin =
        label_origin(label.text, point, annotation.side.value_or(placement.side), placement.gap);
    label.box = {label.origin.x(), label.origin.y() - label.text.ascent, label.text.width,
                 label.text.ascent + label.text.descent};
    shapes.labels.push_back(std::move(label));
  }
  return shapes;
}

}  // namespace apfield
