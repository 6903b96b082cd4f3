#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include "frame_encoder.h"
#include "gif_lzw.h"

namespace apfield::detail {
namespace {

constexpr std::uint8_t kTransparent = 255;

// The blocks of a GIF89a file are written byte for byte as giflib 5 wrote them for this encoder,
// so that the files stayed the same when it was replaced.

/// A 16-bit number, least significant byte first.
void put_word(std::string& out, int word) {
  out.push_back(static_cast<char>(word & 0xff));
  out.push_back(static_cast<char>((word >> 8) & 0xff));
}

void put_bytes(std::string& out, std::initializer_list<std::uint8_t> bytes) {
  for (std::uint8_t byte : bytes) out.push_back(static_cast<char>(byte));
}

/// The header, the logical screen with its 256-colour global palette (entries past the
/// palette's white), and the NETSCAPE2.0 extension that loops forever (a count of 0).
void put_screen(std::string& out, int width, int height, const std::vector<Rgb>& palette) {
  out += "GIF89a";
  put_word(out, width);
  put_word(out, height);
  // A global colour table of 2^8 entries, 8 bits of colour resolution; background 0, square
  // pixels.
  put_bytes(out, {0xf7, 0, 0});
  for (std::size_t i = 0; i < 256; ++i) {
    const Rgb color = i < palette.size() ? palette[i] : 0xffffffu;
    put_bytes(out, {static_cast<std::uint8_t>(color >> 16), static_cast<std::uint8_t>(color >> 8),
                    static_cast<std::uint8_t>(color)});
  }
  put_bytes(out, {0x21, 0xff, 11});
  out += "NETSCAPE2.0";
  put_bytes(out, {3, 1, 0, 0, 0});
}

/// The graphic control extension: the frame stays (disposal "do not dispose"), shown for
/// `delay` 1/100 s, with or without the transparent index.
void put_control(std::string& out, int delay, bool transparent) {
  put_bytes(out, {0x21, 0xf9, 4, static_cast<std::uint8_t>(transparent ? 0x05 : 0x04)});
  put_word(out, delay);
  // giflib writes the transparent index, or NO_TRANSPARENT_COLOR (-1) as a byte: 255 either way.
  put_bytes(out, {kTransparent, 0});
}

class GifEncoder final : public FrameEncoder {
 public:
  GifEncoder(int width, int height, std::vector<Rgb> palette)
      : width_(width),
        height_(height),
        mapper_(std::move(palette)),
        previous_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)),
        canvas_(previous_.size()) {}

  std::optional<std::string> add(const unsigned char* pixels, int stride, double duration,
                                 const PixelRect& changed) override {
    if (frames_ == 0) put_screen(bytes_, width_, height_, mapper_.palette());
    const PixelRect region =
        frames_ == 0 ? PixelRect{0, 0, width_, height_} : changes(pixels, stride, changed);
    ++frames_;
    elapsed_ += duration;
    const auto shown_until = static_cast<int>(std::lround(elapsed_ * 100));
    put_control(bytes_, shown_until - shown_until_, frames_ > 1);
    shown_until_ = shown_until;
    bytes_.push_back(',');
    put_word(bytes_, region.left);
    put_word(bytes_, region.top);
    put_word(bytes_, region.width);
    put_word(bytes_, region.height);
    bytes_.push_back('\0');  // no local palette, not interlaced
    indices_.resize(static_cast<std::size_t>(region.width) *
                    static_cast<std::size_t>(region.height));
    std::uint8_t* out = indices_.data();
    for (int y = region.top; y < region.top + region.height; ++y) {
      const auto* source = reinterpret_cast<const std::uint32_t*>(pixels + y * stride);
      const std::size_t row = index(0, y);
      out = frames_ == 1 ? first_row(source, row, region, out)
                         : changed_row(source, row, region, out);
    }
    lzw_.encode(indices_, bytes_);
    return std::nullopt;
  }

  Result<std::string, Error> finish() override {
    if (frames_ == 0)
      return Error{ErrorKind::runtime_failure, "an animation needs at least one frame"};
    bytes_.push_back(';');
    return std::move(bytes_);
  }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }

  /// One row of the first frame within `region` (`row` is the row's first pixel in the frame),
  /// every pixel as its palette entry; returns where the next row goes in `out`.
  std::uint8_t* first_row(const std::uint32_t* source, std::size_t row, const PixelRect& region,
                          std::uint8_t* out) {
    for (int x = region.left; x < region.left + region.width; ++x) {
      const std::size_t at = row + static_cast<std::size_t>(x);
      previous_[at] = source[x];
      canvas_[at] = mapper_.index(source[x]);
      *out++ = canvas_[at];
    }
    return out;
  }

  /// One row of a later frame within `region`, as first_row() but transparent where the pixel or
  /// its palette entry is unchanged: a block of 8 unchanged pixels at a time where it can.
  std::uint8_t* changed_row(const std::uint32_t* source, std::size_t row, const PixelRect& region,
                            std::uint8_t* out) {
    const int end = region.left + region.width;
    int x = region.left;
    while (x < end) {
      constexpr int kBlock = 8;
      if (x + kBlock <= end) {
        std::uint32_t differs = 0;
        for (int k = 0; k < kBlock; ++k)
          differs |= source[x + k] ^ previous_[row + static_cast<std::size_t>(x + k)];
        if (differs == 0) {
          std::memset(out, kTransparent, kBlock);
          out += kBlock;
          x += kBlock;
          continue;
        }
      }
      const int block_end = std::min(end, x + kBlock);
      for (; x < block_end; ++x) {
        const std::size_t at = row + static_cast<std::size_t>(x);
        if (source[x] == previous_[at]) {
          *out++ = kTransparent;
          continue;
        }
        const std::uint8_t entry = mapper_.index(source[x]);
        *out++ = entry == canvas_[at] ? kTransparent : entry;
        previous_[at] = source[x];
        canvas_[at] = entry;
      }
    }
    return out;
  }

  /// The smallest rectangle holding every pixel that differs from the previous frame, looked for
  /// within `changed` only; one pixel in the corner when none does (the frame is still there, for
  /// its time on screen).
  PixelRect changes(const unsigned char* pixels, int stride, const PixelRect& changed) const {
    int left = width_, right = -1, top = height_, bottom = -1;
    const int from = std::max(changed.left, 0);
    const int to = std::min(changed.left + changed.width, width_) - 1;
    const int rows_end = std::min(changed.top + changed.height, height_);
    for (int y = std::max(changed.top, 0); y < rows_end && from <= to; ++y) {
      const auto* source = reinterpret_cast<const std::uint32_t*>(pixels + y * stride);
      const std::uint32_t* before = &previous_[index(0, y)];
      if (std::memcmp(source + from, before + from, static_cast<std::size_t>(to - from + 1) * 4) ==
          0) {
        continue;
      }
      int first = from;
      while (source[first] == before[first]) ++first;
      int last = to;
      while (source[last] == before[last]) --last;
      left = std::min(left, first);
      right = std::max(right, last);
      top = std::min(top, y);
      bottom = y;
    }
    if (right < 0) return PixelRect{0, 0, 1, 1};
    return PixelRect{left, top, right - left + 1, bottom - top + 1};
  }

  int width_;
  int height_;
  PaletteMapper mapper_;
  GifLzwEncoder lzw_;
  std::vector<std::uint32_t> previous_;  ///< the last frame's pixels, as given
  std::vector<std::uint8_t> canvas_;     ///< the palette index each pixel shows now
  std::vector<std::uint8_t> indices_;    ///< the frame's rectangle, as written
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
