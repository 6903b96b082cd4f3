#pragma once

#include <cstddef>
#include <vector>

#include "apfield/core/batch_simulation.h"

namespace apfield::testing {

/// Starts at the centres of an n x n grid over [0, 10]^2, with the prototype's speed and heading.
std::vector<RobotState> grid_starts(const SimulationInput& prototype, int n);

/// 100 small discs scattered over [0, 10]^2, enough for the batch kernel to look them up in its
/// index, none within 0.3 m of any of `starts`: a start on a rim is flung away by a steep field,
/// and its run then turns on rounding.
std::vector<Disc> many_discs(const std::vector<RobotState>& starts);

/// Expects simulate_batch with `kernel` to give what simulate() gives for every start of the
/// n x n grid: the same outcome at the same step, every metric to 1e-9 (relative to 1 + its size),
/// and at least `least_outcomes` different outcomes over the grid.
void expect_batch_matches_exact(const SimulationInput& prototype, int n, BatchKernel kernel,
                                std::size_t least_outcomes = 3);

/// The same for every build of the kernel (automatic, AVX2 and the baseline), against one exact
/// run per start.
void expect_every_build_matches_exact(const SimulationInput& prototype, int n,
                                      std::size_t least_outcomes = 3);

/// The same from `starts`.
void expect_every_build_matches_exact(const SimulationInput& prototype,
                                      const std::vector<RobotState>& starts,
                                      std::size_t least_outcomes = 3);

}  // namespace apfield::testing
