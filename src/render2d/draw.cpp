#include "draw.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <variant>

#include "apfield/core/overloaded.h"
#include "apfield/figure/annotation_layout.h"

namespace apfield::detail {
namespace {

/// The font's ascent and descent at `size` pt.
TextSize font_metrics(Canvas& canvas, double size) { return canvas.measure_text({}, size); }

const Color kInk{0.15, 0.15, 0.15};
const Color kFrame{0.25, 0.25, 0.25};
const Color kSubtle{0.35, 0.35, 0.35};

void set_stroke(Canvas& canvas, const Stroke& stroke) {
  canvas.set_color(stroke.color);
  canvas.set_line_width(stroke.width);
  canvas.set_dash(stroke.dash);
}

bool visible(const Color& c) { return c.alpha > 0.0; }

/// Saves the state and clips to the frame; restores on destruction.
class FrameClip {
 public:
  FrameClip(Canvas& canvas, const Rect& frame) : canvas_(canvas) {
    canvas_.save();
    canvas_.rectangle(frame.x, frame.y, frame.width, frame.height);
    canvas_.clip();
  }
  ~FrameClip() { canvas_.restore(); }
  FrameClip(const FrameClip&) = delete;
  FrameClip& operator=(const FrameClip&) = delete;

 private:
  Canvas& canvas_;
};

Color scale_color(const ColorScale& scale, double value) {
  const double span = scale.max - scale.min;
  return color_at(scale.map, span > 0 ? (value - scale.min) / span : 0.5);
}

bool is_point(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// A colour as a pixel of an Image: premultiplied, native-endian ARGB32.
std::uint32_t argb32(const Color& c) {
  auto channel = [](double x) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255));
  };
  const double alpha = std::clamp(c.alpha, 0.0, 1.0);
  return channel(alpha) << 24 | channel(c.red * alpha) << 16 | channel(c.green * alpha) << 8 |
         channel(c.blue * alpha);
}

// Whether a layer has an image to draw.
bool draws_image(const Heatmap& map) { return map.columns > 0 && map.rows > 0; }
bool draws_image(const Picture& picture) { return picture.width > 0 && picture.height > 0; }
bool draws_image(const CategoryMap& map) {
  return map.columns > 0 && map.rows > 0 && map.spacing > 0 && is_point(map.origin) &&
         map.cells.size() >=
             static_cast<std::size_t>(map.columns) * static_cast<std::size_t>(map.rows);
}

/// Fills a grid's cells with `image` (one pixel a cell, rows from the top), clipped to the frame.
void paint_cells(Canvas& canvas, const Image& image, const Vec2& origin, double spacing,
                 const AxesLayout& layout, ImageFilter filter) {
  const int rows = image.height;
  const Vec2 top_left = layout.to_page(origin + Vec2(-spacing / 2, spacing * (rows - 0.5)));
  const double cell_width = layout.to_page_length(spacing);
  const double cell_height = spacing * layout.frame.height / (layout.y_max - layout.y_min);
  FrameClip clip(canvas, layout.frame);
  canvas.draw_image(image, top_left.x(), top_left.y(), cell_width, cell_height, filter,
                    ImageExtend::pad);
}

// --- layers -------------------------------------------------------------------------------

void draw_heatmap(Canvas& canvas, const Heatmap& map, const AxesLayout& layout) {
  if (!draws_image(map)) return;
  Image image(map.columns, map.rows);
  for (int j = 0; j < map.rows; ++j) {
    // Image rows run top-down; the heat map's rows bottom-up.
    std::uint32_t* row = image.row(map.rows - 1 - j);
    for (int i = 0; i < map.columns; ++i) {
      const double value =
          map.values[static_cast<std::size_t>(j) * static_cast<std::size_t>(map.columns) +
                     static_cast<std::size_t>(i)];
      if (!std::isfinite(value)) {
        row[i] = 0;
        continue;
      }
      const Color c = scale_color(map.scale, value);
      auto channel = [](double x) {
        return static_cast<std::uint32_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255));
      };
      row[i] = 0xff000000u | channel(c.red) << 16 | channel(c.green) << 8 | channel(c.blue);
    }
  }
  paint_cells(canvas, image, map.origin, map.spacing, layout, ImageFilter::bilinear);
}

/// One pixel a cell, scaled up without smoothing: crisp cells, no seams between them (as
/// rectangles would have), and one small image in SVG and PDF however many cells there are.
void draw_category_map(Canvas& canvas, const CategoryMap& map, const AxesLayout& layout) {
  if (!draws_image(map)) return;
  std::array<std::uint32_t, 256> palette{};  // transparent unless a category says otherwise
  for (std::size_t k = 0; k < map.categories.size() && k < kNoCategory; ++k)
    palette[k] = argb32(map.categories[k].color);
  Image image(map.columns, map.rows);
  const auto columns = static_cast<std::size_t>(map.columns);
  for (int j = 0; j < map.rows; ++j) {
    // Image rows run top-down; the map's rows bottom-up.
    std::uint32_t* row = image.row(map.rows - 1 - j);
    const std::uint8_t* cells = map.cells.data() + static_cast<std::size_t>(j) * columns;
    for (std::size_t i = 0; i < columns; ++i) row[i] = palette[cells[i]];
  }
  paint_cells(canvas, image, map.origin, map.spacing, layout, ImageFilter::nearest);
}

/// Adds one arrow's shaft (to the current path) and returns its head triangle's points.
void add_arrow(Canvas& canvas, const Vec2& center, const Vec2& direction, double length,
               std::vector<std::array<Vec2, 3>>& heads) {
  const double head_length = 0.38 * length;
  const double head_half_width = 0.17 * length;
  const Vec2 tail = center - direction * (length / 2);
  const Vec2 tip = center + direction * (length / 2);
  const Vec2 base = tip - direction * head_length;
  const Vec2 normal{-direction.y(), direction.x()};
  canvas.move_to(tail.x(), tail.y());
  canvas.line_to(base.x(), base.y());
  heads.push_back({tip, base + normal * head_half_width, base - normal * head_half_width});
}

/// Draws arrows in one colour: all shafts as one stroke, all heads as one fill (fast in every
/// backend, and small in SVG and PDF).
void draw_arrow_batch(Canvas& canvas, const std::vector<std::pair<Vec2, Vec2>>& arrows,
                      double length, const Color& color) {
  if (arrows.empty()) return;
  std::vector<std::array<Vec2, 3>> heads;
  heads.reserve(arrows.size());
  canvas.new_path();
  for (const auto& [center, direction] : arrows)
    add_arrow(canvas, center, direction, length, heads);
  canvas.set_color(color);
  canvas.set_line_width(std::max(0.5, 0.09 * length));
  canvas.set_line_cap(LineCap::butt);
  canvas.stroke();
  for (const auto& head : heads) {
    canvas.move_to(head[0].x(), head[0].y());
    canvas.line_to(head[1].x(), head[1].y());
    canvas.line_to(head[2].x(), head[2].y());
    canvas.close_path();
  }
  canvas.fill();
}

/// A data direction as drawn on the page (y flips; unequal axis scales stretch it), unit length.
Vec2 page_direction(const AxesLayout& layout, const Vec2& direction) {
  const double sx = layout.frame.width / (layout.x_max - layout.x_min);
  const double sy = layout.frame.height / (layout.y_max - layout.y_min);
  const Vec2 page{direction.x() * sx, -direction.y() * sy};
  const double norm = page.norm();
  return norm > 0 ? Vec2(page / norm) : Vec2::Zero();
}

void draw_quiver(Canvas& canvas, const Quiver& quiver, const AxesLayout& layout) {
  const double length = layout.to_page_length(quiver.length);
  const bool colored = quiver.scale && quiver.values.size() == quiver.positions.size();
  // Arrows coloured by value are batched by colour, in 64 bins of the scale.
  std::map<int, std::vector<std::pair<Vec2, Vec2>>> batches;
  for (std::size_t i = 0; i < quiver.positions.size(); ++i) {
    const Vec2 direction = page_direction(layout, quiver.directions[i]);
    if (direction == Vec2::Zero()) continue;
    int bin = 0;
    if (colored) {
      const double span = quiver.scale->max - quiver.scale->min;
      const double t = span > 0 ? (quiver.values[i] - quiver.scale->min) / span : 0.5;
      bin = static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * 63));
    }
    batches[bin].push_back({layout.to_page(quiver.positions[i]), direction});
  }
  FrameClip clip(canvas, layout.frame);
  // Arrows are a few pixels across: 4 x 4 coverage sampling draws them as cleanly as Cairo's
  // 256 x 15 default at a quarter of the cost (the quiver was most of a figure's drawing time).
  canvas.set_antialias(Antialias::fast);
  // Chunks of a few hundred arrows: Cairo's rasteriser then reuses its memory from chunk to
  // chunk instead of building one polygon of every arrow (a cold figure's page faults, measured).
  constexpr std::size_t kChunk = 256;
  for (const auto& [bin, arrows] : batches) {
    const Color color = colored ? color_at(quiver.scale->map, bin / 63.0) : quiver.color;
    for (std::size_t start = 0; start < arrows.size(); start += kChunk) {
      const auto first = arrows.begin() + static_cast<std::ptrdiff_t>(start);
      const auto last =
          arrows.begin() + static_cast<std::ptrdiff_t>(std::min(start + kChunk, arrows.size()));
      draw_arrow_batch(canvas, {first, last}, length, color);
    }
  }
}

void draw_lines(Canvas& canvas, const Lines& lines, const AxesLayout& layout) {
  FrameClip clip(canvas, layout.frame);
  canvas.set_line_join(LineJoin::round);
  canvas.set_line_cap(LineCap::round);
  for (const auto& polyline : lines.polylines) {
    if (polyline.size() < 2) continue;
    canvas.new_path();
    for (const Vec2& p : polyline) {
      const Vec2 page = layout.to_page(p);
      canvas.line_to(page.x(), page.y());
    }
    if (lines.closed) {
      canvas.close_path();
      if (visible(lines.fill)) {
        canvas.set_color(lines.fill);
        canvas.fill_preserve();
      }
    }
    set_stroke(canvas, lines.stroke);
    if (lines.stroke.width > 0) canvas.stroke();
    canvas.new_path();
  }
}

/// The path's casing, when it has one: its whole polyline in the wider light stroke, under it.
void draw_path_casing(Canvas& canvas, const Path& path, const AxesLayout& layout) {
  if (!path.casing) return;
  canvas.new_path();
  for (const Vec2& p : path.points) {
    const Vec2 page = layout.to_page(p);
    canvas.line_to(page.x(), page.y());
  }
  set_stroke(canvas, *path.casing);
  canvas.stroke();
}

void draw_path(Canvas& canvas, const Path& path, const AxesLayout& layout) {
  if (path.points.size() < 2) return;
  FrameClip clip(canvas, layout.frame);
  canvas.set_line_join(LineJoin::round);
  canvas.set_line_cap(LineCap::round);
  draw_path_casing(canvas, path, layout);
  canvas.set_line_width(path.stroke.width);
  if (path.scale && path.values.size() == path.points.size()) {
    for (std::size_t k = 1; k < path.points.size(); ++k) {
      const Vec2 a = layout.to_page(path.points[k - 1]);
      const Vec2 b = layout.to_page(path.points[k]);
      canvas.set_color(scale_color(*path.scale, (path.values[k - 1] + path.values[k]) / 2));
      canvas.move_to(a.x(), a.y());
      canvas.line_to(b.x(), b.y());
      canvas.stroke();
    }
    return;
  }
  canvas.new_path();
  for (const Vec2& p : path.points) {
    const Vec2 page = layout.to_page(p);
    canvas.line_to(page.x(), page.y());
  }
  canvas.set_color(path.stroke.color);
  canvas.stroke();
}

/// One stroke of the whole polyline, so that a translucent band is as light where it crosses
/// itself as elsewhere; its width is a length in data units, scaled to the page as the axes are.
void draw_band(Canvas& canvas, const Band& band, const AxesLayout& layout) {
  if (band.points.size() < 2 || !(band.width > 0)) return;
  FrameClip clip(canvas, layout.frame);
  canvas.set_line_join(LineJoin::round);
  canvas.set_line_cap(LineCap::round);
  canvas.new_path();
  for (const Vec2& p : band.points) {
    const Vec2 page = layout.to_page(p);
    canvas.line_to(page.x(), page.y());
  }
  set_stroke(canvas, {band.color, layout.to_page_length(band.width)});
  canvas.stroke();
}

void draw_discs(Canvas& canvas, const Discs& discs, const AxesLayout& layout) {
  FrameClip clip(canvas, layout.frame);
  for (std::size_t i = 0; i < discs.centers.size(); ++i) {
    const Vec2 center = layout.to_page(discs.centers[i]);
    canvas.new_path();
    canvas.arc(center.x(), center.y(), layout.to_page_length(discs.radii[i]), 0,
               2 * std::numbers::pi);
    canvas.set_color(discs.fill);
    canvas.fill_preserve();
    set_stroke(canvas, discs.edge);
    if (discs.edge.width > 0) canvas.stroke();
    canvas.new_path();
  }
}

/// Adds a marker's outline centred at (x, y), `size` pt across, to the current path.
void add_marker(Canvas& canvas, MarkerShape shape, double x, double y, double size) {
  const double r = size / 2;
  canvas.new_sub_path();
  switch (shape) {
    case MarkerShape::circle:
      canvas.arc(x, y, r, 0, 2 * std::numbers::pi);
      break;
    case MarkerShape::square:
      canvas.rectangle(x - r * 0.89, y - r * 0.89, 1.78 * r, 1.78 * r);
      break;
    case MarkerShape::diamond:
      canvas.move_to(x, y - r * 1.2);
      canvas.line_to(x + r * 0.9, y);
      canvas.line_to(x, y + r * 1.2);
      canvas.line_to(x - r * 0.9, y);
      canvas.close_path();
      break;
    case MarkerShape::triangle:
      canvas.move_to(x, y - r * 1.15);
      canvas.line_to(x + r, y + r * 0.75);
      canvas.line_to(x - r, y + r * 0.75);
      canvas.close_path();
      break;
    case MarkerShape::triangle_down:
      canvas.move_to(x, y + r * 1.15);
      canvas.line_to(x + r, y - r * 0.75);
      canvas.line_to(x - r, y - r * 0.75);
      canvas.close_path();
      break;
    case MarkerShape::star:
      for (int k = 0; k < 10; ++k) {
        const double angle = -std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const double radius = k % 2 == 0 ? r * 1.25 : r * 0.5;
        canvas.line_to(x + radius * std::cos(angle), y + radius * std::sin(angle));
      }
      canvas.close_path();
      break;
    case MarkerShape::cross:
      canvas.move_to(x - r, y - r);
      canvas.line_to(x + r, y + r);
      canvas.move_to(x + r, y - r);
      canvas.line_to(x - r, y + r);
      break;
  }
}

void draw_marker(Canvas& canvas, MarkerShape shape, double x, double y, double size,
                 const Color& fill, const Stroke& edge) {
  canvas.new_path();
  add_marker(canvas, shape, x, y, size);
  if (shape == MarkerShape::cross) {
    // A cross has no inside to fill: its strokes are drawn in the fill colour over strokes of the
    // edge colour, and those over a light halo, so that it reads on white and on a dark heat map.
    const double core = std::max(1.5, edge.width);
    const double outline = edge.width > 0 ? core + 2.0 * edge.width : core;
    canvas.set_line_cap(LineCap::round);
    canvas.set_color(palette::kMarkHalo);
    canvas.set_line_width(outline + 2.0);
    canvas.stroke_preserve();
    if (edge.width > 0) {
      canvas.set_color(edge.color);
      canvas.set_line_width(outline);
      canvas.stroke_preserve();
    }
    canvas.set_color(fill);
    canvas.set_line_width(core);
    canvas.stroke();
    canvas.set_line_cap(LineCap::butt);
    return;
  }
  canvas.set_color(fill);
  canvas.fill_preserve();
  set_stroke(canvas, edge);
  if (edge.width > 0) canvas.stroke();
  canvas.new_path();
}

void draw_markers(Canvas& canvas, const Markers& markers, const AxesLayout& layout) {
  canvas.set_line_join(LineJoin::miter);
  for (const Vec2& p : markers.positions) {
    const Vec2 page = layout.to_page(p);
    draw_marker(canvas, markers.shape, page.x(), page.y(), markers.size, markers.fill,
                markers.edge);
  }
}

/// A series' marker: filled, edged in the line's colour when the fill differs from it.
void draw_series_marker(Canvas& canvas, const Series& series, double x, double y, double size) {
  const Color fill = series.marker_fill.value_or(series.stroke.color);
  const Stroke edge{series.stroke.color, fill == series.stroke.color ? 0.0 : 0.8};
  draw_marker(canvas, series.marker, x, y, size, fill, edge);
}

void draw_series(Canvas& canvas, const Series& series, const AxesLayout& layout) {
  canvas.save();
  {
    FrameClip clip(canvas, layout.frame);
    canvas.set_line_join(LineJoin::round);
    canvas.set_line_cap(LineCap::round);
    canvas.new_path();
    bool drawing = false;  // a missing value lifts the pen
    for (const Vec2& p : series.points) {
      if (!is_point(p)) {
        drawing = false;
        continue;
      }
      const Vec2 page = layout.to_page(p);
      if (drawing) {
        canvas.line_to(page.x(), page.y());
      } else {
        canvas.move_to(page.x(), page.y());
      }
      drawing = true;
    }
    set_stroke(canvas, series.stroke);
    if (series.stroke.width > 0) canvas.stroke();
    canvas.new_path();
  }
  // Markers are not clipped, so that one on the frame's edge shows whole; those whose point lies
  // outside the frame are left out.
  canvas.set_line_join(LineJoin::miter);
  const Rect& f = layout.frame;
  for (const Vec2& p : series.points) {
    if (!is_point(p) || series.marker_size <= 0) continue;
    const Vec2 page = layout.to_page(p);
    if (!f.contains({page.x(), page.y(), 0.0, 0.0})) continue;
    draw_series_marker(canvas, series, page.x(), page.y(), series.marker_size);
  }
  canvas.restore();
}

/// Straight RGBA rows as premultiplied ARGB32, scaled into the frame.
void draw_picture(Canvas& canvas, const Picture& picture, const AxesLayout& layout) {
  if (!draws_image(picture)) return;
  Image image(picture.width, picture.height);
  for (int y = 0; y < picture.height; ++y) {
    std::uint32_t* row = image.row(y);
    for (int x = 0; x < picture.width; ++x) {
      const std::uint8_t* p =
          picture.rgba.data() +
          4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(picture.width) +
               static_cast<std::size_t>(x));
      const std::uint32_t a = p[3];
      auto premultiplied = [a](std::uint32_t c) { return (c * a + 127) / 255; };
      row[x] = a << 24 | premultiplied(p[0]) << 16 | premultiplied(p[1]) << 8 | premultiplied(p[2]);
    }
  }
  canvas.draw_image(image, layout.frame.x, layout.frame.y, layout.frame.width / picture.width,
                    layout.frame.height / picture.height, ImageFilter::good, ImageExtend::none);
}

void draw_texts(Canvas& canvas, const Texts& texts, const AxesLayout& layout) {
  const TextSize extents = font_metrics(canvas, texts.size);
  for (std::size_t i = 0; i < texts.positions.size() && i < texts.texts.size(); ++i) {
    const Vec2 page = layout.to_page(texts.positions[i]);
    const TextAnchor anchor = i < texts.anchors.size() ? texts.anchors[i] : TextAnchor::center;
    const Align align = anchor == TextAnchor::left    ? Align::left
                        : anchor == TextAnchor::right ? Align::right
                                                      : Align::center;
    draw_text(canvas, texts.texts[i], texts.size, page.x(),
              page.y() + (extents.ascent - extents.descent) / 2, align, texts.color);
  }
}

// --- annotations -----------------------------------------------------------------------

/// A label's runs, each at its own size and baseline.
void draw_rich_label(Canvas& canvas, const PlacedLabel& label) {
  for (const PlacedRun& run : label.text.runs) {
    draw_text(canvas, run.text, run.size, label.origin.x() + run.x, label.origin.y() + run.baseline,
              Align::left, label.color);
  }
}

void draw_annotations(Canvas& canvas, const Annotations& annotations, const AxesLayout& layout) {
  const AnnotationShapes shapes = place_annotations(
      annotations, layout,
      [&canvas](const std::string& text, double size) { return canvas.measure_text(text, size); });
  FrameClip clip(canvas, layout.frame);
  canvas.set_line_width(annotations.line_width);
  canvas.set_line_cap(LineCap::butt);
  canvas.set_dash({});
  for (const PlacedSegment& segment : shapes.segments) {
    canvas.new_path();
    canvas.move_to(segment.from.x(), segment.from.y());
    canvas.line_to(segment.to.x(), segment.to.y());
    canvas.set_color(segment.color);
    canvas.stroke();
  }
  for (const PlacedHead& head : shapes.heads) {
    canvas.new_path();
    canvas.move_to(head.corners[0].x(), head.corners[0].y());
    canvas.line_to(head.corners[1].x(), head.corners[1].y());
    canvas.line_to(head.corners[2].x(), head.corners[2].y());
    canvas.close_path();
    canvas.set_color(head.color);
    canvas.fill();
  }
  canvas.set_line_join(LineJoin::miter);
  for (const PlacedPoint& point : shapes.points) {
    draw_marker(canvas, point.shape, point.center.x(), point.center.y(), point.size, point.fill,
                point.edge);
  }
  for (const PlacedLabel& label : shapes.labels) draw_rich_label(canvas, label);
}

}  // namespace

void draw_layer(Canvas& canvas, const Layer& layer, const AxesLayout& layout) {
  std::visit(
      overloaded{
          [&](const Texts& texts) { draw_texts(canvas, texts, layout); },
          [&](const Heatmap& map) { draw_heatmap(canvas, map, layout); },
          [&](const Quiver& quiver) { draw_quiver(canvas, quiver, layout); },
          [&](const Lines& lines) { draw_lines(canvas, lines, layout); },
          [&](const Discs& discs) { draw_discs(canvas, discs, layout); },
          [&](const Path& path) { draw_path(canvas, path, layout); },
          [&](const Markers& markers) { draw_markers(canvas, markers, layout); },
          [&](const Picture& picture) { draw_picture(canvas, picture, layout); },
          [&](const CategoryMap& map) { draw_category_map(canvas, map, layout); },
          [&](const Series& series) { draw_series(canvas, series, layout); },
          [&](const Annotations& annotations) { draw_annotations(canvas, annotations, layout); },
          [&](const Band& band) { draw_band(canvas, band, layout); },
      },
      layer);
}

namespace {

// --- axes furniture -----------------------------------------------------------------------

/// The baseline that centres text of `size` pt on height y.
double centred_baseline(Canvas& canvas, double size, double y) {
  const TextSize extents = font_metrics(canvas, size);
  return y + (extents.ascent - extents.descent) / 2;
}

void draw_ticks(Canvas& canvas, const AxesLayout& layout, double size) {
  const Rect& f = layout.frame;
  canvas.set_color(kFrame);
  canvas.set_line_width(0.8);
  const TextSize extents = font_metrics(canvas, size);
  for (std::size_t i = 0; i < layout.x_ticks.values.size(); ++i) {
    const double x = layout.to_page({layout.x_ticks.values[i], layout.y_min}).x();
    canvas.move_to(x, f.bottom());
    canvas.line_to(x, f.bottom() + layout.spacing.tick_length);
    canvas.stroke();
    draw_text(
        canvas, layout.x_ticks.labels[i], size, x,
        f.bottom() + layout.spacing.tick_length + layout.spacing.tick_label_gap + extents.ascent,
        Align::center, kInk);
  }
  for (std::size_t i = 0; i < layout.y_ticks.values.size(); ++i) {
    const double y = layout.to_page({layout.x_min, layout.y_ticks.values[i]}).y();
    canvas.set_color(kFrame);
    canvas.move_to(f.x, y);
    canvas.line_to(f.x - layout.spacing.tick_length, y);
    canvas.stroke();
    draw_text(canvas, layout.y_ticks.labels[i], size,
              f.x - layout.spacing.tick_length - layout.spacing.tick_label_gap,
              centred_baseline(canvas, size, y), Align::right, kInk);
  }
}

void draw_axis_labels(Canvas& canvas, const Axes& axes, const AxesLayout& layout,
                      const Typography& type) {
  const Rect& f = layout.frame;
  if (!axes.x.label.empty()) {
    const TextSize label = font_metrics(canvas, type.axis_label);
    const double baseline = layout.extent.bottom() - label.descent;
    draw_text(canvas, axes.x.label, type.axis_label, f.x + f.width / 2, baseline, Align::center,
              kInk);
  }
  if (!axes.y.label.empty()) {
    const TextSize label = font_metrics(canvas, type.axis_label);
    const double baseline = layout.extent.x + label.ascent;
    draw_text(canvas, axes.y.label, type.axis_label, baseline, f.y + f.height / 2, Align::center,
              kInk, -std::numbers::pi / 2);
  }
}

/// A triangle beyond each clipped end of the bar, in the colour of that end: values lie beyond it.
void draw_colorbar_extensions(Canvas& canvas, const ColorScale& scale, const Rect& bar,
                              double triangle_height) {
  canvas.set_line_join(LineJoin::miter);
  auto triangle = [&](double base, double tip, const Color& color) {
    canvas.new_path();
    canvas.move_to(bar.x, base);
    canvas.line_to(bar.x + bar.width / 2, tip);
    canvas.line_to(bar.right(), base);
    canvas.close_path();
    canvas.set_color(color);
    canvas.fill_preserve();
    canvas.set_color(kFrame);
    canvas.set_line_width(0.8);
    canvas.stroke();
  };
  if (scale.clipped_high) triangle(bar.y, bar.y - triangle_height, color_at(scale.map, 1.0));
  if (scale.clipped_low) {
    triangle(bar.bottom(), bar.bottom() + triangle_height, color_at(scale.map, 0.0));
  }
}

void draw_colorbar(Canvas& canvas, const ColorScale& scale, const AxesLayout& layout,
                   const Typography& type) {
  const Rect& bar = *layout.colorbar;
  draw_colorbar_extensions(canvas, scale, bar, layout.spacing.colorbar_triangle);
  std::array<ColorStop, 33> stops;
  for (std::size_t k = 0; k < stops.size(); ++k) {
    const double offset = static_cast<double>(k) / 32.0;
    const Color c = color_at(scale.map, offset);
    stops[k] = {offset, {c.red, c.green, c.blue}};
  }
  canvas.rectangle(bar.x, bar.y, bar.width, bar.height);
  canvas.set_linear_gradient(0, bar.bottom(), 0, bar.y, stops);
  canvas.fill();
  canvas.set_color(kFrame);
  canvas.set_line_width(0.8);
  canvas.rectangle(bar.x, bar.y, bar.width, bar.height);
  canvas.stroke();
  double widest = 0.0;
  for (std::size_t i = 0; i < layout.colorbar_ticks.values.size(); ++i) {
    const double t = (layout.colorbar_ticks.values[i] - layout.colorbar_min) /
                     (layout.colorbar_max - layout.colorbar_min);
    const double y = bar.bottom() - t * bar.height;
    canvas.set_color(kFrame);
    canvas.move_to(bar.right(), y);
    canvas.line_to(bar.right() + layout.spacing.tick_length, y);
    canvas.stroke();
    widest = std::max(widest,
                      canvas.measure_text(layout.colorbar_ticks.labels[i], type.tick_label).width);
    draw_text(canvas, layout.colorbar_ticks.labels[i], type.tick_label,
              bar.right() + layout.spacing.tick_length + layout.spacing.tick_label_gap,
              centred_baseline(canvas, type.tick_label, y), Align::left, kInk);
  }
  // Turned a quarter clockwise, a line's top faces away from the bar: the last line is drawn
  // nearest the bar, so that a reader who turns the page reads the first line first.
  const TextSize line = font_metrics(canvas, type.axis_label);
  double x = bar.right() + layout.spacing.tick_length + layout.spacing.tick_label_gap + widest +
             layout.spacing.label_gap + line.descent;
  for (auto text = layout.colorbar_label.rbegin(); text != layout.colorbar_label.rend(); ++text) {
    draw_text(canvas, *text, type.axis_label, x, bar.y + bar.height / 2, Align::center, kInk,
              std::numbers::pi / 2);
    x += line.height();
  }
}

}  // namespace

void draw_heading(Canvas& canvas, const std::string& title, const std::string& letter,
                  const AxesLayout& layout, double size) {
  const std::string heading = letter.empty()  ? title
                              : title.empty() ? letter
                                              : letter + "  " + title;
  if (heading.empty()) return;
  const double advance = canvas.measure_text(heading, size).width;
  const Rect& f = layout.frame;
  const double x = letter.empty() ? f.x + f.width / 2 : std::max(layout.extent.x, f.x - 2.0);
  // A lettered heading starts at the frame's left and must end within the panel's extent.
  const double available =
      letter.empty() ? std::max(f.width, layout.extent.width * 0.98) : layout.extent.right() - x;
  const double fitted = advance > available ? size * available / advance : size;
  draw_text(canvas, heading, fitted, x, f.y - layout.spacing.label_gap,
            letter.empty() ? Align::center : Align::left, kInk);
}

namespace {

// --- inset -----------------------------------------------------------------------------

/// The magnified region's outline and its connectors on the axes, then the inset's box: white,
/// the axes' layers over the region clipped to it, and a frame.
void draw_inset(Canvas& canvas, const Axes& axes, const AxesLayout& layout) {
  const InsetLayout& inset = *layout.inset;
  canvas.save();
  canvas.set_dash({});
  canvas.set_color(kFrame);
  canvas.set_line_width(0.8);
  canvas.rectangle(inset.outline.x, inset.outline.y, inset.outline.width, inset.outline.height);
  canvas.stroke();
  canvas.set_line_width(0.6);
  for (const auto& [from, to] : inset.connectors) {
    canvas.move_to(from.x(), from.y());
    canvas.line_to(to.x(), to.y());
  }
  canvas.stroke();
  {
    FrameClip clip(canvas, inset.box);
    canvas.rectangle(inset.box.x, inset.box.y, inset.box.width, inset.box.height);
    canvas.set_color({1, 1, 1});
    canvas.fill();
    const AxesLayout view = inset_view(layout);
    for (const Layer& layer : inset_layers(axes.layers, inset_magnification(layout)))
      draw_layer(canvas, layer, view);
  }
  canvas.set_color(kFrame);
  canvas.set_line_width(0.9);
  canvas.rectangle(inset.box.x, inset.box.y, inset.box.width, inset.box.height);
  canvas.stroke();
  canvas.restore();
}

void draw_axes(Canvas& canvas, const Axes& axes, const AxesLayout& layout, const Typography& type,
               const std::string& letter) {
  const Rect& f = layout.frame;
  canvas.rectangle(f.x, f.y, f.width, f.height);
  canvas.set_color({1, 1, 1});
  canvas.fill();
  for (const Layer& layer : axes.layers) draw_layer(canvas, layer, layout);
  if (layout.inset) draw_inset(canvas, axes, layout);
  if (axes.decorations) {
    canvas.set_color(kFrame);
    canvas.set_line_width(0.9);
    canvas.rectangle(f.x, f.y, f.width, f.height);
    canvas.stroke();
    draw_ticks(canvas, layout, type.tick_label);
    draw_axis_labels(canvas, axes, layout, type);
  }
  if (axes.colorbar && layout.colorbar) draw_colorbar(canvas, *axes.colorbar, layout, type);
  draw_heading(canvas, axes.title, letter, layout, type.panel_title);
}

// --- legend -------------------------------------------------------------------------------

/// Draws an item's symbol `w` pt wide; the screen's, 24 pt wide, is the unit of its sizes.
void draw_legend_symbol(Canvas& canvas, const LegendItem& item, double x, double y, double w) {
  const double u = w / Spacing{}.legend_symbol_width;
  switch (item.symbol) {
    case LegendSymbol::line:
      set_stroke(canvas, item.stroke);
      canvas.set_line_cap(LineCap::round);
      canvas.move_to(x + 2 * u, y);
      canvas.line_to(x + w - 2 * u, y);
      canvas.stroke();
      break;
    case LegendSymbol::arrow: {
      draw_arrow_batch(canvas, {{Vec2(x + w / 2, y), Vec2(1, 0)}}, w * 0.7, item.stroke.color);
      break;
    }
    case LegendSymbol::marker:
      draw_marker(canvas, item.shape, x + w / 2, y, item.marker_size, item.fill, item.stroke);
      break;
    case LegendSymbol::disc:
      draw_marker(canvas, MarkerShape::circle, x + w / 2, y, 10.0 * u, item.fill, item.stroke);
      break;
    case LegendSymbol::pose:
      // The pose glyph of figure_builder.cpp, pointing right.
      canvas.new_path();
      canvas.move_to(x + w / 2 + 7.0 * u, y);
      canvas.line_to(x + w / 2 + 1.6 * u, y - 4.1 * u);
      canvas.line_to(x + w / 2 - 4.9 * u, y - 4.1 * u);
      canvas.line_to(x + w / 2 - 4.9 * u, y + 4.1 * u);
      canvas.line_to(x + w / 2 + 1.6 * u, y + 4.1 * u);
      canvas.close_path();
      canvas.set_color(item.fill);
      canvas.fill_preserve();
      set_stroke(canvas, item.stroke);
      canvas.stroke();
      break;
    case LegendSymbol::outline:
      canvas.new_path();
      canvas.arc(x + w / 2, y, 5.0 * u, 0, 2 * std::numbers::pi);
      if (visible(item.fill)) {
        canvas.set_color(item.fill);
        canvas.fill_preserve();
      }
      set_stroke(canvas, item.stroke);
      canvas.stroke();
      break;
    case LegendSymbol::patch:
      canvas.new_path();
      canvas.rectangle(x + w / 2 - 8.0 * u, y - 5.0 * u, 16.0 * u, 10.0 * u);
      canvas.set_color(item.fill);
      canvas.fill_preserve();
      set_stroke(canvas, item.stroke);
      canvas.set_line_join(LineJoin::miter);
      canvas.stroke();
      break;
    case LegendSymbol::series: {
      set_stroke(canvas, item.stroke);
      canvas.set_line_cap(LineCap::round);
      canvas.move_to(x + 2 * u, y);
      canvas.line_to(x + w - 2 * u, y);
      if (item.stroke.width > 0) canvas.stroke();
      canvas.new_path();
      const Series marker{
          .stroke = {item.stroke.color}, .marker = item.shape, .marker_fill = item.fill};
      canvas.set_line_join(LineJoin::miter);
      if (item.marker_size > 0) draw_series_marker(canvas, marker, x + w / 2, y, item.marker_size);
      break;
    }
  }
}

void draw_legend(Canvas& canvas, const FigureLayout& layout) {
  if (!layout.legend || layout.legend_items.empty()) return;
  const Rect& box = *layout.legend;
  canvas.rectangle(box.x, box.y, box.width, box.height);
  canvas.set_color({1, 1, 1, 0.92});
  canvas.fill_preserve();
  canvas.set_color({0.6, 0.6, 0.6});
  canvas.set_line_width(0.7);
  canvas.stroke();
  for (std::size_t i = 0; i < layout.legend_items.size(); ++i) {
    const Vec2& anchor = layout.legend_anchors[i];
    draw_legend_symbol(canvas, layout.legend_items[i], anchor.x(), anchor.y(),
                       layout.spacing.legend_symbol_width);
    draw_text(canvas, layout.legend_items[i].label, layout.typography.legend,
              anchor.x() + layout.spacing.legend_symbol_width + layout.spacing.legend_padding,
              centred_baseline(canvas, layout.typography.legend, anchor.y()), Align::left, kInk);
  }
}

}  // namespace

std::string panel_letter(std::size_t index) {
  return "(" + std::string(1, static_cast<char>('a' + static_cast<int>(index % 26))) + ")";
}

void draw_text(Canvas& canvas, const std::string& text, double size, double x, double y,
               Align align, const Color& color, double angle) {
  if (text.empty()) return;
  canvas.save();
  canvas.set_color(color);
  canvas.show_text(text, size, x, y, align, angle);
  canvas.restore();
}

void draw_figure(Canvas& canvas, const Figure& figure, const FigureLayout& layout) {
  canvas.rectangle(0, 0, figure.width, figure.height);
  canvas.set_color({1, 1, 1});
  canvas.fill();
  const Typography& type = layout.typography;
  if (layout.title_baseline) {
    draw_text(canvas, figure.title, type.title, figure.width / 2, *layout.title_baseline,
              Align::center, kInk);
  }
  if (layout.subtitle_baseline) {
    draw_text(canvas, figure.subtitle, type.subtitle, figure.width / 2, *layout.subtitle_baseline,
              Align::center, kSubtle);
  }
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    draw_axes(canvas, figure.panels[i], layout.panels[i], type,
              figure.panel_letters ? panel_letter(i) : std::string());
  }
  draw_legend(canvas, layout);
}

}  // namespace apfield::detail
