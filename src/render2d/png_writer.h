#pragma once

#include <string>

#include <cairo.h>

#include "apfield/render2d.h"

namespace apfield::detail {

/// Encodes an opaque ARGB32 Cairo image as an RGB PNG with `dpi` recorded in its pHYs chunk.
/// zlib level 1 with no row filters: about twice as fast as Cairo's own writer for a file a
/// third larger, and still byte-identical run to run (no time chunk).
Result<std::string, RenderError> encode_png(cairo_surface_t* image, double dpi);

}  // namespace apfield::detail
