#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "apfield/core/result.h"
#include "apfield/figure/animation_builder.h"
#include "apfield/render2d/render2d.h"

namespace apfield {

/// The file formats animations are written in.
enum class AnimationFormat { gif, webp };

/// "gif" or "webp": the format's name and file extension.
std::string_view to_string(AnimationFormat format);

/// The format named `name`, or empty.
std::optional<AnimationFormat> animation_format_from_string(std::string_view name);

/// The largest animation frame, pixels a side.
inline constexpr int kMaxAnimationSide = 4'000;

/// The most pixels an animation may draw in all (frames times pixels a frame): about two minutes'
/// work. 300 frames of 1,000 x 1,000 px are 0.3 billion.
inline constexpr double kMaxAnimationPixels = 4e9;

/// Told after each frame how many are drawn, of how many; returns whether to go on.
using FrameProgress = std::function<bool(std::size_t done, std::size_t total)>;

/// Draws the animation into a file's bytes, the scene at `dpi` (pixels = pt * dpi / 72) once and
/// then each frame over a copy of it (after the first, only in the rows where it changes, with the
/// pixels a whole drawing gives), handing every frame to the encoder as it is drawn: memory
/// holds a few frames, never all of them. The same animation gives the same bytes on every run.
/// GIF frames share one palette, chosen by median cut from the first and last frames and used
/// without dithering, so that the field stays clean. Fails as interrupted when `progress` says
/// not to go on.
Result<std::string, Error> render_animation(const Animation& animation, AnimationFormat format,
                                            double dpi, const FrameProgress& progress = {});

}  // namespace apfield
