#include "svg_canvas.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>

#include <cairo.h>

namespace apfield::detail {
namespace {

/// A number as SVG text: at most `decimals` decimals (three: a thousandth of a pt), no trailing
/// zeros, the same characters in every locale.
std::string number(double value, int decimals = 3) {
  std::array<char, 64> buffer{};
  const double unit = std::pow(10.0, decimals);
  const double rounded = std::round(value * unit) / unit;
  const auto [end, error] =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), rounded == 0.0 ? 0.0 : rounded,
                    std::chars_format::fixed, decimals);
  std::string text(buffer.data(), error == std::errc() ? end : buffer.data());
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

std::string hex_color(const Color& color) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text = "#";
  for (double channel : {color.red, color.green, color.blue}) {
    const auto byte = static_cast<int>(std::lround(std::clamp(channel, 0.0, 1.0) * 255));
    text += kDigits[byte / 16];
    text += kDigits[byte % 16];
  }
  return text;
}

/// Text as XML character data or an attribute value; control characters, which XML 1.0 does not
/// allow, become spaces.
std::string escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    std::uint32_t group = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (left > 1)
      group |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (left > 2) group |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    out += kAlphabet[(group >> 18) & 63];
    out += kAlphabet[(group >> 12) & 63];
    out += left > 1 ? kAlphabet[(group >> 6) & 63] : '=';
    out += left > 2 ? kAlphabet[group & 63] : '=';
  }
  return out;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

/// The image as an RGBA PNG file (Cairo's writer: no time stamp, the same bytes
/// every run).
std::string png_bytes(const Image& image) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height),
      cairo_surface_destroy);
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int row = 0; row < image.height; ++row) {
    std::memcpy(data + static_cast<std::ptrdiff_t>(row) * stride, image.row(row),
                static_cast<std::size_t>(image.width) * sizeof(std::uint32_t));
  }
  cairo_surface_mark_dirty(surface.get());
  std::string bytes;
  cairo_surface_write_to_png_stream(surface.get(), append_to_string, &bytes);
  return bytes;
}

const char* cap_name(LineCap cap) {
  switch (cap) {
    case LineCap::butt:
      return "butt";
    case LineCap::round:
      return "round";
    case LineCap::square:
      return "square";
  }
  std::abort();  // not reached: the switch names every cap
}

const char* join_name(LineJoin join) {
  switch (join) {
    case LineJoin::miter:
      return "miter";
    case LineJoin::round:
      return "round";
    case LineJoin::bevel:
      return "bevel";
  }
  std::abort();  // not reached: the switch names every join
}

/// The SVG image-rendering attributes that ask a viewer to sample as `filter`
/// does.
const char* rendering(ImageFilter filter) {
  switch (filter) {
    case ImageFilter::nearest:
      return R"( image-rendering="optimizeSpeed" style="image-rendering:pixelated")";
    case ImageFilter::bilinear:
    case ImageFilter::good:
      return "";
  }
  std::abort();  // not reached: the switch names every filter
}

const char* anchor_name(Align align) {
  switch (align) {
    case Align::left:
      return "start";
    case Align::center:
      return "middle";
    case Align::right:
      return "end";
  }
  std::abort();  // not reached: the switch names every alignment
}

std::string opacity(const char* attribute, double value) {
  if (value >= 1.0) return {};
  return std::string(" ") + attribute + "=\"" + number(std::clamp(value, 0.0, 1.0)) + "\"";
}

}  // namespace

SvgCanvas::SvgCanvas(double width, double height, MeasureText measure)
    : width_(width), height_(height), measure_(std::move(measure)) {}

void SvgCanvas::save() { saved_.push_back(state_); }

void SvgCanvas::restore() {
  state_ = saved_.back();
  saved_.pop_back();
}

void SvgCanvas::set_color(const Color& color) { state_.paint = {hex_color(color), color.alpha}; }

void SvgCanvas::set_linear_gradient(double x0, double y0, double x1, double y1,
                                    std::span<const ColorStop> stops) {
  const std::string id = "gradient-" + std::to_string(next_id_++);
  std::string element = "<linearGradient id=\"" + id + "\" gradientUnits=\"userSpaceOnUse\" x1=\"" +
                        number(x0) + "\" y1=\"" + number(y0) + "\" x2=\"" + number(x1) +
                        "\" y2=\"" + number(y1) + "\">";
  for (const ColorStop& stop : stops) {
    element += "<stop offset=\"" + number(stop.offset) + "\" stop-color=\"" +
               hex_color(stop.color) + "\"" + opacity("stop-opacity", stop.color.alpha) + "/>";
  }
  element += "</linearGradient>";
  emit(element);
  state_.paint = {"url(#" + id + ")", 1.0};
}

void SvgCanvas::set_line_width(double width) { state_.line_width = width; }

void SvgCanvas::set_dash(std::span<const double> dashes) {
  state_.dash.assign(dashes.begin(), dashes.end());
}

void SvgCanvas::set_line_cap(LineCap cap) { state_.cap = cap; }

void SvgCanvas::set_line_join(LineJoin join) { state_.join = join; }

// A rasteriser's speed hint: an SVG viewer anti-aliases as it sees fit.
void SvgCanvas::set_antialias(Antialias) {}

void SvgCanvas::new_path() {
  path_.clear();
  has_current_point_ = false;
}

void SvgCanvas::new_sub_path() { has_current_point_ = false; }

void SvgCanvas::add_point(const std::string& command, double x, double y) {
  path_ += (path_.empty() ? "" : " ") + command + number(x) + ' ' + number(y);
  has_current_point_ = true;
}

void SvgCanvas::move_to(double x, double y) { add_point("M", x, y); }

void SvgCanvas::line_to(double x, double y) {
  if (!has_current_point_) {
    move_to(x, y);
    return;
  }
  add_point("L", x, y);
}

void SvgCanvas::curve_to(double x1, double y1, double x2, double y2, double x3, double y3) {
  if (!has_current_point_) move_to(x1, y1);
  add_point("C" + number(x1) + ' ' + number(y1) + ' ' + number(x2) + ' ' + number(y2) + ' ', x3,
            y3);
}

void SvgCanvas::arc(double x, double y, double r, double a1, double a2) {
  // As cairo_arc: the end angle is brought to within one turn after the start.
  while (a2 < a1) a2 += 2 * std::numbers::pi;
  line_to(x + r * std::cos(a1), y + r * std::sin(a1));
  // Quarter turns at most, so that each piece's direction is beyond doubt.
  const int pieces = std::max(1, static_cast<int>(std::ceil((a2 - a1) / (std::numbers::pi / 2))));
  for (int k = 1; k <= pieces && a2 > a1; ++k) {
    const double angle = a1 + (a2 - a1) * k / pieces;
    add_point("A" + number(r) + ' ' + number(r) + " 0 0 1 ", x + r * std::cos(angle),
              y + r * std::sin(angle));
  }
}

void SvgCanvas::rectangle(double x, double y, double width, double height) {
  move_to(x, y);
  path_ += " h" + number(width) + " v" + number(height) + " h" + number(-width) + " Z";
}

// The current point moves back to the subpath's start, in SVG as in Cairo.
void SvgCanvas::close_path() {
  if (has_current_point_) path_ += " Z";
}

void SvgCanvas::fill() {
  fill_preserve();
  new_path();
}

void SvgCanvas::fill_preserve() {
  if (path_.empty()) return;
  emit("<path d=\"" + path_ + "\" fill=\"" + state_.paint.value + "\"" +
       opacity("fill-opacity", state_.paint.opacity) + "/>");
}

void SvgCanvas::stroke() {
  stroke_preserve();
  new_path();
}

void SvgCanvas::stroke_preserve() {
  if (!path_.empty() && state_.line_width > 0) {
    std::string element = "<path d=\"" + path_ + "\" fill=\"none\" stroke=\"" + state_.paint.value +
                          "\"" + opacity("stroke-opacity", state_.paint.opacity) +
                          " stroke-width=\"" + number(state_.line_width) + "\"";
    if (state_.cap != LineCap::butt)
      element += std::string(" stroke-linecap=\"") + cap_name(state_.cap) + "\"";
    if (state_.join != LineJoin::miter)
      element += std::string(" stroke-linejoin=\"") + join_name(state_.join) + "\"";
    if (!state_.dash.empty()) {
      element += " stroke-dasharray=\"";
      for (std::size_t k = 0; k < state_.dash.size(); ++k)
        element += (k > 0 ? " " : "") + number(state_.dash[k]);
      element += "\"";
    }
    emit(element + "/>");
  }
}

void SvgCanvas::clip() {
  const int id = next_id_++;
  std::string element = "<clipPath id=\"clip-" + std::to_string(id) + "\"";
  if (state_.clip != 0) element += " clip-path=\"url(#clip-" + std::to_string(state_.clip) + ")\"";
  emit(element + "><path d=\"" + path_ + "\"/></clipPath>");
  state_.clip = id;
  new_path();
}

// The image keeps its own size in pixels, scaled by its transform, so that an editor shows what
// it is. Its scale has six decimals: a rounding error is multiplied by the image's width. SVG
// images have no extend mode; viewers sample their edges as they see fit.
void SvgCanvas::draw_image(const Image& image, double x, double y, double pixel_width,
                           double pixel_height, ImageFilter filter, ImageExtend) {
  emit("<image width=\"" + std::to_string(image.width) + "\" height=\"" +
       std::to_string(image.height) + "\" transform=\"matrix(" + number(pixel_width, 6) + " 0 0 " +
       number(pixel_height, 6) + ' ' + number(x) + ' ' + number(y) +
       ")\" preserveAspectRatio=\"none\"" + rendering(filter) +
       " xlink:href=\"data:image/png;base64," + base64(png_bytes(image)) + "\"/>");
}

void SvgCanvas::show_text(const std::string& text, double size, double x, double y, Align align,
                          double angle) {
  std::string element = "<text xml:space=\"preserve\" x=\"" + number(x) + "\" y=\"" + number(y) +
                        "\" font-family=\"DejaVu Sans\" font-size=\"" + number(size) + "\"";
  if (align != Align::left) element += std::string(" text-anchor=\"") + anchor_name(align) + "\"";
  element += " fill=\"" + state_.paint.value + "\"" + opacity("fill-opacity", state_.paint.opacity);
  if (angle != 0.0) {
    element += " transform=\"rotate(" + number(angle * 180.0 / std::numbers::pi) + ' ' + number(x) +
               ' ' + number(y) + ")\"";
  }
  emit(element + ">" + escaped(text) + "</text>");
}

TextSize SvgCanvas::measure_text(const std::string& text, double size) {
  return measure_(text, size);
}

void SvgCanvas::emit(const std::string& element) {
  if (group_clip_ != state_.clip) {
    if (group_clip_ != 0) body_ += "</g>\n";
    if (state_.clip != 0)
      body_ += "<g clip-path=\"url(#clip-" + std::to_string(state_.clip) + ")\">\n";
    group_clip_ = state_.clip;
  }
  body_ += element;
  body_ += '\n';
}

std::string SvgCanvas::finish() {
  if (group_clip_ != 0) body_ += "</g>\n";
  group_clip_ = 0;
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" "
         "width=\"" +
         number(width_) + "pt\" height=\"" + number(height_) + "pt\" viewBox=\"0 0 " +
         number(width_) + ' ' + number(height_) + "\" stroke-miterlimit=\"10\">\n" + body_ +
         "</svg>\n";
}

}  // namespace apfield::detail
