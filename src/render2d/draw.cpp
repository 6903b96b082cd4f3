#include "draw.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <variant>

#include "font.h"

#include "apfield/core/overloaded.h"

namespace apfield::detail {
namespace {

const Color kInk{0.15, 0.15, 0.15};
const Color kFrame{0.25, 0.25, 0.25};
const Color kSubtle{0.35, 0.35, 0.35};

void set_color(cairo_t* cr, const Color& c) {
  cairo_set_source_rgba(cr, c.red, c.green, c.blue, c.alpha);
}

void set_stroke(cairo_t* cr, const Stroke& stroke) {
  set_color(cr, stroke.color);
  cairo_set_line_width(cr, stroke.width);
  cairo_set_dash(cr, stroke.dash.data(), static_cast<int>(stroke.dash.size()), 0.0);
}

bool visible(const Color& c) { return c.alpha > 0.0; }

/// Saves the state and clips to the frame; restores on destruction.
class FrameClip {
 public:
  FrameClip(cairo_t* cr, const Rect& frame) : cr_(cr) {
    cairo_save(cr_);
    cairo_rectangle(cr_, frame.x, frame.y, frame.width, frame.height);
    cairo_clip(cr_);
  }
  ~FrameClip() { cairo_restore(cr_); }
  FrameClip(const FrameClip&) = delete;
  FrameClip& operator=(const FrameClip&) = delete;

 private:
  cairo_t* cr_;
};

Color scale_color(const ColorScale& scale, double value) {
  const double span = scale.max - scale.min;
  return color_at(scale.map, span > 0 ? (value - scale.min) / span : 0.5);
}

bool is_point(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// A colour as a pixel of Cairo's ARGB32 image surfaces: premultiplied, native-endian.
std::uint32_t argb32(const Color& c) {
  auto channel = [](double x) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255));
  };
  const double alpha = std::clamp(c.alpha, 0.0, 1.0);
  return channel(alpha) << 24 | channel(c.red * alpha) << 16 | channel(c.green * alpha) << 8 |
         channel(c.blue * alpha);
}

// Which layers draw an image: the drawing functions and crisp_images() must agree.
bool draws_image(const Heatmap& map) { return map.columns > 0 && map.rows > 0; }
bool draws_image(const Picture& picture) { return picture.width > 0 && picture.height > 0; }
bool draws_image(const CategoryMap& map) {
  return map.columns > 0 && map.rows > 0 && map.spacing > 0 && is_point(map.origin) &&
         map.cells.size() >=
             static_cast<std::size_t>(map.columns) * static_cast<std::size_t>(map.rows);
}

/// Whether a layer puts an image on the page, and if so how the image is scaled.
enum class ImageSmoothing { no_image, smoothed, crisp };

ImageSmoothing image_smoothing(const Layer& layer) {
  auto image = [](bool drawn, ImageSmoothing smoothing) {
    return drawn ? smoothing : ImageSmoothing::no_image;
  };
  return std::visit(
      overloaded{
          [&](const Heatmap& map) { return image(draws_image(map), ImageSmoothing::smoothed); },
          [&](const Picture& picture) {
            return image(draws_image(picture), ImageSmoothing::smoothed);
          },
          [&](const CategoryMap& map) { return image(draws_image(map), ImageSmoothing::crisp); },
          [](const Quiver&) { return ImageSmoothing::no_image; },
          [](const Lines&) { return ImageSmoothing::no_image; },
          [](const Discs&) { return ImageSmoothing::no_image; },
          [](const Path&) { return ImageSmoothing::no_image; },
          [](const Markers&) { return ImageSmoothing::no_image; },
          [](const Texts&) { return ImageSmoothing::no_image; },
          [](const Series&) { return ImageSmoothing::no_image; },
      },
      layer);
}

/// Fills a grid's cells with `image` (one pixel a cell, rows from the top), clipped to the frame.
void paint_cells(cairo_t* cr, cairo_surface_t* image, const Vec2& origin, double spacing, int rows,
                 const AxesLayout& layout, cairo_filter_t filter) {
  const int columns = cairo_image_surface_get_width(image);
  const Vec2 top_left = layout.to_page(origin + Vec2(-spacing / 2, spacing * (rows - 0.5)));
  const double cell_width = layout.to_page_length(spacing);
  const double cell_height = spacing * layout.frame.height / (layout.y_max - layout.y_min);
  FrameClip clip(cr, layout.frame);
  cairo_translate(cr, top_left.x(), top_left.y());
  cairo_scale(cr, cell_width, cell_height);
  cairo_set_source_surface(cr, image, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), filter);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
  cairo_rectangle(cr, 0, 0, columns, rows);
  cairo_fill(cr);
}

// --- layers -------------------------------------------------------------------------------

void draw_heatmap(cairo_t* cr, const Heatmap& map, const AxesLayout& layout) {
  if (!draws_image(map)) return;
  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, map.columns, map.rows);
  unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  for (int j = 0; j < map.rows; ++j) {
    // Image rows run top-down; the heat map's rows bottom-up.
    auto* row = reinterpret_cast<std::uint32_t*>(
        data + static_cast<std::ptrdiff_t>(map.rows - 1 - j) * stride);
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
  cairo_surface_mark_dirty(image);
  paint_cells(cr, image, map.origin, map.spacing, map.rows, layout, CAIRO_FILTER_BILINEAR);
  cairo_surface_destroy(image);
}

/// One pixel a cell, scaled up without smoothing: crisp cells, no seams between them (as
/// rectangles would have), and one small image in SVG and PDF however many cells there are.
void draw_category_map(cairo_t* cr, const CategoryMap& map, const AxesLayout& layout) {
  if (!draws_image(map)) return;
  std::array<std::uint32_t, 256> palette{};  // transparent unless a category says otherwise
  for (std::size_t k = 0; k < map.categories.size() && k < kNoCategory; ++k)
    palette[k] = argb32(map.categories[k].color);
  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, map.columns, map.rows);
  unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  const auto columns = static_cast<std::size_t>(map.columns);
  for (int j = 0; j < map.rows; ++j) {
    // Image rows run top-down; the map's rows bottom-up.
    auto* row = reinterpret_cast<std::uint32_t*>(
        data + static_cast<std::ptrdiff_t>(map.rows - 1 - j) * stride);
    const std::uint8_t* cells = map.cells.data() + static_cast<std::size_t>(j) * columns;
    for (std::size_t i = 0; i < columns; ++i) row[i] = palette[cells[i]];
  }
  cairo_surface_mark_dirty(image);
  paint_cells(cr, image, map.origin, map.spacing, map.rows, layout, CAIRO_FILTER_NEAREST);
  cairo_surface_destroy(image);
}

/// Adds one arrow's shaft (to the current path) and returns its head triangle's points.
void add_arrow(cairo_t* cr, const Vec2& center, const Vec2& direction, double length,
               std::vector<std::array<Vec2, 3>>& heads) {
  const double head_length = 0.38 * length;
  const double head_half_width = 0.17 * length;
  const Vec2 tail = center - direction * (length / 2);
  const Vec2 tip = center + direction * (length / 2);
  const Vec2 base = tip - direction * head_length;
  const Vec2 normal{-direction.y(), direction.x()};
  cairo_move_to(cr, tail.x(), tail.y());
  cairo_line_to(cr, base.x(), base.y());
  heads.push_back({tip, base + normal * head_half_width, base - normal * head_half_width});
}

/// Draws arrows in one colour: all shafts as one stroke, all heads as one fill (fast in every
/// backend, and small in SVG and PDF).
void draw_arrow_batch(cairo_t* cr, const std::vector<std::pair<Vec2, Vec2>>& arrows, double length,
                      const Color& color) {
  if (arrows.empty()) return;
  std::vector<std::array<Vec2, 3>> heads;
  heads.reserve(arrows.size());
  cairo_new_path(cr);
  for (const auto& [center, direction] : arrows) add_arrow(cr, center, direction, length, heads);
  set_color(cr, color);
  cairo_set_line_width(cr, std::max(0.5, 0.09 * length));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_stroke(cr);
  for (const auto& head : heads) {
    cairo_move_to(cr, head[0].x(), head[0].y());
    cairo_line_to(cr, head[1].x(), head[1].y());
    cairo_line_to(cr, head[2].x(), head[2].y());
    cairo_close_path(cr);
  }
  cairo_fill(cr);
}

/// A data direction as drawn on the page (y flips; unequal axis scales stretch it), unit length.
Vec2 page_direction(const AxesLayout& layout, const Vec2& direction) {
  const double sx = layout.frame.width / (layout.x_max - layout.x_min);
  const double sy = layout.frame.height / (layout.y_max - layout.y_min);
  const Vec2 page{direction.x() * sx, -direction.y() * sy};
  const double norm = page.norm();
  return norm > 0 ? Vec2(page / norm) : Vec2::Zero();
}

void draw_quiver(cairo_t* cr, const Quiver& quiver, const AxesLayout& layout) {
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
  FrameClip clip(cr, layout.frame);
  // Arrows are a few pixels across: 4 x 4 coverage sampling draws them as cleanly as Cairo's
  // 256 x 15 default at a quarter of the cost (the quiver was most of a figure's drawing time).
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_FAST);
  // Chunks of a few hundred arrows: Cairo's rasteriser then reuses its memory from chunk to
  // chunk instead of building one polygon of every arrow (a cold figure's page faults, measured).
  constexpr std::size_t kChunk = 256;
  for (const auto& [bin, arrows] : batches) {
    const Color color = colored ? color_at(quiver.scale->map, bin / 63.0) : quiver.color;
    for (std::size_t start = 0; start < arrows.size(); start += kChunk) {
      const auto first = arrows.begin() + static_cast<std::ptrdiff_t>(start);
      const auto last =
          arrows.begin() + static_cast<std::ptrdiff_t>(std::min(start + kChunk, arrows.size()));
      draw_arrow_batch(cr, {first, last}, length, color);
    }
  }
}

void draw_lines(cairo_t* cr, const Lines& lines, const AxesLayout& layout) {
  FrameClip clip(cr, layout.frame);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const auto& polyline : lines.polylines) {
    if (polyline.size() < 2) continue;
    cairo_new_path(cr);
    for (const Vec2& p : polyline) {
      const Vec2 page = layout.to_page(p);
      cairo_line_to(cr, page.x(), page.y());
    }
    if (lines.closed) {
      cairo_close_path(cr);
      if (visible(lines.fill)) {
        set_color(cr, lines.fill);
        cairo_fill_preserve(cr);
      }
    }
    set_stroke(cr, lines.stroke);
    cairo_stroke(cr);
  }
}

void draw_path(cairo_t* cr, const Path& path, const AxesLayout& layout) {
  if (path.points.size() < 2) return;
  FrameClip clip(cr, layout.frame);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_width(cr, path.stroke.width);
  if (path.scale && path.values.size() == path.points.size()) {
    for (std::size_t k = 1; k < path.points.size(); ++k) {
      const Vec2 a = layout.to_page(path.points[k - 1]);
      const Vec2 b = layout.to_page(path.points[k]);
      set_color(cr, scale_color(*path.scale, (path.values[k - 1] + path.values[k]) / 2));
      cairo_move_to(cr, a.x(), a.y());
      cairo_line_to(cr, b.x(), b.y());
      cairo_stroke(cr);
    }
    return;
  }
  cairo_new_path(cr);
  for (const Vec2& p : path.points) {
    const Vec2 page = layout.to_page(p);
    cairo_line_to(cr, page.x(), page.y());
  }
  set_color(cr, path.stroke.color);
  cairo_stroke(cr);
}

void draw_discs(cairo_t* cr, const Discs& discs, const AxesLayout& layout) {
  FrameClip clip(cr, layout.frame);
  for (std::size_t i = 0; i < discs.centers.size(); ++i) {
    const Vec2 center = layout.to_page(discs.centers[i]);
    cairo_new_path(cr);
    cairo_arc(cr, center.x(), center.y(), layout.to_page_length(discs.radii[i]), 0,
              2 * std::numbers::pi);
    set_color(cr, discs.fill);
    cairo_fill_preserve(cr);
    set_stroke(cr, discs.edge);
    if (discs.edge.width > 0) cairo_stroke(cr);
    cairo_new_path(cr);
  }
}

/// Adds a marker's outline centred at (x, y), `size` pt across, to the current path.
void add_marker(cairo_t* cr, MarkerShape shape, double x, double y, double size) {
  const double r = size / 2;
  cairo_new_sub_path(cr);
  switch (shape) {
    case MarkerShape::circle:
      cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi);
      break;
    case MarkerShape::square:
      cairo_rectangle(cr, x - r * 0.89, y - r * 0.89, 1.78 * r, 1.78 * r);
      break;
    case MarkerShape::diamond:
      cairo_move_to(cr, x, y - r * 1.2);
      cairo_line_to(cr, x + r * 0.9, y);
      cairo_line_to(cr, x, y + r * 1.2);
      cairo_line_to(cr, x - r * 0.9, y);
      cairo_close_path(cr);
      break;
    case MarkerShape::triangle:
      cairo_move_to(cr, x, y - r * 1.15);
      cairo_line_to(cr, x + r, y + r * 0.75);
      cairo_line_to(cr, x - r, y + r * 0.75);
      cairo_close_path(cr);
      break;
    case MarkerShape::triangle_down:
      cairo_move_to(cr, x, y + r * 1.15);
      cairo_line_to(cr, x + r, y - r * 0.75);
      cairo_line_to(cr, x - r, y - r * 0.75);
      cairo_close_path(cr);
      break;
    case MarkerShape::star:
      for (int k = 0; k < 10; ++k) {
        const double angle = -std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const double radius = k % 2 == 0 ? r * 1.25 : r * 0.5;
        cairo_line_to(cr, x + radius * std::cos(angle), y + radius * std::sin(angle));
      }
      cairo_close_path(cr);
      break;
    case MarkerShape::cross:
      cairo_move_to(cr, x - r, y - r);
      cairo_line_to(cr, x + r, y + r);
      cairo_move_to(cr, x + r, y - r);
      cairo_line_to(cr, x - r, y + r);
      break;
  }
}

void draw_marker(cairo_t* cr, MarkerShape shape, double x, double y, double size, const Color& fill,
                 const Stroke& edge) {
  cairo_new_path(cr);
  add_marker(cr, shape, x, y, size);
  if (shape == MarkerShape::cross) {
    set_color(cr, fill);
    cairo_set_line_width(cr, std::max(1.5, edge.width));
    cairo_stroke(cr);
    return;
  }
  set_color(cr, fill);
  cairo_fill_preserve(cr);
  set_stroke(cr, edge);
  if (edge.width > 0) cairo_stroke(cr);
  cairo_new_path(cr);
}

void draw_markers(cairo_t* cr, const Markers& markers, const AxesLayout& layout) {
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  for (const Vec2& p : markers.positions) {
    const Vec2 page = layout.to_page(p);
    draw_marker(cr, markers.shape, page.x(), page.y(), markers.size, markers.fill, markers.edge);
  }
}

/// A series' marker: filled, edged in the line's colour when the fill differs from it.
void draw_series_marker(cairo_t* cr, const Series& series, double x, double y, double size) {
  const Color fill = series.marker_fill.value_or(series.stroke.color);
  const Stroke edge{series.stroke.color, fill == series.stroke.color ? 0.0 : 0.8};
  draw_marker(cr, series.marker, x, y, size, fill, edge);
}

void draw_series(cairo_t* cr, const Series& series, const AxesLayout& layout) {
  cairo_save(cr);
  {
    FrameClip clip(cr, layout.frame);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_new_path(cr);
    bool drawing = false;  // a missing value lifts the pen
    for (const Vec2& p : series.points) {
      if (!is_point(p)) {
        drawing = false;
        continue;
      }
      const Vec2 page = layout.to_page(p);
      if (drawing) {
        cairo_line_to(cr, page.x(), page.y());
      } else {
        cairo_move_to(cr, page.x(), page.y());
      }
      drawing = true;
    }
    set_stroke(cr, series.stroke);
    if (series.stroke.width > 0) cairo_stroke(cr);
    cairo_new_path(cr);
  }
  // Markers are not clipped, so that one on the frame's edge shows whole; those whose point lies
  // outside the frame are left out.
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  const Rect& f = layout.frame;
  for (const Vec2& p : series.points) {
    if (!is_point(p) || series.marker_size <= 0) continue;
    const Vec2 page = layout.to_page(p);
    if (!f.contains({page.x(), page.y(), 0.0, 0.0})) continue;
    draw_series_marker(cr, series, page.x(), page.y(), series.marker_size);
  }
  cairo_restore(cr);
}

/// Straight RGBA rows in Cairo's premultiplied native-endian ARGB32, scaled into the frame.
void draw_picture(cairo_t* cr, const Picture& picture, const AxesLayout& layout) {
  if (!draws_image(picture)) return;
  cairo_surface_t* image =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, picture.width, picture.height);
  unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  for (int y = 0; y < picture.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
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
  cairo_surface_mark_dirty(image);
  cairo_save(cr);
  cairo_translate(cr, layout.frame.x, layout.frame.y);
  cairo_scale(cr, layout.frame.width / picture.width, layout.frame.height / picture.height);
  cairo_set_source_surface(cr, image, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_rectangle(cr, 0, 0, picture.width, picture.height);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(image);
}

void draw_texts(cairo_t* cr, cairo_font_face_t* font, const Texts& texts,
                const AxesLayout& layout) {
  use_figure_font(cr, font, texts.size);
  cairo_font_extents_t extents;
  cairo_font_extents(cr, &extents);
  for (std::size_t i = 0; i < texts.positions.size() && i < texts.texts.size(); ++i) {
    const Vec2 page = layout.to_page(texts.positions[i]);
    const TextAnchor anchor = i < texts.anchors.size() ? texts.anchors[i] : TextAnchor::center;
    const Align align = anchor == TextAnchor::left    ? Align::left
                        : anchor == TextAnchor::right ? Align::right
                                                      : Align::center;
    draw_text(cr, font, texts.texts[i], texts.size, page.x(),
              page.y() + (extents.ascent - extents.descent) / 2, align, texts.color);
  }
}

}  // namespace

void draw_layer(cairo_t* cr, cairo_font_face_t* font, const Layer& layer,
                const AxesLayout& layout) {
  std::visit(overloaded{
                 [&](const Texts& texts) { draw_texts(cr, font, texts, layout); },
                 [&](const Heatmap& map) { draw_heatmap(cr, map, layout); },
                 [&](const Quiver& quiver) { draw_quiver(cr, quiver, layout); },
                 [&](const Lines& lines) { draw_lines(cr, lines, layout); },
                 [&](const Discs& discs) { draw_discs(cr, discs, layout); },
                 [&](const Path& path) { draw_path(cr, path, layout); },
                 [&](const Markers& markers) { draw_markers(cr, markers, layout); },
                 [&](const Picture& picture) { draw_picture(cr, picture, layout); },
                 [&](const CategoryMap& map) { draw_category_map(cr, map, layout); },
                 [&](const Series& series) { draw_series(cr, series, layout); },
             },
             layer);
}

namespace {

// --- axes furniture -----------------------------------------------------------------------

double centred_baseline(cairo_t* cr, double y) {
  cairo_font_extents_t extents;
  cairo_font_extents(cr, &extents);
  return y + (extents.ascent - extents.descent) / 2;
}

void draw_ticks(cairo_t* cr, cairo_font_face_t* font, const AxesLayout& layout, double size) {
  const Rect& f = layout.frame;
  set_color(cr, kFrame);
  cairo_set_line_width(cr, 0.8);
  use_figure_font(cr, font, size);
  cairo_font_extents_t extents;
  cairo_font_extents(cr, &extents);
  for (std::size_t i = 0; i < layout.x_ticks.values.size(); ++i) {
    const double x = layout.to_page({layout.x_ticks.values[i], layout.y_min}).x();
    cairo_move_to(cr, x, f.bottom());
    cairo_line_to(cr, x, f.bottom() + layout.spacing.tick_length);
    cairo_stroke(cr);
    draw_text(
        cr, font, layout.x_ticks.labels[i], size, x,
        f.bottom() + layout.spacing.tick_length + layout.spacing.tick_label_gap + extents.ascent,
        Align::center, kInk);
  }
  for (std::size_t i = 0; i < layout.y_ticks.values.size(); ++i) {
    const double y = layout.to_page({layout.x_min, layout.y_ticks.values[i]}).y();
    set_color(cr, kFrame);
    cairo_move_to(cr, f.x, y);
    cairo_line_to(cr, f.x - layout.spacing.tick_length, y);
    cairo_stroke(cr);
    use_figure_font(cr, font, size);
    draw_text(cr, font, layout.y_ticks.labels[i], size,
              f.x - layout.spacing.tick_length - layout.spacing.tick_label_gap,
              centred_baseline(cr, y), Align::right, kInk);
  }
}

void draw_axis_labels(cairo_t* cr, cairo_font_face_t* font, const Axes& axes,
                      const AxesLayout& layout, const Typography& type) {
  const Rect& f = layout.frame;
  if (!axes.x.label.empty()) {
    use_figure_font(cr, font, type.axis_label);
    cairo_font_extents_t label;
    cairo_font_extents(cr, &label);
    const double baseline = layout.extent.bottom() - label.descent;
    draw_text(cr, font, axes.x.label, type.axis_label, f.x + f.width / 2, baseline, Align::center,
              kInk);
  }
  if (!axes.y.label.empty()) {
    use_figure_font(cr, font, type.axis_label);
    cairo_font_extents_t label;
    cairo_font_extents(cr, &label);
    const double baseline = layout.extent.x + label.ascent;
    draw_text(cr, font, axes.y.label, type.axis_label, baseline, f.y + f.height / 2, Align::center,
              kInk, -std::numbers::pi / 2);
  }
}

void draw_colorbar(cairo_t* cr, cairo_font_face_t* font, const ColorScale& scale,
                   const AxesLayout& layout, const Typography& type) {
  const Rect& bar = *layout.colorbar;
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0, bar.bottom(), 0, bar.y);
  for (int k = 0; k <= 32; ++k) {
    const Color c = color_at(scale.map, k / 32.0);
    cairo_pattern_add_color_stop_rgb(gradient, k / 32.0, c.red, c.green, c.blue);
  }
  cairo_rectangle(cr, bar.x, bar.y, bar.width, bar.height);
  cairo_set_source(cr, gradient);
  cairo_fill(cr);
  cairo_pattern_destroy(gradient);
  set_color(cr, kFrame);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, bar.x, bar.y, bar.width, bar.height);
  cairo_stroke(cr);
  double widest = 0.0;
  use_figure_font(cr, font, type.tick_label);
  for (std::size_t i = 0; i < layout.colorbar_ticks.values.size(); ++i) {
    const double t = (layout.colorbar_ticks.values[i] - layout.colorbar_min) /
                     (layout.colorbar_max - layout.colorbar_min);
    const double y = bar.bottom() - t * bar.height;
    set_color(cr, kFrame);
    cairo_move_to(cr, bar.right(), y);
    cairo_line_to(cr, bar.right() + layout.spacing.tick_length, y);
    cairo_stroke(cr);
    use_figure_font(cr, font, type.tick_label);
    cairo_text_extents_t extents;
    cairo_text_extents(cr, layout.colorbar_ticks.labels[i].c_str(), &extents);
    widest = std::max(widest, extents.x_advance);
    draw_text(cr, font, layout.colorbar_ticks.labels[i], type.tick_label,
              bar.right() + layout.spacing.tick_length + layout.spacing.tick_label_gap,
              centred_baseline(cr, y), Align::left, kInk);
  }
  if (!scale.label.empty()) {
    use_figure_font(cr, font, type.axis_label);
    cairo_font_extents_t label;
    cairo_font_extents(cr, &label);
    const double x = bar.right() + layout.spacing.tick_length + layout.spacing.tick_label_gap +
                     widest + layout.spacing.label_gap + label.descent;
    draw_text(cr, font, scale.label, type.axis_label, x, bar.y + bar.height / 2, Align::center,
              kInk, std::numbers::pi / 2);
  }
}

}  // namespace

void draw_heading(cairo_t* cr, cairo_font_face_t* font, const std::string& title,
                  const std::string& letter, const AxesLayout& layout, double size) {
  const std::string heading = letter.empty()  ? title
                              : title.empty() ? letter
                                              : letter + "  " + title;
  if (heading.empty()) return;
  use_figure_font(cr, font, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, heading.c_str(), &extents);
  const Rect& f = layout.frame;
  const double x = letter.empty() ? f.x + f.width / 2 : std::max(layout.extent.x, f.x - 2.0);
  // A lettered heading starts at the frame's left and must end within the panel's extent.
  const double available =
      letter.empty() ? std::max(f.width, layout.extent.width * 0.98) : layout.extent.right() - x;
  const double fitted = extents.x_advance > available ? size * available / extents.x_advance : size;
  draw_text(cr, font, heading, fitted, x, f.y - layout.spacing.label_gap,
            letter.empty() ? Align::center : Align::left, kInk);
}

namespace {

void draw_axes(cairo_t* cr, cairo_font_face_t* font, const Axes& axes, const AxesLayout& layout,
               const Typography& type, const std::string& letter) {
  const Rect& f = layout.frame;
  cairo_rectangle(cr, f.x, f.y, f.width, f.height);
  set_color(cr, {1, 1, 1});
  cairo_fill(cr);
  for (const Layer& layer : axes.layers) draw_layer(cr, font, layer, layout);
  if (axes.decorations) {
    set_color(cr, kFrame);
    cairo_set_line_width(cr, 0.9);
    cairo_rectangle(cr, f.x, f.y, f.width, f.height);
    cairo_stroke(cr);
    draw_ticks(cr, font, layout, type.tick_label);
    draw_axis_labels(cr, font, axes, layout, type);
  }
  if (axes.colorbar && layout.colorbar) draw_colorbar(cr, font, *axes.colorbar, layout, type);
  draw_heading(cr, font, axes.title, letter, layout, type.panel_title);
}

// --- legend -------------------------------------------------------------------------------

/// Draws an item's symbol `w` pt wide; the screen's, 24 pt wide, is the unit of its sizes.
void draw_legend_symbol(cairo_t* cr, const LegendItem& item, double x, double y, double w) {
  const double u = w / Spacing{}.legend_symbol_width;
  switch (item.symbol) {
    case LegendSymbol::line:
      set_stroke(cr, item.stroke);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_move_to(cr, x + 2 * u, y);
      cairo_line_to(cr, x + w - 2 * u, y);
      cairo_stroke(cr);
      break;
    case LegendSymbol::arrow: {
      draw_arrow_batch(cr, {{Vec2(x + w / 2, y), Vec2(1, 0)}}, w * 0.7, item.stroke.color);
      break;
    }
    case LegendSymbol::marker:
      draw_marker(cr, item.shape, x + w / 2, y, item.marker_size, item.fill, item.stroke);
      break;
    case LegendSymbol::disc:
      draw_marker(cr, MarkerShape::circle, x + w / 2, y, 10.0 * u, item.fill, item.stroke);
      break;
    case LegendSymbol::pose:
      // The pose glyph of figure_builder.cpp, pointing right.
      cairo_new_path(cr);
      cairo_move_to(cr, x + w / 2 + 7.0 * u, y);
      cairo_line_to(cr, x + w / 2 + 1.6 * u, y - 4.1 * u);
      cairo_line_to(cr, x + w / 2 - 4.9 * u, y - 4.1 * u);
      cairo_line_to(cr, x + w / 2 - 4.9 * u, y + 4.1 * u);
      cairo_line_to(cr, x + w / 2 + 1.6 * u, y + 4.1 * u);
      cairo_close_path(cr);
      set_color(cr, item.fill);
      cairo_fill_preserve(cr);
      set_stroke(cr, item.stroke);
      cairo_stroke(cr);
      break;
    case LegendSymbol::outline:
      cairo_new_path(cr);
      cairo_arc(cr, x + w / 2, y, 5.0 * u, 0, 2 * std::numbers::pi);
      if (visible(item.fill)) {
        set_color(cr, item.fill);
        cairo_fill_preserve(cr);
      }
      set_stroke(cr, item.stroke);
      cairo_stroke(cr);
      break;
    case LegendSymbol::patch:
      cairo_new_path(cr);
      cairo_rectangle(cr, x + w / 2 - 8.0 * u, y - 5.0 * u, 16.0 * u, 10.0 * u);
      set_color(cr, item.fill);
      cairo_fill_preserve(cr);
      set_stroke(cr, item.stroke);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
      cairo_stroke(cr);
      break;
    case LegendSymbol::series: {
      set_stroke(cr, item.stroke);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_move_to(cr, x + 2 * u, y);
      cairo_line_to(cr, x + w - 2 * u, y);
      if (item.stroke.width > 0) cairo_stroke(cr);
      cairo_new_path(cr);
      const Series marker{
          .stroke = {item.stroke.color}, .marker = item.shape, .marker_fill = item.fill};
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
      if (item.marker_size > 0) draw_series_marker(cr, marker, x + w / 2, y, item.marker_size);
      break;
    }
  }
}

void draw_legend(cairo_t* cr, cairo_font_face_t* font, const FigureLayout& layout) {
  if (!layout.legend || layout.legend_items.empty()) return;
  const Rect& box = *layout.legend;
  cairo_rectangle(cr, box.x, box.y, box.width, box.height);
  set_color(cr, {1, 1, 1, 0.92});
  cairo_fill_preserve(cr);
  set_color(cr, {0.6, 0.6, 0.6});
  cairo_set_line_width(cr, 0.7);
  cairo_stroke(cr);
  use_figure_font(cr, font, layout.typography.legend);
  for (std::size_t i = 0; i < layout.legend_items.size(); ++i) {
    const Vec2& anchor = layout.legend_anchors[i];
    draw_legend_symbol(cr, layout.legend_items[i], anchor.x(), anchor.y(),
                       layout.spacing.legend_symbol_width);
    use_figure_font(cr, font, layout.typography.legend);
    draw_text(cr, font, layout.legend_items[i].label, layout.typography.legend,
              anchor.x() + layout.spacing.legend_symbol_width + layout.spacing.legend_padding,
              centred_baseline(cr, anchor.y()), Align::left, kInk);
  }
}

}  // namespace

std::string panel_letter(std::size_t index) {
  return "(" + std::string(1, static_cast<char>('a' + static_cast<int>(index % 26))) + ")";
}

std::vector<bool> crisp_images(const Figure& figure) {
  std::vector<bool> crisp;
  for (const Axes& axes : figure.panels) {
    for (const Layer& layer : axes.layers) {
      const ImageSmoothing smoothing = image_smoothing(layer);
      if (smoothing != ImageSmoothing::no_image)
        crisp.push_back(smoothing == ImageSmoothing::crisp);
    }
  }
  return crisp;
}

void draw_text(cairo_t* cr, cairo_font_face_t* font, const std::string& text, double size, double x,
               double y, Align align, const Color& color, double angle) {
  if (text.empty()) return;
  cairo_save(cr);
  use_figure_font(cr, font, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  const double offset = align == Align::left     ? 0.0
                        : align == Align::center ? -extents.x_advance / 2
                                                 : -extents.x_advance;
  cairo_move_to(cr, offset, 0);
  set_color(cr, color);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

void draw_figure(cairo_t* cr, const Figure& figure, const FigureLayout& layout,
                 cairo_font_face_t* font) {
  cairo_rectangle(cr, 0, 0, figure.width, figure.height);
  set_color(cr, {1, 1, 1});
  cairo_fill(cr);
  const Typography& type = layout.typography;
  if (layout.title_baseline) {
    draw_text(cr, font, figure.title, type.title, figure.width / 2, *layout.title_baseline,
              Align::center, kInk);
  }
  if (layout.subtitle_baseline) {
    draw_text(cr, font, figure.subtitle, type.subtitle, figure.width / 2, *layout.subtitle_baseline,
              Align::center, kSubtle);
  }
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    draw_axes(cr, font, figure.panels[i], layout.panels[i], type,
              figure.panel_letters ? panel_letter(i) : std::string());
  }
  draw_legend(cr, font, layout);
}

}  // namespace apfield::detail
