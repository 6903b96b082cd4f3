#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/image_format.h"

namespace apfield {

/// The largest PNG the renderer writes, pixels a side.
inline constexpr int kMaxImageSide = 10'000;

/// Draws the figure into a file's bytes. PNG is width x height pt at `dpi` (pixels = pt * dpi /
/// 72); SVG and PDF are in pt, SVG with its labels as <text> in DejaVu Sans and PDF with the font
/// embedded. The same figure gives the same bytes on every run. Fails (with a runtime_failure
/// naming the cause) when the font cannot be loaded or Cairo reports an error.
Result<std::string, Error> render_figure(const Figure& figure, ImageFormat format,
                                         double dpi = 100.0);

/// One page of a PDF document: a figure with its caption beneath it.
struct DocumentPage {
  Figure figure;
  std::string caption;
};

/// A multi-page PDF, one figure and caption a page, with the document title in its metadata.
Result<std::string, Error> render_document(const std::vector<DocumentPage>& pages,
                                           const std::string& title);

/// The version of Cairo in use, e.g. "1.16.0".
std::string cairo_version();

/// The font every figure is drawn with: its file and the version the font itself declares.
struct FontInfo {
  std::string file;
  std::string family;
  std::string version;
};

/// The figure font's description, or the reason it cannot be loaded.
Result<FontInfo, Error> figure_font();

}  // namespace apfield
