#pragma once

#include <istream>
#include <optional>
#include <string>

#include "map_image.h"

namespace apfield::detail {

/// Reads a PGM image (binary P5 or plain P2; maxval 1 to 65535, so 8 or 16 bits a sample) from
/// `in` into `sink`, streaming its rows. The header follows netpbm: fields separated by
/// whitespace, comments from '#' to the end of a line, one whitespace byte between maxval and a
/// P5 raster. Returns what is wrong with the file (malformed, truncated, too large), or nothing.
std::optional<std::string> read_pgm(std::istream& in, ImageRowSink& sink);

}  // namespace apfield::detail
