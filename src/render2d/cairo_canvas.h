#pragma once

#include "canvas.h"
#include <cairo.h>

namespace apfield::detail {

/// A Canvas over a Cairo context: PNG, PDF and animation frames. Each call is the Cairo call of
/// the same name, so drawing through it gives the bytes drawing on Cairo directly gave.
class CairoCanvas final : public Canvas {
 public:
  /// Draws on `cr` (not owned) with `font` (not owned), the figure font face.
  CairoCanvas(cairo_t* cr, cairo_font_face_t* font) : cr_(cr), font_(font) {}

  void save() override;
  void restore() override;
  void set_color(const Color& color) override;
  void set_linear_gradient(double x0, double y0, double x1, double y1,
                           std::span<const ColorStop> stops) override;
  void set_line_width(double width) override;
  void set_dash(std::span<const double> dashes) override;
  void set_line_cap(LineCap cap) override;
  void set_line_join(LineJoin join) override;
  void set_antialias(Antialias antialias) override;
  void new_path() override;
  void new_sub_path() override;
  void move_to(double x, double y) override;
  void line_to(double x, double y) override;
  void curve_to(double x1, double y1, double x2, double y2, double x3, double y3) override;
  void arc(double x, double y, double r, double a1, double a2) override;
  void rectangle(double x, double y, double width, double height) override;
  void close_path() override;
  void fill() override;
  void fill_preserve() override;
  void stroke() override;
  void stroke_preserve() override;
  void clip() override;
  void draw_image(const Image& image, double x, double y, double pixel_width, double pixel_height,
                  ImageFilter filter, ImageExtend extend) override;
  void show_text(const std::string& text, double size, double x, double y, Align align,
                 double angle) override;
  TextSize measure_text(const std::string& text, double size) override;

 private:
  cairo_t* cr_;
  cairo_font_face_t* font_;
};

}  // namespace apfield::detail
