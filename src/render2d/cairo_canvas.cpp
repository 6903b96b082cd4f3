#include "cairo_canvas.h"

#include <cstdlib>
#include <cstring>
#include <memory>

#include "font.h"

namespace apfield::detail {
namespace {

cairo_line_cap_t cairo_cap(LineCap cap) {
  switch (cap) {
    case LineCap::butt:
      return CAIRO_LINE_CAP_BUTT;
    case LineCap::round:
      return CAIRO_LINE_CAP_ROUND;
    case LineCap::square:
      return CAIRO_LINE_CAP_SQUARE;
  }
  std::abort();  // not reached: the switch names every alternative
}

cairo_line_join_t cairo_join(LineJoin join) {
  switch (join) {
    case LineJoin::miter:
      return CAIRO_LINE_JOIN_MITER;
    case LineJoin::round:
      return CAIRO_LINE_JOIN_ROUND;
    case LineJoin::bevel:
      return CAIRO_LINE_JOIN_BEVEL;
  }
  std::abort();  // not reached: the switch names every alternative
}

cairo_antialias_t cairo_antialias(Antialias antialias) {
  switch (antialias) {
    case Antialias::standard:
      return CAIRO_ANTIALIAS_DEFAULT;
    case Antialias::fast:
      return CAIRO_ANTIALIAS_FAST;
  }
  std::abort();  // not reached: the switch names every alternative
}

cairo_filter_t cairo_filter(ImageFilter filter) {
  switch (filter) {
    case ImageFilter::nearest:
      return CAIRO_FILTER_NEAREST;
    case ImageFilter::bilinear:
      return CAIRO_FILTER_BILINEAR;
    case ImageFilter::good:
      return CAIRO_FILTER_GOOD;
  }
  std::abort();  // not reached: the switch names every alternative
}

cairo_extend_t cairo_extend(ImageExtend extend) {
  switch (extend) {
    case ImageExtend::none:
      return CAIRO_EXTEND_NONE;
    case ImageExtend::pad:
      return CAIRO_EXTEND_PAD;
  }
  std::abort();  // not reached: the switch names every alternative
}

}  // namespace

void CairoCanvas::save() { cairo_save(cr_); }

void CairoCanvas::restore() { cairo_restore(cr_); }

void CairoCanvas::set_color(const Color& color) {
  cairo_set_source_rgba(cr_, color.red, color.green, color.blue, color.alpha);
}

void CairoCanvas::set_linear_gradient(double x0, double y0, double x1, double y1,
                                      std::span<const ColorStop> stops) {
  cairo_pattern_t* gradient = cairo_pattern_create_linear(x0, y0, x1, y1);
  for (const ColorStop& stop : stops) {
    cairo_pattern_add_color_stop_rgba(gradient, stop.offset, stop.color.red, stop.color.green,
                                      stop.color.blue, stop.color.alpha);
  }
  cairo_set_source(cr_, gradient);
  cairo_pattern_destroy(gradient);
}

void CairoCanvas::set_line_width(double width) { cairo_set_line_width(cr_, width); }

void CairoCanvas::set_dash(std::span<const double> dashes) {
  cairo_set_dash(cr_, dashes.data(), static_cast<int>(dashes.size()), 0.0);
}

void CairoCanvas::set_line_cap(LineCap cap) { cairo_set_line_cap(cr_, cairo_cap(cap)); }

void CairoCanvas::set_line_join(LineJoin join) { cairo_set_line_join(cr_, cairo_join(join)); }

void CairoCanvas::set_antialias(Antialias antialias) {
  cairo_set_antialias(cr_, cairo_antialias(antialias));
}

void CairoCanvas::new_path() { cairo_new_path(cr_); }

void CairoCanvas::new_sub_path() { cairo_new_sub_path(cr_); }

void CairoCanvas::move_to(double x, double y) { cairo_move_to(cr_, x, y); }

void CairoCanvas::line_to(double x, double y) { cairo_line_to(cr_, x, y); }

void CairoCanvas::curve_to(double x1, double y1, double x2, double y2, double x3, double y3) {
  cairo_curve_to(cr_, x1, y1, x2, y2, x3, y3);
}

void CairoCanvas::arc(double x, double y, double r, double a1, double a2) {
  cairo_arc(cr_, x, y, r, a1, a2);
}

void CairoCanvas::rectangle(double x, double y, double width, double height) {
  cairo_rectangle(cr_, x, y, width, height);
}

void CairoCanvas::close_path() { cairo_close_path(cr_); }

void CairoCanvas::fill() { cairo_fill(cr_); }

void CairoCanvas::fill_preserve() { cairo_fill_preserve(cr_); }

void CairoCanvas::stroke() { cairo_stroke(cr_); }

void CairoCanvas::stroke_preserve() { cairo_stroke_preserve(cr_); }

void CairoCanvas::clip() { cairo_clip(cr_); }

void CairoCanvas::draw_image(const Image& image, double x, double y, double pixel_width,
                             double pixel_height, ImageFilter filter, ImageExtend extend) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height),
      cairo_surface_destroy);
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * sizeof(std::uint32_t);
  for (int row = 0; row < image.height; ++row) {
    std::memcpy(data + static_cast<std::ptrdiff_t>(row) * stride, image.row(row), row_bytes);
  }
  cairo_surface_mark_dirty(surface.get());
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_scale(cr_, pixel_width, pixel_height);
  cairo_set_source_surface(cr_, surface.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr_), cairo_filter(filter));
  cairo_pattern_set_extend(cairo_get_source(cr_), cairo_extend(extend));
  cairo_rectangle(cr_, 0, 0, image.width, image.height);
  cairo_fill(cr_);
  cairo_restore(cr_);
}

void CairoCanvas::show_text(const std::string& text, double size, double x, double y, Align align,
                            double angle) {
  cairo_save(cr_);
  use_figure_font(cr_, font_, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, angle);
  const double offset = align == Align::left     ? 0.0
                        : align == Align::center ? -extents.x_advance / 2
                                                 : -extents.x_advance;
  cairo_move_to(cr_, offset, 0);
  cairo_show_text(cr_, text.c_str());
  cairo_restore(cr_);
}

TextSize CairoCanvas::measure_text(const std::string& text, double size) {
  use_figure_font(cr_, font_, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  cairo_font_extents_t font;
  cairo_font_extents(cr_, &font);
  return {extents.x_advance, font.ascent, font.descent};
}

}  // namespace apfield::detail
