#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "apfield/figure/figure.h"
#include "apfield/figure/figure_builder.h"

namespace apfield::detail {

// The pieces of a workspace map that figure_builder.cpp draws, for the other figures drawn over a
// workspace (basin maps, sweeps), so that all of them look alike.

/// The value a `fraction` of the way up the sorted values; 0 for none.
double percentile(std::vector<double> values, double fraction);

/// The scale's label, saying where it is clipped when it is: "log₁₀ U (clipped above 2.1)".
std::string clipped_label(const ColorScale& scale);

/// Axes over the scenario's workspace, labelled in metres.
Axes workspace_axes(const FigureSpec& spec, const Scenario& scenario);

/// The obstacles as discs and point markers, when the spec shows them, the discs rimmed in white
/// as the points are, so that they stand out from the black cells of a collision around them.
void add_obstacle_layers(const FigureSpec& spec, Axes& axes, const Scenario& scenario);

/// The goal's star and its tolerance ring to scale, when the spec shows the goal; drawn last.
void add_goal_layer(const FigureSpec& spec, Axes& axes, const Scenario& scenario);

/// One run, or several overlaid, as build_figure draws them, overlaid run i in `colors[i]` (one
/// colour per run).
Axes trajectories_axes(const FigureSpec& spec, const std::vector<FigureRun>& runs,
                       const std::vector<Color>& colors);

/// The colour of run `index` of `count` overlaid runs.
Color series_color(std::size_t index, std::size_t count);

/// The colours of `count` overlaid runs, by series_color.
std::vector<Color> series_colors(std::size_t count);

}  // namespace apfield::detail
