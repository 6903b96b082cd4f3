// A libFuzzer custom mutator for PNG files: libFuzzer's own mutations, then each chunk's CRC
// recomputed. libpng refuses a critical chunk whose CRC is wrong, so without this nearly every
// mutation of a header, palette or image chunk would stop at the checksum. One mutation in eight
// keeps its wrong CRCs, so that the checksum paths are fuzzed too.

#include <cstddef>
#include <cstdint>

#include <zlib.h>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {

/// The PNG signature's length: chunks start after it.
constexpr std::size_t kSignatureBytes = 8;

std::uint32_t read_big_endian(const std::uint8_t* at) {
  return std::uint32_t{at[0]} << 24 | std::uint32_t{at[1]} << 16 | std::uint32_t{at[2]} << 8 |
         std::uint32_t{at[3]};
}

void write_big_endian(std::uint8_t* at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) at[i] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
}

/// Each chunk is length (4 bytes), type (4), data (length), CRC (4) of type and data.
void fix_chunk_crcs(std::uint8_t* data, std::size_t size) {
  std::size_t at = kSignatureBytes;
  while (size >= 12 && at <= size - 12) {
    const std::size_t length = read_big_endian(data + at);
    if (length > size - at - 12) return;
    const auto crc = crc32(0, data + at + 4, static_cast<uInt>(length + 4));
    write_big_endian(data + at + 8 + length, static_cast<std::uint32_t>(crc));
    at += 12 + length;
  }
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  size = LLVMFuzzerMutate(data, size, max_size);
  if (seed % 8 != 0) fix_chunk_crcs(data, size);
  return size;
}
