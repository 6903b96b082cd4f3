#include "long_run.h"

#include <csignal>
#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace apfield::cli {
namespace {

std::atomic<bool> interrupt_flag{false};

extern "C" void on_interrupt(int) { interrupt_flag.store(true); }

using Handler = void (*)(int);
Handler previous_handler = SIG_DFL;

}  // namespace

InterruptGuard::InterruptGuard() {
  interrupt_flag.store(false);
  previous_handler = std::signal(SIGINT, on_interrupt);
}

InterruptGuard::~InterruptGuard() { std::signal(SIGINT, previous_handler); }

const std::atomic<bool>& interrupted() { return interrupt_flag; }

ProgressBar::ProgressBar(std::string what, bool quiet)
    : what_(std::move(what)),
      enabled_(!quiet && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::cerr << "\r\033[K" << std::flush;
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < 1.0) return;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  constexpr int kWidth = 30;
  const auto filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0.0;
  char line[160];
  std::snprintf(line, sizeof line, "\r%s [%s] %3.0f%%  %zu/%zu  %.0f s left\033[K", what_.c_str(),
                bar.c_str(), 100 * fraction, done, total, left);
  std::cerr << line << std::flush;
  drawn_ = true;
}

Result<std::vector<ImageFormat>, Error> parse_formats(const std::vector<std::string>& names) {
  std::vector<ImageFormat> formats;
  for (const std::string& name : names) {
    const auto format = image_format_from_string(name);
    if (!format)
      return Error{ErrorKind::bad_input, "--format: '" + name + "' is not one of png, svg, pdf"};
    formats.push_back(*format);
  }
  return formats;
}

}  // namespace apfield::cli
