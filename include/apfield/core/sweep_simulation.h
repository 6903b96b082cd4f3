#pragma once

#include <optional>
#include <vector>

#include "apfield/core/batch_simulation.h"
#include "apfield/core/sweep_plan.h"

namespace apfield {

/// Simulates every run of the plan exactly (simulate()), on every core, in the plan's order. With
/// keep_trajectories false only each run's first and last state are kept. Empty when stopped.
std::optional<std::vector<SimulationResult>> simulate_sweep(const SweepPlan& plan,
                                                            bool keep_trajectories,
                                                            const BatchOptions& options = {});

}  // namespace apfield
