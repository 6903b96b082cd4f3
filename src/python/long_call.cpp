#include "long_call.h"

#include <chrono>
#include <future>
#include <optional>
#include <utility>

namespace py = pybind11;

namespace apfield::python {
namespace {

/// How often the calling thread looks at Ctrl-C and the progress: a tenth of a second feels
/// immediate, and 20 polls a second cost nothing next to the work.
constexpr auto kPollInterval = std::chrono::milliseconds(50);

using Shown = std::pair<std::size_t, std::size_t>;

/// The Python error Ctrl-C or the progress callback raised, if any; `shown` is what the callback
/// was last given.
std::optional<py::error_already_set> poll(const py::object& progress, const WorkProgress& work,
                                          Shown& shown) {
  if (PyErr_CheckSignals() != 0) return py::error_already_set();
  if (progress.is_none()) return std::nullopt;
  const Shown now{work.done(), work.total()};
  if (now == shown || now.second == 0) return std::nullopt;
  shown = now;
  try {
    progress(now.first, now.second);
  } catch (py::error_already_set& failure) {
    return std::move(failure);
  }
  return std::nullopt;
}

}  // namespace

void run_long_call(const LongWork& work, const py::object& progress) {
  std::atomic<bool> stop{false};
  WorkProgress work_progress;
  std::future<void> finished = std::async(std::launch::async, [&] { work(stop, work_progress); });
  std::optional<py::error_already_set> failure;
  Shown shown{0, 0};
  bool done = false;
  while (!done) {
    {
      const py::gil_scoped_release released;
      done = finished.wait_for(kPollInterval) == std::future_status::ready;
    }
    if (!failure) failure = poll(progress, work_progress, shown);
    if (failure) stop.store(true);
  }
  if (failure) throw std::move(*failure);
  finished.get();
  const std::size_t total = work_progress.total();
  if (!progress.is_none() && shown != Shown{total, total}) progress(total, total);
}

}  // namespace apfield::python
