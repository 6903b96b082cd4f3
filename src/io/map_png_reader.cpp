#include "map_png_reader.h"

#include <array>
#include <cstdint>
#include <vector>

#include <png.h>

namespace apfield::detail {
namespace {

/// libpng reports errors through a callback that must not return: keep the message, jump back.
[[noreturn]] void keep_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

/// libpng's read and info structures, destroyed together.
struct PngReadState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;
  ~PngReadState() {
    if (png != nullptr) png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
  }
};

/// Reads the header and sets the conversions to grey or RGB with optional alpha, 8 or 16 bits.
std::optional<std::string> read_shape(PngReadState& state, ImageShape& shape) {
  if (setjmp(png_jmpbuf(state.png))) return "is a corrupt PNG: " + state.error;
  // Ancillary chunks other than tRNS change no pixel; skipping them spares what a hostile chunk
  // claims to need.
  png_set_keep_unknown_chunks(state.png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
  png_read_info(state.png, state.info);
  const std::uint32_t width = png_get_image_width(state.png, state.info);
  const std::uint32_t height = png_get_image_height(state.png, state.info);
  if (auto error = check_map_image_size(width, height)) return error;
  if (png_get_interlace_type(state.png, state.info) != PNG_INTERLACE_NONE) {
    return "is an interlaced PNG, which apfield does not read; save it without interlacing";
  }
  png_set_expand(state.png);
  png_read_update_info(state.png, state.info);
  const int depth = png_get_bit_depth(state.png, state.info);
  shape = {.width = static_cast<int>(width),
           .height = static_cast<int>(height),
           .channels = png_get_channels(state.png, state.info),
           .max_value = depth == 16 ? 65535U : 255U};
  return std::nullopt;
}

/// One row into `bytes`; false when libpng found the file truncated or corrupt.
bool read_one_row(PngReadState& state, std::vector<png_byte>& bytes) {
  if (setjmp(png_jmpbuf(state.png))) return false;
  png_read_row(state.png, bytes.data(), nullptr);
  return true;
}

std::optional<std::string> read_rows(PngReadState& state, const ImageShape& shape,
                                     ImageRowSink& sink) {
  const std::size_t samples_per_row =
      static_cast<std::size_t>(shape.width) * static_cast<std::size_t>(shape.channels);
  const bool wide = shape.max_value > 255;
  std::vector<png_byte> bytes(samples_per_row * (wide ? 2 : 1));
  std::vector<std::uint16_t> samples(samples_per_row);
  for (int row = 0; row < shape.height; ++row) {
    if (!read_one_row(state, bytes)) return "is truncated or corrupt: " + state.error;
    for (std::size_t i = 0; i < samples_per_row; ++i) {
      // PNG stores 16-bit samples most significant byte first.
      samples[i] =
          wide ? static_cast<std::uint16_t>(bytes[2 * i] << 8 | bytes[2 * i + 1]) : bytes[i];
    }
    sink.take_row(row, samples);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> read_map_png(std::FILE* file, ImageRowSink& sink) {
  std::array<png_byte, 8> signature{};
  const bool png = std::fread(signature.data(), 1, signature.size(), file) == signature.size() &&
                   png_sig_cmp(signature.data(), 0, signature.size()) == 0;
  if (!png) return "is not a PNG image";
  PngReadState state;
  state.png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &state.error, keep_error, ignore_warning);
  state.info = state.png != nullptr ? png_create_info_struct(state.png) : nullptr;
  if (state.info == nullptr) return "cannot be read: libpng could not start";
  png_init_io(state.png, file);
  png_set_sig_bytes(state.png, 8);
  ImageShape shape;
  if (auto error = read_shape(state, shape)) return error;
  sink.start(shape);
  return read_rows(state, shape, sink);
}

}  // namespace apfield::detail
