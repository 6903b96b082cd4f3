#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/image_format.h"

namespace apfield::cli {

/// While alive, Ctrl-C (SIGINT) sets `interrupted()` instead of killing the process, so that a
/// long batch stops at its next block and the command exits without writing anything.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

/// True once Ctrl-C was pressed under an InterruptGuard.
const std::atomic<bool>& interrupted();

/// What a command stopped by Ctrl-C says.
inline constexpr const char* kInterruptedMessage = "interrupted: nothing was written";

/// A progress bar on standard error: drawn only when standard error is a terminal, the command is
/// not quiet, and the work has already taken a second; erased when done.
class ProgressBar {
 public:
  ProgressBar(std::string what, bool quiet);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t done, std::size_t total);

 private:
  std::string what_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

/// The formats named on the command line ("png", "svg", "pdf"), or what is wrong with them (bad
/// input).
Result<std::vector<ImageFormat>, Error> parse_formats(const std::vector<std::string>& names);

}  // namespace apfield::cli
