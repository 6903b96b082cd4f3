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

/// The trail points a frame at `step` shows: its points up to the step.
std::size_t shown_points(const Track& track, std::size_t step) {
  if (track.robot.polylines.empty()) return 0;
  const std::size_t last = std::min(step, track.robot.polylines.size() - 1);
  return std::min(last + 1, track.trail.points.size());
}

/// The trail's points [first, last), in its style.
Path trail_part(const Path& trail, std::size_t first, std::size_t last) {
  Path part{.stroke = trail.stroke, .scale = trail.scale, .casing = trail.casing};
  const auto from = static_cast<std::ptrdiff_t>(first);
  const auto to = static_cast<std::ptrdiff_t>(last);
  part.points.assign(trail.points.begin() + from, trail.points.begin() + to);
  if (trail.values.size() == trail.points.size()) {
    part.values.assign(trail.values.begin() + from, trail.values.begin() + to);
  }
  return part;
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
  shown.trail = trail_part(track.trail, 0, shown_points(track, step));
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

/// Draws frames over a copy of the scene, which is drawn once. A frame after the first need only
/// be drawn where it differs from the one before: there the scene is put back and the frame drawn
/// clipped to it, which gives there the pixels a whole drawing gives.
class FramePainter {
 public:
  FramePainter(const Animation& animation, cairo_font_face_t* font, double scale, int width,
               int height)
      : animation_(animation),
        font_(font),
        scale_(scale),
        width_(width),
        height_(height),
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
    return finished(surface, cr.get());
  }

  /// Draws frame `index` over `surface`, which holds the scene, or within `clip` only, where the
  /// surface holds the scene.
  Result<std::monostate, Error> paint_frame(cairo_surface_t* surface, std::size_t index,
                                            const std::optional<detail::PixelRect>& clip) const {
    ContextPtr cr(cairo_create(surface), cairo_destroy);
    if (clip) {
      cairo_rectangle(cr.get(), clip->left, clip->top, clip->width, clip->height);
      cairo_clip(cr.get());
    }
    cairo_scale(cr.get(), scale_, scale_);
    detail::CairoCanvas canvas(cr.get(), font_);
    draw_frame(canvas, index);
    return finished(surface, cr.get());
  }

  /// The rows where frame `index` can differ from frame `before`, as full-width bands, top to
  /// bottom and apart: where either draws a robot or a heading, and where a trail grows. Whole
  /// rows, because Cairo's rasteriser weighs a pixel's coverage by the edges crossing its row:
  /// clipped to a band of rows it gives their pixels exactly, clipped to a box it does not.
  std::vector<detail::PixelRect> changes(std::size_t before, std::size_t index) const {
    const std::size_t from = animation_.frames[before].step;
    const std::size_t to = animation_.frames[index].step;
    std::vector<detail::PixelRect> bands;
    auto add = [&](const detail::PixelRect& band) {
      if (band.height > 0) bands.push_back(band);
    };
    for (const Track& track : animation_.tracks) {
      const AxesLayout& panel = layout_.panels[track.panel];
      add(ink_rows([&](detail::Canvas& canvas) {
        draw(canvas, track_at(track, from).robot, panel);
        draw(canvas, track_at(track, to).robot, panel);
        const std::size_t shown = shown_points(track, from);
        const std::size_t showing = shown_points(track, to);
        // From the segment that ended the trail before: its end cap becomes a joint.
        if (showing > shown) {
          draw(canvas, trail_part(track.trail, shown >= 2 ? shown - 2 : 0, showing), panel);
        }
      }));
    }
    for (std::size_t p = 0; p < animation_.scene.panels.size(); ++p) {
      add(ink_rows([&](detail::Canvas& canvas) {
        draw_heading(canvas, before, p);
        draw_heading(canvas, index, p);
      }));
    }
    return merged(std::move(bands));
  }

 private:
  static void draw(detail::Canvas& canvas, const Layer& layer, const AxesLayout& panel) {
    detail::draw_layer(canvas, layer, panel);
  }

  static Result<std::monostate, Error> finished(cairo_surface_t* surface, cairo_t* cr) {
    cairo_surface_flush(surface);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) return cairo_problem(cairo_status(cr));
    return std::monostate{};
  }

  void draw_frame(detail::Canvas& canvas, std::size_t index) const {
    const bool last = index + 1 == animation_.frames.size();
    std::vector<TrackAt> shown;
    const std::size_t step = animation_.frames[index].step;
    for (const Track& track : animation_.tracks) shown.push_back(track_at(track, step));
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
      draw_heading(canvas, index, p);
    }
  }

  void draw_heading(detail::Canvas& canvas, std::size_t index, std::size_t p) const {
    const AnimationFrame& frame = animation_.frames[index];
    const std::string heading = p < frame.headings.size() ? frame.headings[p] : std::string();
    detail::draw_heading(canvas, heading,
                         animation_.scene.panel_letters ? detail::panel_letter(p) : std::string(),
                         layout_.panels[p], layout_.typography.panel_title);
  }

  /// The rows what `draw` draws may touch, as Cairo bounds its ink (by the stroke's widest
  /// reach, the glyphs' boxes), widened by two for anti-aliasing and within the frame.
  template <typename Draw>
  detail::PixelRect ink_rows(const Draw& draw) const {
    SurfacePtr recording(cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, nullptr),
                         cairo_surface_destroy);
    {
      ContextPtr cr(cairo_create(recording.get()), cairo_destroy);
      cairo_scale(cr.get(), scale_, scale_);
      detail::CairoCanvas canvas(cr.get(), font_);
      draw(canvas);
    }
    double x = 0, y = 0, width = 0, height = 0;
    cairo_recording_surface_ink_extents(recording.get(), &x, &y, &width, &height);
    if (!(width > 0 && height > 0)) return {};
    constexpr int kMargin = 2;
    const int top = std::max(0, static_cast<int>(std::floor(y)) - kMargin);
    const int bottom = std::min(height_, static_cast<int>(std::ceil(y + height)) + kMargin);
    if (bottom <= top) return {};
    return {0, top, width_, bottom - top};
  }

  /// The bands joined where they overlap or touch, top to bottom.
  static std::vector<detail::PixelRect> merged(std::vector<detail::PixelRect> bands) {
    std::sort(bands.begin(), bands.end(),
              [](const detail::PixelRect& a, const detail::PixelRect& b) { return a.top < b.top; });
    std::vector<detail::PixelRect> joined;
    for (const detail::PixelRect& band : bands) {
      if (!joined.empty() && band.top <= joined.back().top + joined.back().height) {
        detail::PixelRect& last = joined.back();
        last.height = std::max(last.top + last.height, band.top + band.height) - last.top;
      } else {
        joined.push_back(band);
      }
    }
    return joined;
  }

  const Animation& animation_;
  cairo_font_face_t* font_;
  double scale_;
  int width_;
  int height_;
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
  const auto painted = painter.paint_frame(frame.surface.get(), last, std::nullopt);
  if (!painted) return painted.error();
  detail::count_colors(frame.pixels, width, height, frame.stride, histogram);
  return detail::median_cut_palette(histogram, kGifColors);
}

/// Frame `index` of `count` drawn over `frame`, which holds frame `index - 1` when there is
/// one: whole for the first and the last (whose end markers appear), and otherwise band by band
/// where it changes, each band put back to the scene and drawn over. Returns the rows where it
/// may differ from the frame before.
Result<detail::PixelRect, Error> draw_frame(const FramePainter& painter, const Canvas& scene,
                                            const Canvas& frame, std::size_t index,
                                            std::size_t count) {
  const int width = cairo_image_surface_get_width(frame.surface.get());
  const int height = cairo_image_surface_get_height(frame.surface.get());
  if (index == 0 || index + 1 == count) {
    std::memcpy(frame.pixels, scene.pixels, scene.bytes);
    cairo_surface_mark_dirty(frame.surface.get());
    auto painted = painter.paint_frame(frame.surface.get(), index, std::nullopt);
    if (!painted) return painted.error();
    return detail::PixelRect{0, 0, width, height};
  }
  const std::vector<detail::PixelRect> bands = painter.changes(index - 1, index);
  for (const detail::PixelRect& band : bands) {
    const std::size_t offset =
        static_cast<std::size_t>(band.top) * static_cast<std::size_t>(frame.stride);
    std::memcpy(frame.pixels + offset, scene.pixels + offset,
                static_cast<std::size_t>(band.height) * static_cast<std::size_t>(frame.stride));
    cairo_surface_mark_dirty(frame.surface.get());
    auto painted = painter.paint_frame(frame.surface.get(), index, band);
    if (!painted) return painted.error();
  }
  if (bands.empty()) return detail::PixelRect{};
  const int top = bands.front().top;
  return detail::PixelRect{0, top, width, bands.back().top + bands.back().height - top};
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

  const FramePainter painter(animation, font.value(), scale, w, h);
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
    auto drawn = draw_frame(painter, scene.value(), frame.value(), k, animation.frames.size());
    if (!drawn) return drawn.error();
    if (auto problem = encoder->add(frame.value().pixels, frame.value().stride,
                                    animation.frames[k].duration, drawn.value())) {
      return Error{ErrorKind::runtime_failure, *problem};
    }
    if (progress && !progress(k + 1, animation.frames.size()))
      return Error{ErrorKind::interrupted, "stopped"};
  }
  return encoder->finish();
}

}  // namespace apfield
