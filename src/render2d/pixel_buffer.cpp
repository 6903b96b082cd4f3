#include "pixel_buffer.h"

#include <array>
#include <cstdint>
#include <memory>

#include <sys/mman.h>

namespace apfield::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

PixelBuffer::PixelBuffer(std::size_t bytes) : size_(bytes) {
  // Over-allocate by one huge page so that the buffer can start on a huge-page boundary.
  mapped_ = (bytes + kHugePage - 1) / kHugePage * kHugePage + kHugePage;
  void* mapping =
      ::mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapping == MAP_FAILED) {
    size_ = 0;
    mapped_ = 0;
    return;
  }
  mapping_ = mapping;
  const auto address = reinterpret_cast<std::uintptr_t>(mapping);
  const std::uintptr_t aligned = (address + kHugePage - 1) / kHugePage * kHugePage;
  data_ = reinterpret_cast<unsigned char*>(aligned);
  // Advice only: where the kernel has no transparent huge pages this changes nothing.
  ::madvise(data_, mapped_ - (aligned - address), MADV_HUGEPAGE);
}

PixelBuffer::~PixelBuffer() {
  if (mapping_ != nullptr) ::munmap(mapping_, mapped_);
}

unsigned char* scratch_memory(std::size_t slot, std::size_t bytes) {
  thread_local std::array<std::unique_ptr<PixelBuffer>, kScratchSlots> buffers;
  std::unique_ptr<PixelBuffer>& buffer = buffers.at(slot);
  if (!buffer || buffer->data() == nullptr || buffer->size() < bytes) {
    buffer.reset();  // release the old mapping before asking for a larger one
    buffer = std::make_unique<PixelBuffer>(bytes);
  }
  return buffer->data();
}

}  // namespace apfield::detail
