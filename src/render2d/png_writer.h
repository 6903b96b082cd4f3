#pragma once

#include <string>

#include <cairo.h>

#include "apfield/render2d/render2d.h"

namespace apfield::detail {

/// Encodes an opaque ARGB32 Cairo image as an 8-bit RGB PNG with `dpi` in its pHYs chunk.
/// Rows are unfiltered and compressed by zlib at level 1 in fixed bands on several threads: for
/// an 800 x 800 figure about 3 ms against Cairo's own writer's 15, for a somewhat larger file,
/// and byte-identical from run to run and machine to machine (no time chunk, no per-core split).
Result<std::string, Error> encode_png(cairo_surface_t* image, double dpi);

}  // namespace apfield::detail
