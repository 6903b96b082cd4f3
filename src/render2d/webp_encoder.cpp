#include <bit>
#include <cmath>

#include "frame_encoder.h"
#include <webp/encode.h>
#include <webp/mux.h>

namespace apfield::detail {
namespace {

/// Lossless effort: 0 fastest to 100 smallest. Past about 50, files of these figures shrink by
/// only a few per cent while encoding takes several times as long.
constexpr float kLosslessEffort = 50.0f;

class WebpEncoder final : public FrameEncoder {
 public:
  WebpEncoder(int width, int height) : width_(width), height_(height) {
    WebPAnimEncoderOptions options;
    if (WebPAnimEncoderOptionsInit(&options) == 0) return;
    options.anim_params.loop_count = 0;
    options.anim_params.bgcolor = 0xffffffff;
    // Key frames let a player seek; without them every frame is a small change on the last.
    options.kmin = 0;
    options.kmax = 0;
    encoder_ = WebPAnimEncoderNew(width, height, &options);
    if (WebPConfigInit(&config_) == 0) return;
    config_.lossless = 1;
    config_.quality = kLosslessEffort;
    config_.method = 4;
    config_.exact = 1;
    config_.thread_level = 0;  // one thread: the same bytes on every machine
  }

  ~WebpEncoder() override {
    if (encoder_ != nullptr) WebPAnimEncoderDelete(encoder_);
  }

  /// libwebp finds the changed rectangle itself, over the whole frame.
  std::optional<std::string> add(const unsigned char* pixels, int stride, double duration,
                                 const PixelRect&) override {
    if (encoder_ == nullptr) return std::string("WebP: the encoder could not be set up");
    WebPPicture picture;
    if (WebPPictureInit(&picture) == 0) return std::string("WebP: version mismatch");
    picture.use_argb = 1;
    picture.width = width_;
    picture.height = height_;
    static_assert(
        std::endian::native == std::endian::little,
        "Cairo's ARGB32 words lie in memory as B, G, R, A only on little-endian machines");
    if (WebPPictureImportBGRA(&picture, pixels, stride) == 0) {
      WebPPictureFree(&picture);
      return std::string("WebP: out of memory for a frame");
    }
    const int added = WebPAnimEncoderAdd(encoder_, &picture, timestamp(), &config_);
    WebPPictureFree(&picture);
    if (added == 0) return std::string("WebP: ") + WebPAnimEncoderGetError(encoder_);
    elapsed_ += duration;
    return std::nullopt;
  }

  Result<std::string, Error> finish() override {
    if (encoder_ == nullptr)
      return Error{ErrorKind::runtime_failure, "WebP: the encoder could not be set up"};
    WebPData data;
    WebPDataInit(&data);
    if (WebPAnimEncoderAdd(encoder_, nullptr, timestamp(), nullptr) == 0 ||
        WebPAnimEncoderAssemble(encoder_, &data) == 0) {
      WebPDataClear(&data);
      return Error{ErrorKind::runtime_failure,
                   std::string("WebP: ") + WebPAnimEncoderGetError(encoder_)};
    }
    std::string bytes(reinterpret_cast<const char*>(data.bytes), data.size);
    WebPDataClear(&data);
    return bytes;
  }

 private:
  int timestamp() const { return static_cast<int>(std::lround(elapsed_ * 1000)); }

  int width_;
  int height_;
  WebPAnimEncoder* encoder_ = nullptr;
  WebPConfig config_{};
  double elapsed_ = 0.0;
};

}  // namespace

std::unique_ptr<FrameEncoder> webp_encoder(int width, int height) {
  return std::make_unique<WebpEncoder>(width, height);
}

}  // namespace apfield::detail
