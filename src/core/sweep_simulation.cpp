#include "apfield/core/sweep_simulation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

namespace apfield {

std::optional<std::vector<SimulationResult>> simulate_sweep(
    std::size_t count, const std::function<const SimulationInput&(std::size_t)>& input,
    bool keep_trajectories, const BatchOptions& options) {
  std::vector<SimulationResult> results(count);
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const auto threads = std::clamp<std::size_t>(
      options.threads > 0 ? static_cast<std::size_t>(options.threads) : hardware, 1,
      std::max<std::size_t>(count, 1));
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  auto stopped = [&] { return options.stop && options.stop->load(std::memory_order_relaxed); };
  {
    std::vector<std::jthread> workers;
    for (std::size_t t = 0; t < threads; ++t) {
      workers.emplace_back([&] {
        for (std::size_t r = next++; r < count && !stopped(); r = next++) {
          SimulationResult result = simulate(input(r));
          if (!keep_trajectories) {
            std::vector<RobotState>& states = result.trajectory.states;
            states = {states.front(), states.back()};
            result.trajectory.controls.clear();
          }
          results[r] = std::move(result);
          ++done;
        }
      });
    }
    while (done.load() < count && !stopped() && options.progress) {
      options.progress(done.load(), count);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  if (stopped()) return std::nullopt;
  if (options.progress) options.progress(count, count);
  return results;
}

}  // namespace apfield
