#pragma once

#include <string>
#include <vector>

#include "canvas.h"

namespace apfield::detail {

/// A Canvas that writes an SVG 1.1 document in pt: paths as <path>, images as
/// embedded PNG <image>s, clips as <clipPath>s, and text as <text> in DejaVu
/// Sans (not outlined glyphs), so that labels stay editable and searchable.
/// Text is measured with the figure font's real metrics, so it sits where Cairo
/// puts it. The same drawing gives the same bytes on every run.
class SvgCanvas final : public Canvas {
 public:
  /// A page of `width` x `height` pt; `measure` measures text in the figure
  /// font.
  SvgCanvas(double width, double height, MeasureText measure);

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

  /// The finished document; the canvas is not to be drawn on afterwards.
  std::string finish();

 private:
  /// What fills and strokes paint with: an SVG paint ("#rrggbb" or
  /// "url(#gradient-1)").
  struct Paint {
    std::string value = "#000000";
    double opacity = 1.0;
  };
  /// Cairo's graphics state, with Cairo's defaults.
  struct State {
    Paint paint;
    double line_width = 2.0;
    std::vector<double> dash;
    LineCap cap = LineCap::butt;
    LineJoin join = LineJoin::miter;
    int clip = 0;  ///< id of the clip in force, 0 for none
  };

  /// Appends one element, inside a group clipped as the state says.
  void emit(const std::string& element);
  /// Appends a path command and its end point, which becomes the current point.
  void add_point(const std::string& command, double x, double y);

  double width_;
  double height_;
  MeasureText measure_;
  State state_;
  std::vector<State> saved_;
  std::string path_;  ///< the current path's "d" attribute
  bool has_current_point_ = false;
  std::string body_;
  int group_clip_ = 0;  ///< clip of the open <g>, 0 when none is open
  int next_id_ = 1;
};

}  // namespace apfield::detail
