#pragma once

// The core's only calls into the processor and the operating system, each with a portable
// fallback: everything else in core is standard C++.

#include <cstddef>

namespace apfield::detail {

/// The instruction sets the batch kernel has builds for, narrowest first.
enum class InstructionSet {
  baseline,   ///< whatever the compiler targets by default: every processor runs it
  avx2,       ///< x86-64 with AVX2
  x86_64_v4,  ///< x86-64-v4 (AVX-512 F, BW, CD, DQ, VL with AVX2, BMI, BMI2, FMA), as -march has it
};

/// The widest of the instruction sets that this processor runs; `baseline` off x86-64.
InstructionSet widest_instruction_set();

/// Asks the operating system to back the whole 2 MiB pages inside [data, data + bytes) with huge
/// pages (Linux's MADV_HUGEPAGE). Advice only: results never depend on it; a no-op elsewhere.
void advise_huge_pages(void* data, std::size_t bytes);

}  // namespace apfield::detail
