#include "apfield/render2d/render2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <vector>

#include "cairo_canvas.h"
#include "draw.h"
#include "font.h"
#include "pixel_buffer.h"
#include "png_writer.h"
#include "svg_canvas.h"
#include <cairo-pdf.h>
#include <cairo.h>

#include "apfield/figure/figure_layout.h"

namespace apfield {
namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

/// A fixed creation date: PDF files must not change from run to run.
constexpr const char* kFixedDate = "2000-01-01T00:00:00Z";

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

Error cairo_problem(cairo_status_t status) {
  return {ErrorKind::runtime_failure,
          std::string("Cairo could not draw the figure: ") + cairo_status_to_string(status)};
}

/// Draws `figure` on a fresh context over `surface`, scaled from pt by `scale`.
Result<std::monostate, Error> draw_on(cairo_surface_t* surface, const Figure& figure, double scale,
                                      cairo_font_face_t* font) {
  ContextPtr cr(cairo_create(surface), cairo_destroy);
  // Every pixel painted, including a partly covered last column: image memory is reused.
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  cairo_scale(cr.get(), scale, scale);
  const FigureLayout layout = layout_figure(figure, detail::text_measurer(font));
  detail::CairoCanvas canvas(cr.get(), font);
  detail::draw_figure(canvas, figure, layout);
  cairo_show_page(cr.get());
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS) return cairo_problem(cairo_status(cr.get()));
  return std::monostate{};
}

Result<std::string, Error> render_png(const Figure& figure, double dpi, cairo_font_face_t* font) {
  const double scale = dpi / 72.0;
  const long width = std::lround(figure.width * scale);
  const long height = std::lround(figure.height * scale);
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    return Error{ErrorKind::runtime_failure, "a " + std::to_string(width) + " x " +
                                                 std::to_string(height) +
                                                 " px image is outside the limit of 1 to " +
                                                 std::to_string(kMaxImageSide) + " px a side"};
  }
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, static_cast<int>(width));
  unsigned char* pixels = detail::scratch_memory(
      0, static_cast<std::size_t>(stride) * static_cast<std::size_t>(height));
  if (pixels == nullptr) return Error{ErrorKind::runtime_failure, "out of memory for the image"};
  SurfacePtr surface(
      cairo_image_surface_create_for_data(pixels, CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                          static_cast<int>(height), stride),
      cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return cairo_problem(cairo_surface_status(surface.get()));
  }
  const auto drawn = draw_on(surface.get(), figure, scale, font);
  if (!drawn) return drawn.error();
  return detail::encode_png(surface.get(), dpi);
}

/// Draws the figure on a vector surface and finishes it, so that its stream holds the whole file.
std::optional<Error> draw_vector(cairo_surface_t* surface, const Figure& figure,
                                 cairo_font_face_t* font) {
  const auto drawn = draw_on(surface, figure, 1.0, font);
  if (!drawn) return drawn.error();
  cairo_surface_finish(surface);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    return cairo_problem(cairo_surface_status(surface));
  }
  return std::nullopt;
}

/// Written by apfield's own SVG canvas, not Cairo's SVG surface: Cairo outlines every glyph,
/// and text in an SVG must stay text that editors can change and search.
std::string render_svg(const Figure& figure, cairo_font_face_t* font) {
  const MeasureText measure = detail::text_measurer(font);
  detail::SvgCanvas canvas(figure.width, figure.height, measure);
  detail::draw_figure(canvas, figure, layout_figure(figure, measure));
  return canvas.finish();
}

Result<std::string, Error> render_pdf(const Figure& figure, cairo_font_face_t* font) {
  std::string bytes;
  const SurfacePtr surface(
      cairo_pdf_surface_create_for_stream(append_to_string, &bytes, figure.width, figure.height),
      cairo_surface_destroy);
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, figure.title.c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "apfield");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, kFixedDate);
  if (auto error = draw_vector(surface.get(), figure, font)) return *error;
  return bytes;
}

/// Breaks `text` into lines no wider than `width` pt.
std::vector<std::string> wrap(const std::string& text, double width, double size,
                              const MeasureText& measure) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && measure(candidate, size).width > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

Result<std::string, Error> render_figure(const Figure& figure, ImageFormat format, double dpi) {
  const auto font = detail::figure_font_face();
  if (!font) return font.error();
  switch (format) {
    case ImageFormat::png:
      return render_png(figure, dpi, font.value());
    case ImageFormat::svg:
      return render_svg(figure, font.value());
    case ImageFormat::pdf:
      return render_pdf(figure, font.value());
  }
  std::abort();  // not reached: the switch names every format
}

std::optional<PaperSize> paper_named(std::string_view key) {
  const auto found = std::find_if(kPapers.begin(), kPapers.end(),
                                  [key](const Paper& paper) { return paper.key == key; });
  if (found == kPapers.end()) return std::nullopt;
  return found->size;
}

Result<std::string, Error> render_document(const std::vector<DocumentPage>& pages,
                                           const std::string& title, PaperSize paper_size) {
  return render_document(
      pages.size(), [&pages](std::size_t index) { return &pages[index]; }, title, paper_size);
}

Result<std::string, Error> render_document(std::size_t count, const PageSource& pages,
                                           const std::string& title, PaperSize paper_size) {
  const auto font = detail::figure_font_face();
  if (!font) return font.error();
  const MeasureText measure = detail::text_measurer(font.value());
  const Paper& paper = kPapers[static_cast<std::size_t>(paper_size)];
  constexpr double kMargin = 2.5 / 2.54 * 72.0;  // 2.5 cm
  constexpr double kCaptionSize = 9.5;
  constexpr double kCaptionLine = 13.0;
  constexpr double kCaptionGap = 10.0;  // between the figure and its caption
  const double text_width = paper.width - 2 * kMargin;
  std::string bytes;
  SurfacePtr surface(
      cairo_pdf_surface_create_for_stream(append_to_string, &bytes, paper.width, paper.height),
      cairo_surface_destroy);
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "apfield");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, kFixedDate);
  for (std::size_t index = 0; index < count; ++index) {
    const DocumentPage* next = pages(index);
    if (next == nullptr) return Error{ErrorKind::interrupted, "the document was given up"};
    const DocumentPage& page = *next;
    const std::vector<std::string> caption = wrap(page.caption, text_width, kCaptionSize, measure);
    const double caption_height =
        caption.empty() ? 0.0 : kCaptionGap + kCaptionLine * static_cast<double>(caption.size());
    const double room = paper.height - 2 * kMargin - caption_height;
    const double scale = std::min(text_width / page.figure.width, room / page.figure.height);
    const double figure_x = kMargin + (text_width - scale * page.figure.width) / 2;
    ContextPtr cr(cairo_create(surface.get()), cairo_destroy);
    cairo_rectangle(cr.get(), 0, 0, paper.width, paper.height);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_fill(cr.get());
    detail::CairoCanvas canvas(cr.get(), font.value());
    canvas.save();
    cairo_translate(cr.get(), figure_x, kMargin);
    cairo_scale(cr.get(), scale, scale);
    detail::draw_figure(canvas, page.figure, layout_figure(page.figure, measure));
    canvas.restore();
    const double caption_top = kMargin + scale * page.figure.height + kCaptionGap;
    for (std::size_t i = 0; i < caption.size(); ++i) {
      detail::draw_text(canvas, caption[i], kCaptionSize, kMargin,
                        caption_top + kCaptionSize + kCaptionLine * static_cast<double>(i),
                        detail::Align::left, {0.1, 0.1, 0.1});
    }
    cairo_show_page(cr.get());
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
      return cairo_problem(cairo_status(cr.get()));
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return cairo_problem(cairo_surface_status(surface.get()));
  }
  return bytes;
}

std::string cairo_version() { return cairo_version_string(); }

}  // namespace apfield
