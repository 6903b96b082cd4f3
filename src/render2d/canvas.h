#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "apfield/figure/color.h"
#include "apfield/figure/figure_layout.h"

namespace apfield::detail {

/// How a stroke's open ends are drawn (Cairo's cairo_line_cap_t).
enum class LineCap { butt, round, square };

/// How a stroke's corners are drawn (Cairo's cairo_line_join_t); miters are limited at 10.
enum class LineJoin { miter, round, bevel };

/// How finely edges are anti-aliased: a rasteriser's speed hint, which vector output ignores.
enum class Antialias { standard, fast };

/// How an image is sampled when scaled (Cairo's cairo_filter_t).
enum class ImageFilter {
  nearest,   ///< crisp cells
  bilinear,  ///< smooth between pixel centres
  good,      ///< smooth, and averaged when shrunk
};

/// What an image shows beyond its edges while being sampled (Cairo's cairo_extend_t).
enum class ImageExtend { none, pad };

/// How a line of text sits on its anchor point.
enum class Align { left, center, right };

/// An image in Cairo's ARGB32 layout: premultiplied, native-endian, rows from the top.
struct Image {
  /// A transparent image of `columns` x `rows` pixels (both positive).
  Image(int columns, int rows)
      : width(columns),
        height(rows),
        pixels(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows)) {}

  /// The pixels of row `y`, from the top.
  std::uint32_t* row(int y) { return pixels.data() + offset(y); }
  /// The pixels of row `y`, from the top.
  const std::uint32_t* row(int y) const { return pixels.data() + offset(y); }

  int width;
  int height;
  std::vector<std::uint32_t> pixels;  ///< width * height, row after row

 private:
  std::size_t offset(int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
  }
};

/// One colour of a gradient at `offset` (0 at its start, 1 at its end).
struct ColorStop {
  double offset = 0.0;
  Color color;
};

/// Where figures are drawn: Cairo's drawing model (a current path in page pt, filled, stroked or
/// clipped with a graphics state that save() and restore() keep), plus images placed in a page
/// rectangle and text in the figure font. draw.cpp draws every figure through it, so the PNG, PDF
/// and SVG of a figure share every drawing decision.
class Canvas {
 public:
  virtual ~Canvas() = default;

  /// Pushes the graphics state (source, line style, clip).
  virtual void save() = 0;
  /// Pops the graphics state pushed by the matching save().
  virtual void restore() = 0;

  /// Paints with one colour from now on.
  virtual void set_color(const Color& color) = 0;
  /// Paints with a linear gradient from (x0, y0) to (x1, y1), pt, from now on.
  virtual void set_linear_gradient(double x0, double y0, double x1, double y1,
                                   std::span<const ColorStop> stops) = 0;
  /// Stroke width, pt.
  virtual void set_line_width(double width) = 0;
  /// Dash pattern: on and off lengths in pt, starting with on; empty for a solid line.
  virtual void set_dash(std::span<const double> dashes) = 0;
  /// How strokes end.
  virtual void set_line_cap(LineCap cap) = 0;
  /// How strokes turn corners.
  virtual void set_line_join(LineJoin join) = 0;
  /// Edge quality for what follows.
  virtual void set_antialias(Antialias antialias) = 0;

  /// Clears the current path.
  virtual void new_path() = 0;
  /// Starts a new subpath without a current point (a following arc() then adds no line to it).
  virtual void new_sub_path() = 0;
  /// Starts a subpath at (x, y), pt.
  virtual void move_to(double x, double y) = 0;
  /// Adds a line to (x, y), pt; starts a subpath there when there is no current point.
  virtual void line_to(double x, double y) = 0;
  /// Adds a cubic Bézier curve from the current point through controls 1 and 2 to 3, pt.
  virtual void curve_to(double x1, double y1, double x2, double y2, double x3, double y3) = 0;
  /// Adds a circular arc about (x, y) of radius r, pt, from angle a1 to a2 (rad, increasing
  /// clockwise on the page), joined to the current point by a line when there is one.
  virtual void arc(double x, double y, double r, double a1, double a2) = 0;
  /// Adds a closed rectangle, pt.
  virtual void rectangle(double x, double y, double width, double height) = 0;
  /// Closes the current subpath.
  virtual void close_path() = 0;

  /// Fills the current path (non-zero winding) and clears it.
  virtual void fill() = 0;
  /// Fills the current path and keeps it.
  virtual void fill_preserve() = 0;
  /// Strokes the current path with the line style and clears it.
  virtual void stroke() = 0;
  /// Strokes the current path with the line style and keeps it.
  virtual void stroke_preserve() = 0;
  /// Intersects the clip with the current path and clears it.
  virtual void clip() = 0;

  /// Draws `image` with its top-left corner at (x, y), each pixel `pixel_width` x
  /// `pixel_height` pt, within the clip.
  virtual void draw_image(const Image& image, double x, double y, double pixel_width,
                          double pixel_height, ImageFilter filter, ImageExtend extend) = 0;

  /// Draws one line of UTF-8 text in the figure font at `size` pt and the current colour, its
  /// baseline anchored at (x, y) by `align`, rotated by `angle` rad (clockwise) about that point.
  virtual void show_text(const std::string& text, double size, double x, double y, Align align,
                         double angle) = 0;
  /// The advance width and the font's ascent and descent of `text` at `size` pt, in the figure
  /// font's real metrics: what show_text() lays text out with.
  virtual TextSize measure_text(const std::string& text, double size) = 0;
};

}  // namespace apfield::detail
