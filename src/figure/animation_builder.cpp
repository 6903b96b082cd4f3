#include "apfield/figure/animation_builder.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "figure_parts.h"

#include "apfield/core/outcome.h"
#include "apfield/figure/ticks.h"

namespace apfield {
namespace {

using detail::FigureBuilder;

/// Without a duration, the animation plays the simulated time, kept within these bounds: the
/// lab's 3-s runs would flash by, and a 100-s run would bore.
constexpr double kShortestPlay = 4.0;
constexpr double kLongestPlay = 12.0;

/// Enough decimals for the clock to move on every step of `dt`.
int clock_decimals(double dt) {
  int decimals = 0;
  while (decimals < 4 && std::abs(std::round(dt * std::pow(10.0, decimals)) -
                                  dt * std::pow(10.0, decimals)) > 1e-6) {
    ++decimals;
  }
  return decimals;
}

std::string clock(std::size_t step, double dt) {
  return "t = " + format_tick(static_cast<double>(step) * dt, clock_decimals(dt)) + " s";
}

/// The steps of a run that can be drawn: up to its first position that is not finite (a run that
/// diverged records the overflow that ended it).
std::size_t drawable_states(const FigureRun& run) {
  const auto& states = run.result->trajectory.states;
  const auto bad = std::find_if(states.begin(), states.end(), [](const RobotState& state) {
    return !std::isfinite(state.position.x()) || !std::isfinite(state.position.y()) ||
           !std::isfinite(state.heading);
  });
  return static_cast<std::size_t>(bad - states.begin());
}

/// The runs' outcomes in a few words: "reached", or "2 reached, 1 collided".
std::string outcomes_words(const std::vector<const FigureRun*>& runs) {
  std::map<std::string, int> counts;
  std::vector<std::string> order;
  for (const FigureRun* run : runs) {
    const std::string words(outcome_label(run->result->outcome));
    if (counts[words]++ == 0) order.push_back(words);
  }
  if (runs.size() == 1) return order.front();
  if (order.size() == 1) return "all " + order.front();
  std::string text;
  for (const std::string& words : order) {
    text += (text.empty() ? "" : ", ") + std::to_string(counts[words]) + " " + words;
  }
  return text;
}

class AnimationBuilder {
 public:
  AnimationBuilder(const FigureSpec& spec, int columns) : builder_(spec, columns) {}

  /// The field, obstacles and furniture of a panel over `scenario`, and its empty overlay list.
  Axes scene_axes(Animation& animation, const Scenario& scenario, bool obstacles) const {
    Axes axes = builder_.base_axes(scenario);
    builder_.add_background(axes, scenario);
    if (obstacles) builder_.add_obstacles(axes, scenario);
    animation.overlays.emplace_back();
    return axes;
  }

  Track track(std::size_t panel, const FigureRun& run, const Color& color, const std::string& label,
              Axes& axes, bool colorbar) const {
    Track track{.panel = panel, .trail = builder_.path_layer(run, color, label)};
    if (colorbar && track.trail.scale) axes.colorbar = track.trail.scale;
    const std::size_t drawable = drawable_states(run);
    track.trail.points.resize(drawable);
    if (!track.trail.values.empty()) track.trail.values.resize(drawable);
    const bool heading = std::holds_alternative<UnicycleRobot>(run.scenario->simulation.robot);
    const double radius = run.scenario->simulation.field.environment.robot_radius;
    if (!heading && radius > 0) {
      track.robot = body_track(run, drawable, radius);
      return track;
    }
    // The unicycle is its pose glyph; a point robot is the robot mark, a triangle unlike the
    // start's circle.
    const MarkStyle& mark = mark_style(Mark::robot);
    track.robot =
        Lines{.stroke = {heading ? palette::kPoseEdge : mark.edge, builder_.marks().pose_edge},
              .closed = true,
              .fill = heading ? palette::kPoseFill : mark.fill,
              .label = heading ? "robot pose" : std::string(mark.label),
              .legend_outline = heading ? OutlineKind::pose : OutlineKind::triangle};
    const double size = builder_.pose_size(*run.scenario);
    const auto& states = run.result->trajectory.states;
    for (std::size_t k = 0; k < drawable; ++k) {
      track.robot.polylines.push_back(heading ? FigureBuilder::pose_outline(states[k], size)
                                              : triangle(states[k].position, 0.22 * size));
    }
    return track;
  }

  /// A point robot with a size moves as its disc to scale, in the robot mark's colours.
  Lines body_track(const FigureRun& run, std::size_t drawable, double radius) const {
    const MarkStyle& mark = mark_style(Mark::robot);
    Lines body{.stroke = {mark.edge, builder_.marks().pose_edge},
               .closed = true,
               .fill = mark.fill,
               .label = "robot, r = " + readable(radius) + " m"};
    const auto& states = run.result->trajectory.states;
    for (std::size_t k = 0; k < drawable; ++k) {
      body.polylines.push_back(FigureBuilder::circle_outline(states[k].position, radius, 48));
    }
    return body;
  }

  /// Obstacles that differ between overlaid runs, as build_figure outlines them.
  void add_outlines(Axes& axes, const Scenario& scenario, const Color& color) const {
    builder_.add_obstacle_outlines(axes, scenario, color);
  }

  /// What is drawn over the tracks, in the static figure's order: the start pose, the start
  /// marker, the goal, the ends (on the last frame), the critical points of U and the goal's
  /// tolerance.
  void add_overlays(Animation& animation, const std::vector<const FigureRun*>& runs) const {
    const Scenario& scenario = *runs.front()->scenario;
    std::vector<Overlay>& overlays = animation.overlays.back();
    auto append = [&overlays](Axes& axes, bool last_frame_only) {
      for (Layer& layer : axes.layers) overlays.push_back({std::move(layer), last_frame_only});
    };
    Axes start;
    if (runs.size() == 1) builder_.add_start_pose(start, *runs.front());
    builder_.add_start(start, scenario);
    builder_.add_goal(start, scenario);
    append(start, false);
    Axes ends;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      builder_.add_end(
          ends, *runs[i],
          runs.size() == 1 ? mark_style(Mark::end).fill : detail::series_color(i, runs.size()));
    }
    append(ends, true);
    Axes on_top;
    builder_.add_critical_points(on_top, *runs.front());
    builder_.add_goal_tolerance(on_top, scenario);
    append(on_top, false);
  }

 private:
  /// The robot mark's triangle about `center`, `half_width` m from its axis to a base corner, in
  /// the proportions of the triangle marker.
  static std::vector<Vec2> triangle(const Vec2& center, double half_width) {
    return {center + half_width * Vec2(0.0, 1.15), center + half_width * Vec2(1.0, -0.75),
            center + half_width * Vec2(-1.0, -0.75)};
  }

  FigureBuilder builder_;
};

}  // namespace

bool animates(const FigureSpec& spec) {
  return spec.kind == FigureKind::map && spec.shows(FigureElement::path);
}

Result<std::vector<AnimationFrame>, Error> plan_frames(std::size_t steps, double dt,
                                                       const AnimationTiming& timing) {
  if (!(timing.fps > 0 && timing.fps <= kMaxAnimationFps)) {
    return Error{ErrorKind::bad_input, "the frame rate must be more than 0 and at most " +
                                           format_tick(kMaxAnimationFps, 0) + " frames per second"};
  }
  if (timing.duration && !(*timing.duration > 0 && *timing.duration <= kMaxAnimationSeconds)) {
    return Error{ErrorKind::bad_input, "the duration must be more than 0 and at most " +
                                           format_tick(kMaxAnimationSeconds, 0) + " s"};
  }
  if (!(timing.hold >= 0 && timing.hold <= kMaxAnimationSeconds)) {
    return Error{ErrorKind::bad_input,
                 "the hold must be from 0 to " + format_tick(kMaxAnimationSeconds, 0) + " s"};
  }
  if (timing.stride && *timing.stride < 1) {
    return Error{ErrorKind::bad_input, "the stride must be at least 1 step per frame"};
  }
  std::size_t stride = 1;
  if (timing.stride) {
    stride = static_cast<std::size_t>(*timing.stride);
  } else {
    const double play = timing.duration.value_or(
        std::clamp(static_cast<double>(steps) * dt, kShortestPlay, kLongestPlay));
    const double wanted = std::max(1.0, std::round(play * timing.fps));
    stride = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil(static_cast<double>(steps) / wanted)));
  }
  const std::size_t count = steps / stride + (steps % stride != 0 ? 1 : 0) + 1;
  if (count > kMaxAnimationFrames) {
    return Error{ErrorKind::bad_input,
                 std::to_string(count) + " frames is more than the " +
                     std::to_string(kMaxAnimationFrames) +
                     " an animation may have: take more steps per frame or a shorter "
                     "duration"};
  }
  std::vector<AnimationFrame> frames(count);
  for (std::size_t k = 0; k < count; ++k) {
    frames[k].step = std::min(k * stride, steps);
    frames[k].duration = 1.0 / timing.fps;
  }
  frames[count - 1].duration += timing.hold;
  return frames;
}

Result<Animation, Error> build_animation(const FigureSpec& spec, const std::vector<FigureRun>& runs,
                                         const AnimationTiming& timing) {
  std::size_t steps = 0;
  for (const FigureRun& run : runs) {
    steps = std::max(steps, std::max<std::size_t>(drawable_states(run), 1) - 1);
  }
  const double dt = runs.front().scenario->simulation.settings.dt;
  auto frames = plan_frames(steps, dt, timing);
  if (!frames) return frames.error();

  const int columns = detail::panel_columns(spec, runs.size());
  const bool panels = columns > 1 || (runs.size() > 1 && spec.layout == VariationLayout::panels);
  const AnimationBuilder builder(spec, columns);
  Animation animation;
  Figure& scene = animation.scene;
  const FigurePage page = figure_page(spec, PageShape::square);
  scene.width = page.width;
  scene.height = page.height;
  scene.typography = spec.look().typography;
  scene.title = spec.title.empty() ? runs.front().scenario->title : spec.title;
  if (spec.parameters) scene.subtitle = common_parameter_line(runs);
  scene.legend = spec.legend;
  animation.frames = std::move(frames).value();

  // Each panel's runs, and the label its headings begin with.
  std::vector<std::vector<const FigureRun*>> panel_runs;
  std::vector<std::string> labels;
  if (panels) {
    scene.columns = columns;
    scene.panel_letters = true;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      Axes axes = builder.scene_axes(animation, *runs[i].scenario, true);
      animation.tracks.push_back(
          builder.track(i, runs[i], palette::kPath, "trajectory", axes, true));
      scene.panels.push_back(std::move(axes));
      panel_runs.push_back({&runs[i]});
      labels.push_back(runs[i].label);
      builder.add_overlays(animation, panel_runs.back());
    }
  } else {
    const bool shared = detail::same_obstacles(runs);
    Axes axes = builder.scene_axes(animation, *runs.front().scenario, shared);
    std::vector<const FigureRun*> all;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const bool alone = runs.size() == 1;
      const Color color = alone ? palette::kPath : detail::series_color(i, runs.size());
      if (!shared) builder.add_outlines(axes, *runs[i].scenario, color);
      animation.tracks.push_back(
          builder.track(0, runs[i], color, alone ? "trajectory" : runs[i].label, axes, i == 0));
      all.push_back(&runs[i]);
    }
    scene.panels.push_back(std::move(axes));
    panel_runs.push_back(all);
    labels.emplace_back();
    builder.add_overlays(animation, all);
  }

  for (std::size_t p = 0; p < panel_runs.size(); ++p) {
    const double panel_dt = panel_runs[p].front()->scenario->simulation.settings.dt;
    const std::string prefix = labels[p].empty() ? "" : labels[p] + ": ";
    for (AnimationFrame& frame : animation.frames) {
      frame.headings.push_back(prefix + clock(frame.step, panel_dt));
    }
    animation.frames.back().headings.back() += " · " + outcomes_words(panel_runs[p]);
  }
  return animation;
}

}  // namespace apfield
