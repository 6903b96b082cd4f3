#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "palette.h"

#include "apfield/render2d/render2d.h"

namespace apfield::detail {

/// A rectangle of pixels: its top-left corner and size.
struct PixelRect {
  int left = 0;
  int top = 0;
  int width = 0;
  int height = 0;
};

/// Turns frames into an animated image file, one frame at a time: it keeps the previous frame,
/// never all of them.
class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;

  /// Adds a frame, an opaque Cairo ARGB32 image of the animation's size, shown for `duration` s,
  /// whose pixels outside `changed` are those of the frame before (the first frame's rectangle
  /// is the whole frame). Returns what went wrong, if anything did.
  virtual std::optional<std::string> add(const unsigned char* pixels, int stride, double duration,
                                         const PixelRect& changed) = 0;

  /// The whole file.
  virtual Result<std::string, Error> finish() = 0;
};

/// An animated GIF that loops forever, in one global palette of up to 255 colours (the 256th
/// index is transparency): each frame after the first holds only the rectangle that changed, its
/// unchanged pixels transparent. Delays are rounded to 1/100 s so that their running total stays
/// within 1/200 s of the true time.
std::unique_ptr<FrameEncoder> gif_encoder(int width, int height, std::vector<Rgb> palette);

/// A lossless animated WebP that loops forever, with delays in milliseconds.
std::unique_ptr<FrameEncoder> webp_encoder(int width, int height);

}  // namespace apfield::detail
