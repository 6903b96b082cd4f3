#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "apfield/core/batch_simulation.h"

namespace apfield {

/// Simulates `count` runs exactly (simulate()), run r from `input(r)`, on every core (so `input`
/// is called from several threads at once), the results in run order. With keep_trajectories
/// false only each run's first and last state are kept. Empty when stopped.
std::optional<std::vector<SimulationResult>> simulate_sweep(
    std::size_t count, const std::function<const SimulationInput&(std::size_t)>& input,
    bool keep_trajectories, const BatchOptions& options = {});

}  // namespace apfield
