#include "map_image.h"

#include "apfield/io/occupancy_map.h"

namespace apfield::detail {

std::optional<std::string> check_map_image_size(std::uint64_t width, std::uint64_t height) {
  if (width == 0 || height == 0) {
    return "has no pixels (" + std::to_string(width) + " x " + std::to_string(height) + ")";
  }
  // Each side is checked alone first, so that the product cannot overflow.
  const bool too_large =
      width > kMaxMapCells || height > kMaxMapCells || width * height > kMaxMapCells;
  if (too_large) {
    return "claims " + std::to_string(width) + " x " + std::to_string(height) +
           " pixels, more than the limit of " + std::to_string(kMaxMapCells) + " map cells";
  }
  return std::nullopt;
}

}  // namespace apfield::detail
