#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "map_image.h"

namespace apfield::detail {

/// Reads a non-interlaced PNG image (grey or RGB, with or without alpha; palette images and tRNS
/// transparency are expanded to those; 8 or 16 bits a sample) from `file`, positioned at its
/// start, into `sink` one row at a time. Returns what is wrong with the file, or nothing.
std::optional<std::string> read_map_png(std::FILE* file, ImageRowSink& sink);

}  // namespace apfield::detail
