#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "frame_encoder.h"
#include <gif_lib.h>

namespace apfield::detail {
namespace {

constexpr int kTransparent = 255;

int append_bytes(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)
      ->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
  return length;
}

class GifEncoder final : public FrameEncoder {
 public:
  GifEncoder(int width, int height, std::vector<Rgb> palette)
      : width_(width),
        height_(height),
        mapper_(std::move(palette)),
        previous_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)),
        canvas_(previous_.size()),
        row_(static_cast<std::size_t>(width)) {}

  ~GifEncoder() override {
    if (gif_ != nullptr) EGifCloseFile(gif_, nullptr);
  }

  std::optional<std::string> add(const unsigned char* pixels, int stride,
                                 double duration) override {
    if (gif_ == nullptr) {
      if (auto problem = start()) return problem;
    }
    const Region region = frames_ == 0 ? Region{0, 0, width_, height_} : changes(pixels, stride);
    ++frames_;
    elapsed_ += duration;
    const auto shown_until = static_cast<int>(std::lround(elapsed_ * 100));
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = shown_until - shown_until_;
    control.TransparentColor = frames_ == 1 ? NO_TRANSPARENT_COLOR : kTransparent;
    shown_until_ = shown_until;
    GifByteType extension[4];
    const auto length = static_cast<int>(EGifGCBToExtension(&control, extension));
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, length, extension) == GIF_ERROR ||
        EGifPutImageDesc(gif_, region.left, region.top, region.width, region.height, false,
                         nullptr) == GIF_ERROR) {
      return problem();
    }
    for (int y = region.top; y < region.top + region.height; ++y) {
      const auto* source = reinterpret_cast<const std::uint32_t*>(pixels + y * stride);
      std::uint32_t* before = &previous_[index(0, y)];
      std::uint8_t* shown = &canvas_[index(0, y)];
      for (int x = region.left; x < region.left + region.width; ++x) {
        GifPixelType& out = row_[static_cast<std::size_t>(x - region.left)];
        if (frames_ > 1 && source[x] == before[x]) {
          out = kTransparent;
          continue;
        }
        const std::uint8_t entry = mapper_.index(source[x]);
        out = frames_ > 1 && entry == shown[x] ? kTransparent : entry;
        before[x] = source[x];
        shown[x] = entry;
      }
      if (EGifPutLine(gif_, row_.data(), region.width) == GIF_ERROR) return problem();
    }
    return std::nullopt;
  }

  Result<std::string, Error> finish() override {
    if (gif_ == nullptr)
      return Error{ErrorKind::runtime_failure, "an animation needs at least one frame"};
    int error = 0;
    const int closed = EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    if (closed == GIF_ERROR)
      return Error{ErrorKind::runtime_failure, std::string("GIF: ") + GifErrorString(error)};
    return std::move(bytes_);
  }

 private:
  struct Region {
    int left = 0;
    int top = 0;
    int width = 1;
    int height = 1;
  };

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }

  std::string problem() const {
    return std::string("GIF: ") + GifErrorString(gif_ != nullptr ? gif_->Error : 0);
  }

  std::optional<std::string> start() {
    int error = 0;
    gif_ = EGifOpen(&bytes_, append_bytes, &error);
    if (gif_ == nullptr) return std::string("GIF: ") + GifErrorString(error);
    std::vector<GifColorType> colors(256, GifColorType{255, 255, 255});
    const std::vector<Rgb>& palette = mapper_.palette();
    for (std::size_t i = 0; i < palette.size(); ++i) {
      colors[i] = {static_cast<GifByteType>(palette[i] >> 16),
                   static_cast<GifByteType>(palette[i] >> 8), static_cast<GifByteType>(palette[i])};
    }
    ColorMapObject* map = GifMakeMapObject(256, colors.data());
    if (map == nullptr) return std::string("GIF: out of memory for the palette");
    EGifSetGifVersion(gif_, true);
    const int described = EGifPutScreenDesc(gif_, width_, height_, 8, 0, map);
    GifFreeMapObject(map);
    if (described == GIF_ERROR) return problem();
    // The NETSCAPE2.0 application extension: loop forever (a count of 0).
    const GifByteType loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR) {
      return problem();
    }
    return std::nullopt;
  }

  /// The smallest rectangle holding every pixel that differs from the previous frame; one pixel
  /// in the corner when none does (the frame is still there, for its time on screen).
  Region changes(const unsigned char* pixels, int stride) const {
    int left = width_, right = -1, top = height_, bottom = -1;
    for (int y = 0; y < height_; ++y) {
      const auto* source = reinterpret_cast<const std::uint32_t*>(pixels + y * stride);
      const std::uint32_t* before = &previous_[index(0, y)];
      if (std::memcmp(source, before, static_cast<std::size_t>(width_) * 4) == 0) continue;
      int first = 0;
      while (source[first] == before[first]) ++first;
      int last = width_ - 1;
      while (source[last] == before[last]) --last;
      left = std::min(left, first);
      right = std::max(right, last);
      top = std::min(top, y);
      bottom = y;
    }
    if (right < 0) return Region{};
    return Region{left, top, right - left + 1, bottom - top + 1};
  }

  int width_;
  int height_;
  PaletteMapper mapper_;
  std::vector<std::uint32_t> previous_;  ///< the last frame's pixels, as given
  std::vector<std::uint8_t> canvas_;     ///< the palette index each pixel shows now
  std::vector<GifPixelType> row_;
  GifFileType* gif_ = nullptr;
  std::string bytes_;
  std::size_t frames_ = 0;
  double elapsed_ = 0.0;  ///< s, the true end of the frames so far
  int shown_until_ = 0;   ///< 1/100 s, the end of the frames so far as the file says
};

}  // namespace

std::unique_ptr<FrameEncoder> gif_encoder(int width, int height, std::vector<Rgb> palette) {
  return std::make_unique<GifEncoder>(width, height, std::move(palette));
}

}  // namespace apfield::detail
