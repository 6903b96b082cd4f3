#include "png_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <future>
#include <memory>
#include <vector>

#include <zlib.h>

namespace apfield::detail {
namespace {

/// The image is compressed in this many bands of rows at once. A fixed number, not one per core,
/// so that the file's bytes do not depend on the machine.
constexpr std::size_t kBands = 2;

void append_u32(std::string& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((value >> shift) & 0xff);
}

/// Appends a chunk: length, type, data and the CRC-32 of type and data.
void append_chunk(std::string& out, const char (&type)[5], const std::string& data) {
  append_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  const auto* typed = reinterpret_cast<const Bytef*>(out.data() + start);
  append_u32(out, static_cast<std::uint32_t>(crc32(0, typed, static_cast<uInt>(data.size() + 4))));
}

std::string be32(std::uint32_t value) {
  std::string bytes;
  append_u32(bytes, value);
  return bytes;
}

/// The rows of a Cairo image.
struct Rows {
  const unsigned char* pixels = nullptr;  ///< Cairo's native-endian 0xAARRGGBB words
  std::size_t width = 0;
  std::size_t stride = 0;  ///< bytes from one pixel row to the next
  std::size_t out_stride() const { return 1 + 3 * width; }
};

/// Rows converted and compressed at a time: their PNG form stays in the cache, and a process
/// that draws one figure never faults in a second image's worth of memory for it (fresh pages
/// cost tens of microseconds each on a virtual machine, measured).
constexpr std::size_t kStripRows = 16;

/// Writes rows [first, last) in PNG form into `out`: filter type 0 (none), then R, G, B.
void convert_rows(const Rows& rows, std::size_t first, std::size_t last, unsigned char* out) {
  for (std::size_t y = first; y < last; ++y) {
    const auto* source = reinterpret_cast<const std::uint32_t*>(rows.pixels + y * rows.stride);
    unsigned char* row = out + (y - first) * rows.out_stride();
    row[0] = 0;
    for (std::size_t x = 0; x < rows.width; ++x) {
      row[1 + 3 * x] = static_cast<unsigned char>(source[x] >> 16);
      row[2 + 3 * x] = static_cast<unsigned char>(source[x] >> 8);
      row[3 + 3 * x] = static_cast<unsigned char>(source[x]);
    }
  }
}

/// A band of rows as raw deflate data: ended by a sync flush (an empty stored block, so that
/// bands concatenate into one stream, as pigz does), or finished when it is the last band.
struct DeflatedBand {
  std::unique_ptr<Bytef[]> bytes;
  std::size_t size = 0;        ///< 0 when compression failed
  std::uint32_t adler = 1;     ///< Adler-32 of the band's PNG rows
  std::size_t input_size = 0;  ///< their length
};

/// The band's rows, converted and fed to deflate a strip at a time: zlib's output does not
/// depend on how its input is split, so the bytes are those of one call over the whole band.
DeflatedBand deflate_band(const Rows& rows, std::size_t first, std::size_t last, bool final) {
  const std::size_t size = (last - first) * rows.out_stride();
  z_stream stream{};
  // Level 1, raw deflate (negative window bits), default memory and strategy.
  if (deflateInit2(&stream, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return {};
  // Uninitialised: zero-filling the worst-case size would touch ten times the pages it uses.
  const std::size_t capacity = deflateBound(&stream, size) + 16;
  DeflatedBand band{std::make_unique_for_overwrite<Bytef[]>(capacity), 0, 1, size};
  const auto strip =
      std::make_unique_for_overwrite<unsigned char[]>(kStripRows * rows.out_stride());
  stream.next_out = band.bytes.get();
  stream.avail_out = static_cast<uInt>(capacity);
  uLong adler = adler32(0, nullptr, 0);
  bool complete = true;
  for (std::size_t y = first; y < last && complete; y += kStripRows) {
    const std::size_t end = std::min(y + kStripRows, last);
    convert_rows(rows, y, end, strip.get());
    const auto strip_size = static_cast<uInt>((end - y) * rows.out_stride());
    adler = adler32(adler, strip.get(), strip_size);
    stream.next_in = strip.get();
    stream.avail_in = strip_size;
    const bool ends = end == last;
    const int flush = !ends ? Z_NO_FLUSH : final ? Z_FINISH : Z_SYNC_FLUSH;
    const int status = deflate(&stream, flush);
    complete = ends && final ? status == Z_STREAM_END : status == Z_OK && stream.avail_in == 0;
  }
  band.size = complete ? stream.total_out : 0;
  band.adler = static_cast<std::uint32_t>(adler);
  deflateEnd(&stream);
  return band;
}

/// Appends an IDAT chunk holding the zlib stream of the image's PNG rows, converted and
/// compressed in bands on several threads and written straight into `png`. Returns false when
/// compression failed.
bool append_image_data(std::string& png, const Rows& rows, std::size_t height) {
  const std::size_t band = (height + kBands - 1) / kBands;
  // Every band but the last on a thread of its own; the last on this one, which would otherwise
  // only wait (a thread fewer to start in a process that draws one figure).
  std::vector<std::future<DeflatedBand>> parts;
  std::size_t last_first = 0;
  for (std::size_t first = 0; first + band < height; first += band) {
    parts.push_back(std::async(std::launch::async, deflate_band, rows, first, first + band, false));
    last_first = first + band;
  }
  DeflatedBand last_band = deflate_band(rows, last_first, height, true);
  const std::size_t length_at = png.size();
  append_u32(png, 0);             // the chunk's length, known at the end
  png.append("IDAT\x78\x01", 6);  // zlib header: deflate, 32 KiB window, fastest level
  uLong adler = adler32(0, nullptr, 0);
  std::vector<DeflatedBand> bands;
  for (auto& part : parts) bands.push_back(part.get());
  bands.push_back(std::move(last_band));
  for (const DeflatedBand& compressed : bands) {
    if (compressed.size == 0) return false;
    png.append(reinterpret_cast<const char*>(compressed.bytes.get()), compressed.size);
    adler = adler32_combine(adler, compressed.adler, static_cast<z_off_t>(compressed.input_size));
  }
  append_u32(png, static_cast<std::uint32_t>(adler));
  const std::size_t chunk_length = png.size() - length_at - 8;
  for (std::size_t b = 0; b < 4; ++b) {
    png[length_at + b] = static_cast<char>((chunk_length >> (24 - 8 * b)) & 0xff);
  }
  const auto* typed = reinterpret_cast<const Bytef*>(png.data() + length_at + 4);
  append_u32(png, static_cast<std::uint32_t>(crc32(0, typed, static_cast<uInt>(chunk_length + 4))));
  return true;
}

std::string header(std::uint32_t width, std::uint32_t height) {
  // 8 bits per channel, RGB, deflate, no filter method variants, no interlace.
  return be32(width) + be32(height) + std::string("\x08\x02\x00\x00\x00", 5);
}

std::string physical_size(double dpi) {
  const auto per_metre = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  return be32(per_metre) + be32(per_metre) + std::string("\x01", 1);  // unit: the metre
}

}  // namespace

Result<std::string, Error> encode_png(cairo_surface_t* image, double dpi) {
  cairo_surface_flush(image);
  const auto width = static_cast<std::size_t>(cairo_image_surface_get_width(image));
  const auto height = static_cast<std::size_t>(cairo_image_surface_get_height(image));
  const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(image));
  const unsigned char* pixels = cairo_image_surface_get_data(image);

  const Rows rows{pixels, width, stride};
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.reserve(rows.out_stride() * height / 4);
  append_chunk(png, "IHDR",
               header(static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)));
  append_chunk(png, "pHYs", physical_size(dpi));
  if (!append_image_data(png, rows, height))
    return Error{ErrorKind::runtime_failure, "the PNG compressor failed"};
  append_chunk(png, "IEND", "");
  return png;
}

}  // namespace apfield::detail
