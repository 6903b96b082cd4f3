#pragma once

#include <cstddef>

namespace apfield::detail {

/// Zero-filled memory for whole images, asked of the kernel in transparent huge pages where it
/// offers them: an 800 x 800 figure touches about 5 MB, and on a virtual machine each 4 KiB page
/// fault costs microseconds (a third of a cold render's time, measured).
class PixelBuffer {
 public:
  explicit PixelBuffer(std::size_t bytes);
  ~PixelBuffer();
  PixelBuffer(const PixelBuffer&) = delete;
  PixelBuffer& operator=(const PixelBuffer&) = delete;

  /// The memory, or nullptr when it could not be had.
  unsigned char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  unsigned char* data_ = nullptr;
  void* mapping_ = nullptr;
  std::size_t mapped_ = 0;
  std::size_t size_ = 0;
};

/// At least `bytes` of memory kept by this thread for reuse, so that a process drawing many
/// figures (apfield report) does not fault the same pages in again for each. `slot` tells a
/// caller's simultaneous buffers apart. The contents are whatever the last user left.
unsigned char* scratch_memory(std::size_t slot, std::size_t bytes);

/// The number of scratch slots.
inline constexpr std::size_t kScratchSlots = 2;

}  // namespace apfield::detail
