#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace apfield::detail {

/// GIF's LZW compression of 8-bit palette indices, with a table that stays in the first-level
/// cache, and runs of one index (an animation frame's transparent pixels, most of it) taken a
/// known run at a time rather than a pixel at a time: giflib's own probed its hash table once a
/// pixel, a sixth of a whole report's time.
class GifLzwEncoder {
 public:
  GifLzwEncoder();

  /// Appends one image's data to `out`: the minimum code size (8), the codes in sub-blocks of at
  /// most 255 bytes, and the empty block that ends them. The codes are those giflib 5 writes, so
  /// the bytes are too: a clear code first and whenever the table reaches 4095 codes, and codes
  /// one bit wider as soon as the next code to be assigned needs it. `indices` is not empty.
  void encode(std::span<const std::uint8_t> indices, std::string& out);

 private:
  /// 2^13 slots for at most 3837 strings (codes 258 to 4094): half full at worst, so probes stay
  /// short.
  static constexpr int kSlotBits = 13;
  static constexpr std::uint32_t kEmpty = 0xffffffffu;

  static constexpr std::size_t kCodes = 4096;

  /// The slot that holds `key` (prefix << 8 | next), or the empty slot where it belongs.
  std::size_t slot_of(std::uint32_t key) const;
  /// Forgets every string but the single indices.
  void clear_table();
  /// Records that `code` stands for `prefix` followed by `next`.
  void add_string(std::size_t slot, std::uint32_t key, std::uint32_t prefix, std::uint8_t next,
                  std::uint32_t code);

  /// Each slot holds (prefix << 8 | next) << 12 | code, or kEmpty.
  std::array<std::uint32_t, std::size_t{1} << kSlotBits> slots_;
  /// For each code whose string is one index repeated, how many times; 0 for other strings.
  std::array<std::uint16_t, kCodes> run_length_{};
  /// For each code whose string is one index repeated, that index.
  std::array<std::uint8_t, kCodes> run_index_{};
  /// For each index, the codes of its runs the table holds, by length - 1: the index itself, then
  /// each longer run (a run one longer is only ever added after it).
  std::array<std::vector<std::uint16_t>, 256> runs_;
};

}  // namespace apfield::detail
