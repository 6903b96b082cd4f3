#include "apfield/figure/basin_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "map_layers.h"

#include "apfield/core/basin.h"
#include "apfield/core/outcome.h"
#include "apfield/core/potential.h"

namespace apfield {
namespace {

std::string percent(std::size_t part, std::size_t whole) {
  // A map without a start the robot fits at has no shares: 0 of 0 reads as 0 %, not NaN.
  const double share =
      whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), share < 0.1 && part > 0 ? "%.1g" : "%.1f", share);
  return std::string(text.data()) + " %";
}

std::string heading_words(const BasinSpec& spec, const Scenario& scenario) {
  if (!std::holds_alternative<UnicycleRobot>(scenario.simulation.robot)) return "";
  if (spec.headings > 1) return " · worst of " + std::to_string(spec.headings) + " headings";
  std::array<char, 32> heading{};
  std::snprintf(heading.data(), heading.size(), "%.3g",
                spec.heading.value_or(scenario.simulation.start.heading));
  return " · θ₀ = " + std::string(heading.data()) + " rad";
}

/// Per cell, whether the robot fits at its centre: the starts where it overlaps an obstacle are
/// no navigation problem (their runs end in a collision at once), so they are left out of the
/// map and of its shares, and on a map, whose obstacles are much of the grid, would otherwise
/// swamp them.
std::vector<bool> starts_with_room(const Scenario& scenario, int grid) {
  const Environment& environment = scenario.simulation.field.environment;
  const std::size_t cells = static_cast<std::size_t>(grid) * static_cast<std::size_t>(grid);
  std::vector<bool> fits(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    fits[i] = !touches_any(environment, cell_center(scenario.workspace, grid, i));
  }
  return fits;
}

}  // namespace

Color outcome_color(Outcome outcome) {
  // Chosen to stay apart from one another and from the viridis of a time map under deuteranopia
  // and protanopia, and apart in lightness in a greyscale print (tests/figure/basin_figure_test):
  // Okabe and Ito's sky blue for the goal reached, black for a collision, a dark red, a deep blue
  // and a violet for the other failures; max_steps is a neutral light grey because it is no
  // verdict on the method.
  switch (outcome) {
    case Outcome::reached:
      return okabe_ito::kSkyBlue;
    case Outcome::stalled:
      return {0.65, 0.15, 0.0};
    case Outcome::oscillating:
      return {0.0, 0.0, 0.65};
    case Outcome::max_steps:
      return {0.9, 0.9, 0.9};
    case Outcome::collided:
      return okabe_ito::kBlack;
    case Outcome::diverged:
      return {0.75, 0.3, 0.95};
  }
  return {};
}

Figure build_basin_figure(const FigureSpec& figure, const Scenario& scenario, const BasinSpec& spec,
                          const BasinMap& map) {
  const Workspace& w = scenario.workspace;
  Axes axes = detail::workspace_axes(figure, scenario);
  const double cell_width = (w.x_max - w.x_min) / map.grid;
  const double cell_height = (w.y_max - w.y_min) / map.grid;
  // Cells are square on the page only for a square workspace; the map is drawn in x cells.
  CategoryMap categories{.origin = {w.x_min + 0.5 * cell_width, w.y_min + 0.5 * cell_height},
                         .spacing = cell_width,
                         .columns = map.grid,
                         .rows = map.grid};
  const std::vector<bool> fits = starts_with_room(scenario, map.grid);
  std::array<std::size_t, kOutcomes.size()> counts{};
  std::size_t starts = 0;
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    if (!fits[i]) continue;
    ++counts[static_cast<std::size_t>(map.cells[i].outcome)];
    ++starts;
  }
  const bool by_time = figure.basin_coloring == BasinColoring::time;
  for (Outcome outcome : kOutcomes) {
    const std::size_t count = counts[static_cast<std::size_t>(outcome)];
    std::string label = std::string(outcome_label(outcome)) + " · " + percent(count, starts);
    if (by_time && outcome == Outcome::reached) label.clear();
    categories.categories.push_back({outcome_color(outcome), label});
  }
  // Where a robot with a size, or the walls of a map, leave no room, the blank cells are no
  // obstacle: the legend says what they are. Among discs and a point robot they lie under the
  // discs drawn on top.
  const Environment& environment = scenario.simulation.field.environment;
  const bool blanks_show = environment.map || environment.robot_radius > 0.0;
  const auto no_room = static_cast<std::uint8_t>(categories.categories.size());
  categories.categories.push_back({palette::kNoRoom, "no room for the robot (left out)"});
  // Only a map coloured by time has a heat map: a megabyte of times the others need not fill.
  std::vector<double> times;
  std::vector<double> reached_times;
  categories.cells.reserve(map.cells.size());
  if (by_time) {
    times.reserve(map.cells.size());
    reached_times.reserve(counts[static_cast<std::size_t>(Outcome::reached)]);
  }
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    const BasinCell& cell = map.cells[i];
    const bool timed = fits[i] && by_time && cell.outcome == Outcome::reached && cell.time_to_reach;
    const bool drawn = fits[i] && !timed;
    const std::uint8_t blank = fits[i] || !blanks_show ? kNoCategory : no_room;
    categories.cells.push_back(drawn ? static_cast<std::uint8_t>(cell.outcome) : blank);
    if (by_time) {
      times.push_back(timed ? *cell.time_to_reach : std::numeric_limits<double>::quiet_NaN());
    }
    if (timed) reached_times.push_back(*cell.time_to_reach);
  }
  if (by_time) {
    // The scale ends at the 99th percentile: a few very slow starts would otherwise squeeze every
    // other cell into the dark end of the map.
    const double top = detail::percentile(reached_times, 0.99);
    ColorScale scale{ColorMap::viridis, 0.0, top > 0.0 ? top : 1.0, "time to reach the goal [s]"};
    scale.clipped_high = std::any_of(reached_times.begin(), reached_times.end(),
                                     [&scale](double time) { return time > scale.max; });
    scale.label = detail::clipped_label(scale);
    axes.layers.emplace_back(
        Heatmap{categories.origin, cell_width, map.grid, map.grid, std::move(times), scale});
    axes.colorbar = scale;
  }
  axes.layers.emplace_back(std::move(categories));
  detail::add_obstacle_layers(figure, axes, scenario);
  detail::add_goal_layer(figure, axes, scenario);

  Figure result;
  const FigurePage page = figure_page(figure, PageShape::square);
  result.width = page.width;
  result.height = page.height;
  result.typography = figure.look().typography;
  result.title = figure.title.empty() ? scenario.title : figure.title;
  if (figure.parameters) {
    result.subtitle = parameter_line(scenario) + " · " + std::to_string(map.grid) + " × " +
                      std::to_string(map.grid) + " starts" + heading_words(spec, scenario);
  }
  result.legend = figure.legend;
  result.panels.push_back(std::move(axes));
  return result;
}

}  // namespace apfield
