#pragma once

#include <vector>

#include "apfield/core/sweep_plan.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_builder.h"

namespace apfield {

/// The most runs whose trajectories a sweep figure overlays; beyond it only the metric is drawn.
inline constexpr std::size_t kMaxSweepTrajectories = 24;

/// A sweep as a figure: the trajectories overlaid (a one-key sweep of at most
/// kMaxSweepTrajectories runs) beside a plot of the plan's metric against the first key, one line
/// per combination of the other keys' values. `results` holds one result per run of the plan;
/// their trajectories are needed only when they are drawn.
Figure build_sweep_figure(const FigureSpec& figure, const SweepPlan& plan,
                          const std::vector<SimulationResult>& results);

/// True when the sweep figure draws the runs' trajectories.
bool sweep_draws_trajectories(const SweepPlan& plan);

}  // namespace apfield
