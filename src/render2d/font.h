#pragma once

#include <string>

#include <cairo.h>

#include "apfield/figure/figure_layout.h"
#include "apfield/render2d/render2d.h"

namespace apfield::detail {

/// The one font face every figure uses, loaded from a fixed file so that text looks and measures
/// the same on every machine. Shared by all threads (Cairo locks the FreeType face); never freed.
Result<cairo_font_face_t*, Error> figure_font_face();

/// Puts the figure font at `size` pt on `cr`, with metric hinting off so that text measures the
/// same at every output resolution.
void use_figure_font(cairo_t* cr, cairo_font_face_t* face, double size);

/// Measures text with the figure font (what layout_figure needs).
MeasureText text_measurer(cairo_font_face_t* face);

}  // namespace apfield::detail
