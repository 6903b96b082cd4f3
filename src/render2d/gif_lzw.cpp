#include "gif_lzw.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace apfield::detail {
namespace {

constexpr int kCodeSize = 8;
constexpr int kClearCode = 1 << kCodeSize;
constexpr int kEndCode = kClearCode + 1;
constexpr int kFirstFreeCode = kClearCode + 2;
/// giflib clears the table when the next code would be 4095, leaving that code unused.
constexpr int kTableFull = 4095;
constexpr std::uint32_t kCodeBits = 12;

/// Codes packed least significant bit first into bytes, and the bytes into sub-blocks of at most
/// 255, each after its length.
class CodeWriter {
 public:
  explicit CodeWriter(std::string& out) : out_(out) { start_block(); }

  void put(int code, int width) {
    bits_ |= static_cast<std::uint64_t>(code) << count_;
    count_ += width;
    while (count_ >= 8) {
      put_byte(static_cast<char>(bits_ & 0xff));
      bits_ >>= 8;
      count_ -= 8;
    }
  }

  /// Writes the last, partial byte, the last block's length and the empty block.
  void finish() {
    if (count_ > 0) put_byte(static_cast<char>(bits_ & 0xff));
    out_[block_] = static_cast<char>(in_block_);
    out_.push_back('\0');
  }

 private:
  void start_block() {
    block_ = out_.size();
    out_.push_back('\0');
    in_block_ = 0;
  }

  void put_byte(char byte) {
    if (in_block_ == 255) {
      out_[block_] = static_cast<char>(255);
      start_block();
    }
    out_.push_back(byte);
    ++in_block_;
  }

  std::string& out_;
  std::uint64_t bits_ = 0;
  int count_ = 0;
  std::size_t block_ = 0;
  int in_block_ = 0;
};

/// How many of the `available` indices from `at` on equal `index`.
std::size_t run_of(const std::uint8_t* at, std::size_t available, std::uint8_t index) {
  std::size_t length = 0;
  if constexpr (std::endian::native == std::endian::little) {
    const std::uint64_t repeated = 0x0101010101010101u * index;
    while (length + 8 <= available) {
      std::uint64_t word = 0;
      std::memcpy(&word, at + length, 8);
      const std::uint64_t differing = word ^ repeated;
      if (differing != 0) {
        return length + static_cast<std::size_t>(std::countr_zero(differing)) / 8;
      }
      length += 8;
    }
  }
  while (length < available && at[length] == index) ++length;
  return length;
}

}  // namespace

GifLzwEncoder::GifLzwEncoder() {
  for (std::size_t index = 0; index < 256; ++index) {
    run_length_[index] = 1;
    run_index_[index] = static_cast<std::uint8_t>(index);
  }
  clear_table();
}

void GifLzwEncoder::clear_table() {
  slots_.fill(kEmpty);
  for (std::size_t index = 0; index < 256; ++index) {
    runs_[index].assign(1, static_cast<std::uint16_t>(index));
  }
}

void GifLzwEncoder::add_string(std::size_t slot, std::uint32_t key, std::uint32_t prefix,
                               std::uint8_t next, std::uint32_t code) {
  slots_[slot] = key << kCodeBits | code;
  const bool longer_run = run_length_[prefix] != 0 && run_index_[prefix] == next;
  run_length_[code] = longer_run ? static_cast<std::uint16_t>(run_length_[prefix] + 1) : 0;
  run_index_[code] = next;
  if (longer_run) runs_[next].push_back(static_cast<std::uint16_t>(code));
}

std::size_t GifLzwEncoder::slot_of(std::uint32_t key) const {
  constexpr std::size_t mask = (std::size_t{1} << kSlotBits) - 1;
  // Fibonacci hashing: the top bits of the product mix every bit of the key.
  std::size_t slot = (key * 2654435761u) >> (32 - kSlotBits);
  while (slots_[slot] != kEmpty && slots_[slot] >> kCodeBits != key) slot = (slot + 1) & mask;
  return slot;
}

void GifLzwEncoder::encode(std::span<const std::uint8_t> indices, std::string& out) {
  out.push_back(static_cast<char>(kCodeSize));
  CodeWriter writer(out);
  int width = kCodeSize + 1;
  int next_code = kFirstFreeCode;
  // As giflib does, a code is written at the width of its time, and the width grows after it
  // once the next code to be assigned no longer fits.
  auto emit = [&](int code) {
    writer.put(code, width);
    if (next_code >= 1 << width) ++width;
  };
  clear_table();
  emit(kClearCode);
  std::uint32_t current = indices[0];
  std::size_t i = 1;
  while (i < indices.size()) {
    const std::uint8_t next = indices[i];
    // The string so far is `next` repeated: the table's longer runs of it match as far as the
    // pixels run on, with no look-up.
    if (run_length_[current] != 0 && run_index_[current] == next) {
      const std::vector<std::uint16_t>& runs = runs_[next];
      const std::size_t length = run_length_[current];
      const std::size_t known = runs.size() - length;
      if (known > 0) {
        const std::size_t step =
            run_of(indices.data() + i, std::min(known, indices.size() - i), next);
        current = runs[length + step - 1];
        i += step;
        continue;
      }
    }
    const std::uint32_t key = current << 8 | next;
    const std::size_t slot = slot_of(key);
    ++i;
    if (slots_[slot] != kEmpty) {
      current = slots_[slot] & ((1u << kCodeBits) - 1);
      continue;
    }
    emit(static_cast<int>(current));
    if (next_code >= kTableFull) {
      emit(kClearCode);
      next_code = kFirstFreeCode;
      width = kCodeSize + 1;
      clear_table();
    } else {
      add_string(slot, key, current, next, static_cast<std::uint32_t>(next_code++));
    }
    current = next;
  }
  emit(static_cast<int>(current));
  emit(kEndCode);
  writer.finish();
}

}  // namespace apfield::detail
