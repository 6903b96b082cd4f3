#pragma once

#include <optional>
#include <string>
#include <vector>

#include "apfield/core/basin.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_builder.h"

namespace apfield {

/// What a basin map shows of one cell.
struct BasinCell {
  Outcome outcome = Outcome::max_steps;
  std::optional<double> time_to_reach;  ///< s
};

/// A computed basin map: one cell per start, row by row from the bottom-left.
struct BasinMap {
  int grid = 0;  ///< cells along each side
  std::vector<BasinCell> cells;
};

/// The map as a figure: every cell coloured by its outcome (or by its time to reach the goal),
/// the obstacles and goal on top, a legend with each outcome's share, a colour bar for times.
/// The cells whose centre the robot does not fit at (it overlaps an obstacle there) are left
/// blank and out of the shares.
/// Precondition: map.cells.size() == grid * grid.
Figure build_basin_figure(const FigureSpec& figure, const Scenario& scenario, const BasinSpec& spec,
                          const BasinMap& map);

/// The colour a basin map gives an outcome.
Color outcome_color(Outcome outcome);

}  // namespace apfield
