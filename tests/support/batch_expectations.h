#pragma once

#include <cstddef>
#include <vector>

#include "apfield/core/batch_simulation.h"

namespace apfield::testing {

/// Starts at the centres of an n x n grid over [0, 10]^2, with the prototype's speed and heading.
std::vector<RobotState> grid_starts(const SimulationInput& prototype, int n);

/// Expects simulate_batch with `kernel` to give what simulate() gives for every start of the
/// n x n grid: the same outcome at the same step, every metric to 1e-9 (relative to 1 + its size),
/// and at least `least_outcomes` different outcomes over the grid.
void expect_batch_matches_exact(const SimulationInput& prototype, int n, BatchKernel kernel,
                                std::size_t least_outcomes = 3);

}  // namespace apfield::testing
