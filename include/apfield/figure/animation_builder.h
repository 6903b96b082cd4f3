#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_builder.h"

namespace apfield {

// An Animation is plain data, like a Figure: a scene drawn once, and frames that each say up to
// which step the runs' tracks are drawn over it. The tracks are held once, whole, and each frame
// only names its step, so that the description grows with the run, not with the run times the
// number of frames.

/// One run drawn step by step over a panel: its trail grows, its robot moves at the trail's head.
struct Track {
  std::size_t panel = 0;  ///< index into the scene's panels
  Path trail;             ///< one point per step (and one value, when coloured by time or speed)
  Lines robot;            ///< the robot's glyph: one closed outline per step
};

/// One picture of the animation.
struct AnimationFrame {
  std::size_t step = 0;               ///< tracks are drawn up to this step, or to their last
  double duration = 0.04;             ///< s on screen
  std::vector<std::string> headings;  ///< one per panel, drawn above it: the clock, the outcome
};

/// A layer drawn over the tracks (a marker, the goal): on every frame, or on the last only.
struct Overlay {
  Layer layer;
  bool last_frame_only = false;  ///< the runs' end markers
};

/// What an animation shows.
struct Animation {
  /// Drawn once under every frame: what does not move (the field, the obstacles). Its panels'
  /// titles are replaced by the frames' headings.
  Figure scene;
  std::vector<Track> tracks;
  std::vector<std::vector<Overlay>> overlays;  ///< per panel, in drawing order
  std::vector<AnimationFrame> frames;          ///< at least one
};

/// How an animation plays.
struct AnimationTiming {
  double fps = 25.0;
  std::optional<double> duration;  ///< s of motion; unset: the simulated time, within 4 to 12 s
  std::optional<int> stride;       ///< steps per frame; when set, `duration` is ignored
  double hold = 2.0;               ///< s the last frame stays, showing the outcome
};

/// Limits that keep an animation's run time and file bounded.
inline constexpr double kMaxAnimationFps = 50.0;       ///< GIF delays are in 1/100 s; players slow
                                                       ///< anything shorter than 2/100 s to 1/10 s
inline constexpr double kMaxAnimationSeconds = 600.0;  ///< duration and hold, each
inline constexpr std::size_t kMaxAnimationFrames = 5'000;

/// The frames' steps and durations for a run of `steps` steps of `dt` s: frame k shows step
/// k * stride, the last the last step; or, as bad_input, what is wrong with the timing: a
/// sentence naming the limit or the value.
Result<std::vector<AnimationFrame>, Error> plan_frames(std::size_t steps, double dt,
                                                       const AnimationTiming& timing);

/// Builds the animation of the runs as build_figure() draws them: one run, several overlaid, or
/// one per panel. The last frame shows what the static figure shows, with the robot's glyph at
/// every run's end and the frames' heading over each panel; the first shows the robots at their
/// starts. Precondition: at least one run.
Result<Animation, Error> build_animation(const FigureSpec& spec, const std::vector<FigureRun>& runs,
                                         const AnimationTiming& timing);

/// Whether a figure of this spec draws trajectories that an animation can show: a map that
/// shows the path.
bool animates(const FigureSpec& spec);

}  // namespace apfield
