#pragma once

#include <array>
#include <functional>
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

/// The page sizes of a PDF document.
enum class PaperSize { a4, letter };

/// One paper size: how the command line spells it and its size.
struct Paper {
  PaperSize size;
  std::string_view key;
  double width;   ///< pt
  double height;  ///< pt
};

/// Every paper size, in the order of `PaperSize`.
inline constexpr std::array kPapers{
    Paper{PaperSize::a4, "a4", 595.2756, 841.8898},  // 210 x 297 mm
    Paper{PaperSize::letter, "letter", 612.0, 792.0},
};

/// The paper spelled `key` ("a4"), or nothing when none is.
std::optional<PaperSize> paper_named(std::string_view key);

/// A multi-page PDF, every page of `paper`'s size with margins of 2.5 cm: one figure a page,
/// scaled to the text width (or down to fit the page's height), its caption set beneath it as
/// text, wrapped to the text width. The document title goes in its metadata.
Result<std::string, Error> render_document(const std::vector<DocumentPage>& pages,
                                           const std::string& title,
                                           PaperSize paper = PaperSize::a4);

/// Page `index` of a document, once it is ready (the call may wait for it); null to give up the
/// document.
using PageSource = std::function<const DocumentPage*(std::size_t index)>;

/// render_document of `count` pages asked of `pages` in order, each drawn as soon as it comes:
/// the same bytes as when all of them are given at once. Interrupted when `pages` gives up.
Result<std::string, Error> render_document(std::size_t count, const PageSource& pages,
                                           const std::string& title,
                                           PaperSize paper = PaperSize::a4);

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
