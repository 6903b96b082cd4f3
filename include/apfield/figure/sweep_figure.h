#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "apfield/core/metric.h"
#include "apfield/core/scenario.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_builder.h"

namespace apfield {

/// One swept key and its values.
struct SweepAxis {
  std::string key;                  ///< key path, "potential.repulsive.weight"
  std::string label;                ///< how plots and legends name it: "β", "obstacles[0].center"
  std::vector<std::string> values;  ///< each value as YAML flow text: "20", "[3, 3]"
  std::vector<double> positions;    ///< where each value sits on a plot's x axis
  std::string position_label;       ///< the x axis label: "β", "obstacles[0].center: distance
                                    ///< from [3, 3] [m]"
};

/// One point of a sweep: which value of each axis, and the scenario with them set.
struct SweepRun {
  std::vector<std::size_t> value_index;  ///< one per axis
  std::string label;                     ///< "β = 20, obstacles[0].center = [3, 3]"
  Scenario scenario;
};

/// What a sweep runs: the grid of every axis' values, first axis fastest, and the metric its plot
/// shows.
struct SweepPlan {
  std::vector<SweepAxis> axes;
  std::vector<SweepRun> runs;
  Metric metric = Metric::path_length;
};

/// The most runs whose trajectories a sweep figure overlays; beyond it only the metric is drawn.
inline constexpr std::size_t kMaxSweepTrajectories = 24;

/// A sweep as a figure: the trajectories overlaid (a one-key sweep of at most
/// kMaxSweepTrajectories runs) beside a plot of the plan's metric against the first key, one line
/// per combination of the other keys' values, with no line through a run that collided or
/// diverged (its point, if it has a value, is a cross). `results` holds one result per run of the
/// plan; their trajectories are needed only when they are drawn.
Figure build_sweep_figure(const FigureSpec& figure, const SweepPlan& plan,
                          const std::vector<SimulationResult>& results);

/// True when the sweep figure draws the runs' trajectories.
bool sweep_draws_trajectories(const SweepPlan& plan);

}  // namespace apfield
