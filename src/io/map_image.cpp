#include "map_image.h"

#include "apfield/core/distance_transform.h"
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
  // A strip within the cell limit can still be too long for the distance transform's integers.
  const auto side = static_cast<std::uint64_t>(kMaxDistanceTransformSide);
  if (width > side || height > side) {
    return "is " + std::to_string(width) + " x " + std::to_string(height) +
           " pixels, more than the limit of " + std::to_string(side) +
           " cells a side (the distance to its obstacles is computed in 32-bit integers)";
  }
  return std::nullopt;
}

}  // namespace apfield::detail
