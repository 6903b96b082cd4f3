#include "apfield/render2d/animation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "cairo_canvas.h"
#include "draw.h"
#include "font.h"
#include "frame_encoder.h"
#include "palette.h"
#include "pixel_buffer.h"
#include <cairo.h>

#include "apfield/figure/figure_layout.h"

namespace apfield {
namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

/// Index 255 of a GIF's palette is its transparency.
constexpr std::size_t kGifColors = 255;

Error cairo_problem(cairo_status_t status) {
  return {ErrorKind::runtime_failure,
          std::string("Cairo could not draw the animation: ") + cairo_status_to_string(status)};
}

/// The part of a track a frame shows: its trail up to the step, and its robot there.
struct TrackAt {
  Path trail;
  Lines robot;
};

TrackAt track_at(const Track& track, std::size_t step) {
  TrackAt shown;
  if (track.robot.polylines.empty()) return shown;
  const std::size_t last = std::min(step, track.robot.polylines.size() - 1);
  const auto points = static_cast<std::ptrdiff_t>(std::min(last + 1, track.trail.points.size()));
  shown.trail =
      Path{.stroke = track.trail.stroke, .scale = track.trail.scale, .casing = track.trail.casing};
  shown.trail.points.assign(track.trail.points.begin(), track.trail.points.begin() + points);
  if (track.trail.values.size() == track.trail.points.size()) {
    shown.trail.values.assign(track.trail.values.begin(), track.trail.values.begin() + points);
  }
  shown.robot = Lines{.stroke = track.robot.stroke,
                      .closed = track.robot.closed,
                      .fill = track.robot.fill,
                      .label = track.robot.label,
                      .legend_outline = track.robot.legend_outline};
  shown.robot.polylines.push_back(track.robot.polylines[last]);
  return shown;
}

/// What the layout is computed from: the scene with everything any frame draws, so that the
/// legend lists all of it and an inside legend covers none of it, and with each panel's widest
/// heading, so that the room above the panels fits every frame's.
Figure layout_figure_of(const Animation& animation, const MeasureText& measure) {
  Figure figure = animation.scene;
  for (const Track& track : animation.tracks) {
    std::vector<Layer>& layers = figure.panels[track.panel].layers;
    layers.emplace_back(track.trail);
    layers.emplace_back(track.robot);
  }
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    std::vector<Layer>& layers = figure.panels[p].layers;
    if (p < animation.overlays.size()) {
      for (const Overlay& overlay : animation.overlays[p]) layers.push_back(overlay.layer);
    }
    double widest = -1;
    for (const AnimationFrame& frame : animation.frames) {
      if (p >= frame.headings.size()) continue;
      const double width = measure(frame.headings[p], figure.typography.panel_title).width;
      if (width > widest) {
        widest = width;
        figure.panels[p].title = frame.headings[p];
      }
    }
  }
  return figure;
}

/// Draws frames over a copy of the scene, which is drawn once.
class FramePainter {
 public:
  FramePainter(const Animation& animation, cairo_font_face_t* font, double scale)
      : animation_(animation),
        font_(font),
        scale_(scale),
        layout_(layout_figure(layout_figure_of(animation, detail::text_measurer(font)),
                              detail::text_measurer(font))) {}

  /// Draws the scene, without headings (each frame draws its own).
  Result<std::monostate, Error> paint_scene(cairo_surface_t* surface) const {
    Figure scene = animation_.scene;
    for (Axes& axes : scene.panels) axes.title.clear();
    scene.panel_letters = false;
    ContextPtr cr(cairo_create(surface), cairo_destroy);
    // Every pixel painted, including a partly covered last column: the memory is reused.
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cairo_scale(cr.get(), scale_, scale_);
    detail::CairoCanvas canvas(cr.get(), font_);
    detail::draw_figure(canvas, scene, layout_);
    cairo_surface_flush(surface);
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
      return cairo_problem(cairo_status(cr.get()));
    return std::monostate{};
  }

  /// Draws frame `index` over `surface`, which holds the scene.
  Result<std::monostate, Error> paint_frame(cairo_surface_t* surface, std::size_t index) const {
    const AnimationFrame& frame = animation_.frames[index];
    const bool last = index + 1 == animation_.frames.size();
    ContextPtr cr(cairo_create(surface), cairo_destroy);
    cairo_scale(cr.get(), scale_, scale_);
    detail::CairoCanvas canvas(cr.get(), font_);
    std::vector<TrackAt> shown;
    for (const Track& track : animation_.tracks) shown.push_back(track_at(track, frame.step));
    for (std::size_t p = 0; p < animation_.scene.panels.size(); ++p) {
      const AxesLayout& panel = layout_.panels[p];
      // Every trail first, then every robot: no robot is hidden under another run's trail.
      for (std::size_t t = 0; t < shown.size(); ++t) {
        if (animation_.tracks[t].panel == p) draw(canvas, shown[t].trail, panel);
      }
      for (std::size_t t = 0; t < shown.size(); ++t) {
        if (animation_.tracks[t].panel == p) draw(canvas, shown[t].robot, panel);
      }
      if (p < animation_.overlays.size()) {
        for (const Overlay& overlay : animation_.overlays[p]) {
          if (last || !overlay.last_frame_only) draw(canvas, overlay.layer, panel);
        }
      }
      const std::string heading = p < frame.headings.size() ? frame.headings[p] : std::string();
      detail::draw_heading(canvas, heading,
                           animation_.scene.panel_letters ? detail::panel_letter(p) : std::string(),
                           panel, layout_.typography.panel_title);
    }
    cairo_surface_flush(surface);
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
      return cairo_problem(cairo_status(cr.get()));
    return std::monostate{};
  }

 private:
  static void draw(detail::Canvas& canvas, const Layer& layer, const AxesLayout& panel) {
    detail::draw_layer(canvas, layer, panel);
  }

  const Animation& animation_;
  cairo_font_face_t* font_;
  double scale_;
  FigureLayout layout_;
};

/// An image surface over memory kept for reuse (see scratch_memory).
struct Canvas {
  unsigned char* pixels = nullptr;
  int stride = 0;
  std::size_t bytes = 0;
  SurfacePtr surface{nullptr, cairo_surface_destroy};
};

Result<Canvas, Error> canvas(std::size_t slot, int width, int height) {
  Canvas canvas;
  canvas.stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, width);
  canvas.bytes = static_cast<std::size_t>(canvas.stride) * static_cast<std::size_t>(height);
  canvas.pixels = detail::scratch_memory(slot, canvas.bytes);
  if (canvas.pixels == nullptr)
    return Error{ErrorKind::runtime_failure, "out of memory for the animation's frames"};
  canvas.surface.reset(cairo_image_surface_create_for_data(canvas.pixels, CAIRO_FORMAT_ARGB32,
                                                           width, height, canvas.stride));
  if (cairo_surface_status(canvas.surface.get()) != CAIRO_STATUS_SUCCESS) {
    return cairo_problem(cairo_surface_status(canvas.surface.get()));
  }
  return canvas;
}

/// The GIF palette: the colours of the scene and of the last frame, which between them hold
/// nearly every colour any frame shows.
Result<std::vector<detail::Rgb>, Error> gif_palette(const FramePainter& painter,
                                                    const Canvas& scene, const Canvas& frame,
                                                    std::size_t last, int width, int height) {
  detail::ColorHistogram histogram;
  detail::count_colors(scene.pixels, width, height, scene.stride, histogram);
  std::memcpy(frame.pixels, scene.pixels, scene.bytes);
  cairo_surface_mark_dirty(frame.surface.get());
  const auto painted = painter.paint_frame(frame.surface.get(), last);
  if (!painted) return painted.error();
  detail::count_colors(frame.pixels, width, height, frame.stride, histogram);
  return detail::median_cut_palette(histogram, kGifColors);
}

}  // namespace

std::string_view to_string(AnimationFormat format) {
  return format == AnimationFormat::gif ? "gif" : "webp";
}

std::optional<AnimationFormat> animation_format_from_string(std::string_view name) {
  if (name == "gif") return AnimationFormat::gif;
  if (name == "webp") return AnimationFormat::webp;
  return std::nullopt;
}

Result<std::string, Error> render_animation(const Animation& animation, AnimationFormat format,
                                            double dpi, const FrameProgress& progress) {
  if (animation.frames.empty() || animation.scene.panels.empty()) {
    return Error{ErrorKind::runtime_failure, "an animation needs at least one frame and one panel"};
  }
  const double scale = dpi / 72.0;
  const long width = std::lround(animation.scene.width * scale);
  const long height = std::lround(animation.scene.height * scale);
  if (!(width >= 1 && height >= 1 && width <= kMaxAnimationSide && height <= kMaxAnimationSide)) {
    return Error{ErrorKind::runtime_failure, "a " + std::to_string(width) + " x " +
                                                 std::to_string(height) +
                                                 " px animation is outside the limit of 1 to " +
                                                 std::to_string(kMaxAnimationSide) + " px a side"};
  }
  const double work = static_cast<double>(animation.frames.size()) * static_cast<double>(width) *
                      static_cast<double>(height);
  if (work > kMaxAnimationPixels) {
    return Error{ErrorKind::runtime_failure,
                 std::to_string(animation.frames.size()) + " frames of " + std::to_string(width) +
                     " x " + std::to_string(height) +
                     " px are more than the limit of 4 billion pixels in all: take a smaller "
                     "size or fewer frames"};
  }
  const auto font = detail::figure_font_face();
  if (!font) return font.error();
  const int w = static_cast<int>(width);
  const int h = static_cast<int>(height);
  auto scene = canvas(0, w, h);
  if (!scene) return scene.error();
  auto frame = canvas(1, w, h);
  if (!frame) return frame.error();

  const FramePainter painter(animation, font.value(), scale);
  if (auto painted = painter.paint_scene(scene.value().surface.get()); !painted) {
    return painted.error();
  }
  std::unique_ptr<detail::FrameEncoder> encoder;
  if (format == AnimationFormat::gif) {
    auto palette =
        gif_palette(painter, scene.value(), frame.value(), animation.frames.size() - 1, w, h);
    if (!palette) return palette.error();
    encoder = detail::gif_encoder(w, h, std::move(palette).value());
  } else {
    encoder = detail::webp_encoder(w, h);
  }
  for (std::size_t k = 0; k < animation.frames.size(); ++k) {
    std::memcpy(frame.value().pixels, scene.value().pixels, scene.value().bytes);
    cairo_surface_mark_dirty(frame.value().surface.get());
    if (auto painted = painter.paint_frame(frame.value().surface.get(), k); !painted) {
      return painted.error();
    }
    if (auto problem = encoder->add(frame.value().pixels, frame.value().stride,
                                    animation.frames[k].duration)) {
      return Error{ErrorKind::runtime_failure, *problem};
    }
    if (progress && !progress(k + 1, animation.frames.size()))
      return Error{ErrorKind::interrupted, "stopped"};
  }
  return encoder->finish();
}

}  // namespace apfield
