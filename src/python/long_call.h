#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

#include <pybind11/pybind11.h>

namespace apfield::python {

/// How far a long call's work has got: written by the work, from any thread, and read by the
/// thread that called it.
class WorkProgress {
 public:
  /// `done` of `total` units (runs, starts) finished.
  void report(std::size_t done, std::size_t total) {
    total_.store(total);
    done_.store(done);
  }
  std::size_t done() const { return done_.load(); }
  std::size_t total() const { return total_.load(); }

 private:
  std::atomic<std::size_t> done_{0};
  std::atomic<std::size_t> total_{0};
};

/// A long call's work: it runs without the GIL, so it touches no Python object; it ends early once
/// `stop` is set and reports how far it has got to `progress`.
using LongWork = std::function<void(const std::atomic<bool>& stop, WorkProgress& progress)>;

/// Runs `work` on a worker thread. The calling thread releases the GIL and, every 50 ms while the
/// work runs, takes it back to run Python's signal handlers (Ctrl-C) and to call `progress(done,
/// total)` (a callable, or None) when the numbers changed since it last did (once the work has
/// reported a total), and (total, total) once when the work is done. Ctrl-C's KeyboardInterrupt, or
/// an exception `progress` raises, sets the stop flag; it is raised once the work has stopped. An
/// exception of the work is raised as pybind11 maps it.
void run_long_call(const LongWork& work, const pybind11::object& progress);

}  // namespace apfield::python
