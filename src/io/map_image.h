#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace apfield::detail {

/// The size and sample layout of a map image, as its header states it.
struct ImageShape {
  int width = 0;
  int height = 0;
  int channels = 1;               ///< 1 grey, 2 grey and alpha, 3 RGB, 4 RGB and alpha
  std::uint32_t max_value = 255;  ///< the sample value of full white (and of opaque alpha)
};

/// Receives an image as a reader decodes it: the shape once, then each row from the top.
class ImageRowSink {
 public:
  virtual ~ImageRowSink() = default;
  /// Called once, with a shape within kMaxMapCells, before any row.
  virtual void start(const ImageShape& shape) = 0;
  /// Row `row` (0 = the image's top row): width * channels samples, each at most max_value.
  virtual void take_row(int row, std::span<const std::uint16_t> samples) = 0;
};

/// What is wrong with an image of `width` x `height` pixels as a map: none, or too few or too
/// many cells (kMaxMapCells), or a side longer than kMaxDistanceTransformSide. Checked on the
/// header's claim, before anything is allocated.
std::optional<std::string> check_map_image_size(std::uint64_t width, std::uint64_t height);

}  // namespace apfield::detail
