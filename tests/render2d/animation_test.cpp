#include "apfield/render2d/animation.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "png_pixels.h"
#include "support/lab_fixtures.h"
#include <gif_lib.h>
#include <gtest/gtest.h>
#include <webp/demux.h>

#include "apfield/figure/figure_builder.h"

namespace apfield {
namespace {

using testing::decode_png;
using testing::Pixels;

/// What a test reads back of an animation file: its own headers' frame count and timing, and the
/// first and last frames as a viewer shows them (the frames between are not kept, to bound memory).
struct Playback {
  int width = 0;
  int height = 0;
  std::vector<double> durations;  ///< s, per frame, as the file says
  bool loops_forever = false;
  Pixels first;
  Pixels last;
  std::vector<Pixels> kept;  ///< the frames asked for by number, in their order
};

struct GifSource {
  const std::string* bytes;
  std::size_t at = 0;
};

int read_gif(GifFileType* gif, GifByteType* out, int length) {
  auto* source = static_cast<GifSource*>(gif->UserData);
  const std::size_t n =
      std::min(static_cast<std::size_t>(length), source->bytes->size() - source->at);
  std::memcpy(out, source->bytes->data() + source->at, n);
  source->at += n;
  return static_cast<int>(n);
}

/// Decodes a GIF with giflib and composites its frames as a viewer does (disposal: keep).
Playback play_gif(const std::string& bytes) {
  Playback playback;
  GifSource source{&bytes};
  int error = 0;
  GifFileType* gif = DGifOpen(&source, read_gif, &error);
  if (gif == nullptr) {
    ADD_FAILURE() << GifErrorString(error);
    return playback;
  }
  if (DGifSlurp(gif) == GIF_ERROR) {
    ADD_FAILURE() << GifErrorString(gif->Error);
    DGifCloseFile(gif, &error);
    return playback;
  }
  playback.width = gif->SWidth;
  playback.height = gif->SHeight;
  playback.loops_forever = bytes.find("NETSCAPE2.0\x03\x01\x00\x00", 0) != std::string::npos;
  Pixels canvas{
      gif->SWidth, gif->SHeight,
      std::vector<unsigned char>(3 * static_cast<std::size_t>(gif->SWidth * gif->SHeight))};
  const ColorMapObject* colors = gif->SColorMap;
  for (int i = 0; i < gif->ImageCount; ++i) {
    GraphicsControlBlock control{};
    DGifSavedExtensionToGCB(gif, i, &control);
    EXPECT_EQ(control.DisposalMode, DISPOSE_DO_NOT);
    playback.durations.push_back(control.DelayTime / 100.0);
    const SavedImage& image = gif->SavedImages[i];
    const GifImageDesc& d = image.ImageDesc;
    for (int y = 0; y < d.Height; ++y) {
      for (int x = 0; x < d.Width; ++x) {
        const int index = image.RasterBits[y * d.Width + x];
        if (index == control.TransparentColor) continue;
        const GifColorType& c = colors->Colors[index];
        const std::size_t k =
            3 * (static_cast<std::size_t>(d.Top + y) * static_cast<std::size_t>(gif->SWidth) +
                 static_cast<std::size_t>(d.Left + x));
        canvas.rgb[k] = c.Red;
        canvas.rgb[k + 1] = c.Green;
        canvas.rgb[k + 2] = c.Blue;
      }
    }
    if (i == 0) playback.first = canvas;
  }
  playback.last = canvas;
  DGifCloseFile(gif, &error);
  return playback;
}

/// Decodes an animated WebP with libwebp's demuxer, keeping the frames numbered in `keep`
/// (ascending) besides the first and last.
Playback play_webp(const std::string& bytes, const std::vector<std::size_t>& keep = {}) {
  Playback playback;
  WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
  WebPAnimDecoderOptions options;
  WebPAnimDecoderOptionsInit(&options);
  options.color_mode = MODE_RGBA;
  WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
  if (decoder == nullptr) {
    ADD_FAILURE() << "not an animated WebP";
    return playback;
  }
  WebPAnimInfo info;
  WebPAnimDecoderGetInfo(decoder, &info);
  playback.width = static_cast<int>(info.canvas_width);
  playback.height = static_cast<int>(info.canvas_height);
  playback.loops_forever = info.loop_count == 0;
  int previous = 0;
  while (WebPAnimDecoderHasMoreFrames(decoder) != 0) {
    std::uint8_t* rgba = nullptr;
    int timestamp = 0;  // the frame's end, ms
    if (WebPAnimDecoderGetNext(decoder, &rgba, &timestamp) == 0) {
      ADD_FAILURE() << "a frame cannot be decoded";
      break;
    }
    playback.durations.push_back((timestamp - previous) / 1000.0);
    previous = timestamp;
    Pixels frame{playback.width, playback.height, {}};
    const std::size_t pixels =
        static_cast<std::size_t>(playback.width) * static_cast<std::size_t>(playback.height);
    for (std::size_t p = 0; p < pixels; ++p) {
      frame.rgb.insert(frame.rgb.end(), rgba + 4 * p, rgba + 4 * p + 3);
    }
    if (playback.durations.size() == 1) playback.first = frame;
    const std::size_t number = playback.durations.size() - 1;
    if (playback.kept.size() < keep.size() && keep[playback.kept.size()] == number) {
      playback.kept.push_back(frame);
    }
    playback.last = std::move(frame);
  }
  WebPAnimDecoderDelete(decoder);
  return playback;
}

struct Difference {
  double rms = 0.0;            ///< 0-255, over RGB
  double changed_ratio = 0.0;  ///< pixels with a channel more than 48 levels off
};

Difference difference(const Pixels& a, const Pixels& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return {255.0, 1.0};
  double squares = 0;
  std::size_t changed = 0;
  for (std::size_t k = 0; k < a.rgb.size(); k += 3) {
    bool off = false;
    for (std::size_t c = 0; c < 3; ++c) {
      const double delta = a.rgb[k + c] - b.rgb[k + c];
      squares += delta * delta;
      off = off || std::abs(delta) > 48;
    }
    changed += off ? 1 : 0;
  }
  return {std::sqrt(squares / static_cast<double>(a.rgb.size())),
          static_cast<double>(changed) / static_cast<double>(a.rgb.size() / 3)};
}

class AnimationRender : public ::testing::Test {
 protected:
  AnimationRender()
      : scenario_{.title = "Two discs",
                  .workspace = {},
                  .simulation = testing::lab_unicycle_two_disc_obstacles()},
        result_(simulate(scenario_.simulation)) {
    spec_.show.push_back(FigureElement::pose);
  }

  Animation animation(const AnimationTiming& timing = {}) const {
    auto built = build_animation(spec_, {{"", &scenario_, &result_}}, timing);
    EXPECT_TRUE(built) << built.error().message;
    return std::move(built).value();
  }

  std::string render(const Animation& animation, AnimationFormat format) const {
    auto bytes = render_animation(animation, format, spec_.raster_dpi());
    EXPECT_TRUE(bytes) << bytes.error().message;
    return bytes ? std::move(bytes).value() : std::string();
  }

  /// The static figure of `result`, with the frame's heading over its panel.
  Pixels static_figure(const SimulationResult& result, const std::string& heading) const {
    Figure figure = build_figure(spec_, {{"", &scenario_, &result}});
    figure.panels[0].title = heading;
    const auto png = render_figure(figure, ImageFormat::png, spec_.raster_dpi());
    EXPECT_TRUE(png);
    return decode_png(png.value());
  }

  /// The static figure of the run's first state alone: the robot at its start.
  Pixels static_start(const std::string& heading) const {
    SimulationResult start = result_;
    start.trajectory.states.resize(1);
    return static_figure(start, heading);
  }

  Scenario scenario_;
  SimulationResult result_;
  FigureSpec spec_;
};

TEST_F(AnimationRender, GifHeadersGiveTheFrameCountAndTiming) {
  const Animation a = animation({.fps = 30});
  const Playback gif = play_gif(render(a, AnimationFormat::gif));
  ASSERT_EQ(gif.durations.size(), a.frames.size());
  EXPECT_EQ(gif.width, 800);
  EXPECT_EQ(gif.height, 800);
  EXPECT_TRUE(gif.loops_forever);
  // 1/30 s is not a whole number of 1/100 s: delays of 3 and 4 keep the running total true.
  double shown = 0;
  double planned = 0;
  for (std::size_t k = 0; k + 1 < a.frames.size(); ++k) {
    EXPECT_TRUE(gif.durations[k] == 0.03 || gif.durations[k] == 0.04) << gif.durations[k];
    shown += gif.durations[k];
    planned += a.frames[k].duration;
    EXPECT_NEAR(shown, planned, 0.005 + 1e-9) << k;
  }
  EXPECT_NEAR(gif.durations.back(), 2.0 + 1 / 30.0, 0.01);  // the hold on the outcome
}

TEST_F(AnimationRender, GifLastFrameIsTheStaticFigureAndFirstTheStart) {
  const Animation a = animation();
  const std::string bytes = render(a, AnimationFormat::gif);
  EXPECT_LT(bytes.size(), 2'000'000u);  // the budget for a 300-step run
  const Playback gif = play_gif(bytes);
  // Only the palette's rounding differs, and at the start the end marker the static figure of a
  // one-state run draws there, a vermillion square over the blue start.
  // (measured: RMS 0.21 and no pixel off at the end; at the start RMS 1.76).
  const Difference last = difference(gif.last, static_figure(result_, a.frames.back().headings[0]));
  EXPECT_LT(last.rms, 1.0);
  EXPECT_LT(last.changed_ratio, 1e-4);
  const Difference first = difference(gif.first, static_start(a.frames.front().headings[0]));
  EXPECT_LT(first.rms, 2.0);
  EXPECT_LT(first.changed_ratio, 5e-4);
}

TEST_F(AnimationRender, TheRobotMovesBetweenFirstAndLastFrames) {
  const Playback gif = play_gif(render(animation(), AnimationFormat::gif));
  EXPECT_GT(difference(gif.first, gif.last).changed_ratio, 0.002);
}

TEST_F(AnimationRender, WebpHeadersGiveTheFrameCountAndTimingAndFramesAreLossless) {
  const Animation a = animation({.fps = 20, .hold = 1.0});
  const Playback webp = play_webp(render(a, AnimationFormat::webp));
  ASSERT_EQ(webp.durations.size(), a.frames.size());
  EXPECT_TRUE(webp.loops_forever);
  for (std::size_t k = 0; k + 1 < a.frames.size(); ++k) EXPECT_NEAR(webp.durations[k], 0.05, 1e-9);
  EXPECT_NEAR(webp.durations.back(), 1.05, 1e-9);
  // Lossless: the last frame is the static figure to the pixel (measured RMS 0.000).
  const Difference last =
      difference(webp.last, static_figure(result_, a.frames.back().headings[0]));
  EXPECT_LT(last.rms, 0.05);
  EXPECT_EQ(last.changed_ratio, 0.0);
  const Difference first = difference(webp.first, static_start(a.frames.front().headings[0]));
  EXPECT_LT(first.rms, 2.0);  // the end marker over the start, as for the GIF
  EXPECT_LT(first.changed_ratio, 5e-4);
}

/// Every fourth frame of `a`, drawn where it changes (after the frames before it), against the
/// same frame drawn whole (as the first of an animation): lossless WebP keeps both to the pixel,
/// at a small size to stay quick.
void expect_frames_drawn_whole(const Animation& a) {
  const double dpi = 30.0;
  std::vector<std::size_t> picked;
  for (std::size_t k = 1; k + 1 < a.frames.size(); k += 4) picked.push_back(k);
  ASSERT_GE(picked.size(), 4u);
  const auto drawn = render_animation(a, AnimationFormat::webp, dpi);
  ASSERT_TRUE(drawn);
  const Playback played = play_webp(drawn.value(), picked);
  ASSERT_EQ(played.kept.size(), picked.size());
  for (std::size_t i = 0; i < picked.size(); ++i) {
    Animation alone = a;
    alone.frames = {a.frames[picked[i]], a.frames.back()};
    const auto whole = render_animation(alone, AnimationFormat::webp, dpi);
    ASSERT_TRUE(whole);
    EXPECT_TRUE(played.kept[i].rgb == play_webp(whole.value()).first.rgb) << "frame " << picked[i];
  }
}

TEST_F(AnimationRender, FramesDrawnWhereTheyChangeMatchFramesDrawnWhole) {
  expect_frames_drawn_whole(animation({.stride = 15}));
}

TEST_F(AnimationRender, PanelFramesDrawnWhereTheyChangeMatchFramesDrawnWhole) {
  // Two runs side by side: a robot and a heading in each panel, their rows apart or overlapping.
  Scenario lower = scenario_;
  lower.simulation.start.position.y() -= 0.4;
  const SimulationResult lower_result = simulate(lower.simulation);
  FigureSpec panels = spec_;
  panels.layout = VariationLayout::panels;
  auto built = build_animation(
      panels, {{"start", &scenario_, &result_}, {"lower start", &lower, &lower_result}},
      {.stride = 15});
  ASSERT_TRUE(built) << built.error().message;
  expect_frames_drawn_whole(built.value());
}

TEST_F(AnimationRender, GivesTheSameBytesEveryTime) {
  const Animation a = animation();
  EXPECT_EQ(render(a, AnimationFormat::gif), render(a, AnimationFormat::gif));
  EXPECT_EQ(render(a, AnimationFormat::webp), render(a, AnimationFormat::webp));
}

TEST_F(AnimationRender, ReportsProgressFrameByFrame) {
  const Animation a = animation({.stride = 50});
  std::vector<std::size_t> reported;
  const auto bytes = render_animation(a, AnimationFormat::gif, 30.0,
                                      [&reported](std::size_t done, std::size_t total) {
                                        EXPECT_EQ(total, 7u);
                                        reported.push_back(done);
                                        return true;
                                      });
  ASSERT_TRUE(bytes);
  EXPECT_EQ(reported, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7}));
  const auto stopped = render_animation(a, AnimationFormat::gif, 30.0,
                                        [](std::size_t done, std::size_t) { return done < 3; });
  ASSERT_FALSE(stopped);
  EXPECT_EQ(stopped.error().message, "stopped");
}

TEST_F(AnimationRender, RefusesSizesAndWorkBeyondTheLimits) {
  const Animation a = animation();
  const auto huge = render_animation(a, AnimationFormat::gif, 72.0 * 5000 / a.scene.width);
  ASSERT_FALSE(huge);
  EXPECT_NE(huge.error().message.find("outside the limit of 1 to 4000 px"), std::string::npos)
      << huge.error().message;
  Animation many = a;
  many.frames.resize(4000, a.frames.back());
  const auto too_much = render_animation(many, AnimationFormat::gif, 72.0 * 1200 / a.scene.width);
  ASSERT_FALSE(too_much);
  EXPECT_NE(too_much.error().message.find("more than the limit of 4 billion pixels"),
            std::string::npos)
      << too_much.error().message;
}

}  // namespace
}  // namespace apfield
