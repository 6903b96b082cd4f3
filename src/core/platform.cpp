#include "platform.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace apfield::detail {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
InstructionSet widest_instruction_set() {
  // Feature by feature: Clang 14 knows no level names in __builtin_cpu_supports.
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi") &&
      __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("fma") &&
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl")) {
    return InstructionSet::x86_64_v4;
  }
  if (__builtin_cpu_supports("avx2")) return InstructionSet::avx2;
  return InstructionSet::baseline;
}
#else
InstructionSet widest_instruction_set() { return InstructionSet::baseline; }
#endif

#if defined(__linux__) && defined(MADV_HUGEPAGE)
void advise_huge_pages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHugePage = 2u << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHugePage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}
#else
void advise_huge_pages(void*, std::size_t) {}
#endif

}  // namespace apfield::detail
