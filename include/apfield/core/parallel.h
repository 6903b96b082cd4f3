#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <system_error>
#include <thread>
#include <vector>

namespace apfield {

/// Calls `work(i)` for every i in [0, count) on up to `threads` threads (0: one per hardware
/// thread), each taking the next index as it finishes one; returns once all are done. `work`
/// writes only to its own index's slot, so that results do not depend on the scheduling.
template <class Work>
void for_each_index(std::size_t count, unsigned threads, const Work& work) {
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::clamp<std::size_t>(threads > 0 ? threads : hardware, 1, std::max<std::size_t>(count, 1));
  std::atomic<std::size_t> next{0};
  auto take_work = [&] {
    for (std::size_t i = next++; i < count; i = next++) work(i);
  };
  {
    // This thread takes a share too. A helper that cannot start (a thread limit) leaves its share
    // to the others: fewer threads, the same results.
    std::vector<std::jthread> helpers;
    for (std::size_t t = 1; t < workers; ++t) {
      try {
        helpers.emplace_back(take_work);
      } catch (const std::system_error&) {
        break;
      }
    }
    take_work();
  }
}

}  // namespace apfield
