#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "apfield/core/metric.h"
#include "apfield/core/scenario.h"

namespace apfield {

/// The most runs one sweep may ask for: each is a full simulation.
inline constexpr std::size_t kMaxSweepRuns = 100'000;

/// The most values one swept key may take.
inline constexpr std::size_t kMaxSweepValues = 1'000;

/// The most obstacles a sweep's runs may hold in all: each run keeps a copy of its scenario, so
/// 100,000 runs of 10,000 discs would take minutes to read and 24 GB to hold.
inline constexpr std::size_t kMaxSweepObstacles = 1'000'000;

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

}  // namespace apfield
