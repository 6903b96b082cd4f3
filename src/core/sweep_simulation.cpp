#include "apfield/core/sweep_simulation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

namespace apfield {

std::optional<std::vector<SimulationResult>> simulate_sweep(const SweepPlan& plan,
                                                            bool keep_trajectories,
                                                            const BatchOptions& options) {
  const std::size_t total = plan.runs.size();
  std::vector<SimulationResult> results(total);
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const auto threads = std::clamp<std::size_t>(
      options.threads > 0 ? static_cast<std::size_t>(options.threads) : hardware, 1,
      std::max<std::size_t>(total, 1));
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  auto stopped = [&] { return options.stop && options.stop->load(std::memory_order_relaxed); };
  {
    std::vector<std::jthread> workers;
    for (std::size_t t = 0; t < threads; ++t) {
      workers.emplace_back([&] {
        for (std::size_t r = next++; r < total && !stopped(); r = next++) {
          SimulationResult result = simulate(plan.runs[r].scenario.simulation);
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
    while (done.load() < total && !stopped() && options.progress) {
      options.progress(done.load(), total);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  if (stopped()) return std::nullopt;
  if (options.progress) options.progress(total, total);
  return results;
}

}  // namespace apfield
