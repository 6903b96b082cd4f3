#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "apfield/core/simulation.h"

namespace apfield {

/// Which build of the batch kernel runs. The AVX2 and AVX-512 builds exist in x86-64 builds
/// configured with APFIELD_SIMD (the default there); without them every choice runs the baseline.
enum class BatchKernel {
  automatic,  ///< the widest the processor has: AVX-512 (x86-64-v4), AVX2, else the baseline
  avx2,       ///< AVX2 where the processor has it, else the baseline
  baseline,   ///< the build for the compiler's default target (x86-64: its baseline) everywhere
};

/// How a batch runs. The results do not depend on the thread count.
struct BatchOptions {
  int threads = 0;                          ///< worker threads; 0: one per hardware thread
  const std::atomic<bool>* stop = nullptr;  ///< when set, the batch ends early (Ctrl-C)
  std::function<void(std::size_t done, std::size_t total)> progress;  ///< called on the calling
                                                                      ///< thread, about 10 times
                                                                      ///< a second
  BatchKernel kernel = BatchKernel::automatic;
  std::atomic<std::size_t>* exact_runs = nullptr;  ///< when set, counts the starts run by
                                                   ///< simulate() instead of the kernel
};

/// Simulates one run from each start with the field, robot and settings of `prototype` (its own
/// start is ignored), robots side by side in vectorised blocks on every core, whatever the terms,
/// robot and settings (with escapes, the starts whose runs would escape a stall are run again by
/// simulate()), among discs, polygons and a map alike, for a robot of any radius. Each summary is
/// the one simulate() gives for that start, up to rounding in the last bits, without per-obstacle
/// clearances (`min_clearance` stays empty; `least_clearance` is filled). Empty when stopped.
std::optional<std::vector<RunSummary>> simulate_batch(const SimulationInput& prototype,
                                                      std::span<const RobotState> starts,
                                                      const BatchOptions& options = {});

}  // namespace apfield
