#include "apfield/core/basin.h"

#include <array>
#include <cassert>
#include <numbers>

namespace apfield {
namespace {

/// How bad an outcome is, 0 for reached, for the worst case over headings.
int severity(Outcome outcome) {
  switch (outcome) {
    case Outcome::reached:
      return 0;
    case Outcome::max_steps:
      return 1;
    case Outcome::oscillating:
      return 2;
    case Outcome::stalled:
      return 3;
    case Outcome::diverged:
      return 4;
    case Outcome::collided:
      return 5;
  }
  return 0;
}

/// The middle of cell `i` of `size` cells over [low, high], (2 size low + (2i + 1)(high - low)) /
/// (2 size): for whole-number bounds every term is exact and the quotient is rounded once, so the
/// centre is the double nearest its decimal (0.0375, not 0.037500000000000006).
double cell_middle(double low, double high, int size, std::size_t i) {
  const double cells = 2.0 * size;
  return (cells * low + (2.0 * static_cast<double>(i) + 1.0) * (high - low)) / cells;
}

}  // namespace

IndexRange shard_range(std::size_t total, Shard shard) {
  assert(shard.count > 0 && shard.index >= 0 && shard.index < shard.count);
  const auto count = static_cast<std::size_t>(shard.count);
  const auto index = static_cast<std::size_t>(shard.index);
  return {total / count * index + std::min(index, total % count),
          total / count * (index + 1) + std::min(index + 1, total % count)};
}

Vec2 cell_center(const Workspace& workspace, int size, std::size_t index) {
  const auto n = static_cast<std::size_t>(size);
  return {cell_middle(workspace.x_min, workspace.x_max, size, index % n),
          cell_middle(workspace.y_min, workspace.y_max, size, index / n)};
}

std::vector<double> basin_headings(const BasinSpec& spec, const Scenario& scenario) {
  if (spec.headings <= 1) return {spec.heading.value_or(scenario.simulation.start.heading)};
  std::vector<double> headings;
  for (int k = 0; k < spec.headings; ++k) {
    headings.push_back(-std::numbers::pi + 2.0 * std::numbers::pi * k / spec.headings);
  }
  return headings;
}

bool is_worse(const RunSummary& a, const RunSummary& b) {
  if (severity(a.outcome) != severity(b.outcome)) return severity(a.outcome) > severity(b.outcome);
  return a.outcome == Outcome::reached && a.outcome_step > b.outcome_step;
}

std::optional<std::vector<RunSummary>> simulate_basin(const Scenario& scenario,
                                                      const BasinSpec& spec, IndexRange cells,
                                                      const BatchOptions& options) {
  const std::vector<double> headings = basin_headings(spec, scenario);
  std::vector<RobotState> starts;
  starts.reserve(cells.size() * headings.size());
  for (double heading : headings) {
    for (std::size_t cell = cells.begin; cell < cells.end; ++cell) {
      RobotState start = scenario.simulation.start;
      start.position = cell_center(scenario.workspace, spec.grid, cell);
      start.heading = heading;
      starts.push_back(start);
    }
  }
  auto runs = simulate_batch(scenario.simulation, starts, options);
  if (!runs) return std::nullopt;
  // The first heading's runs become the result; later headings replace the cells they do worse in.
  for (std::size_t h = 1; h < headings.size(); ++h) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      RunSummary& candidate = (*runs)[h * cells.size() + c];
      if (is_worse(candidate, (*runs)[c])) (*runs)[c] = std::move(candidate);
    }
  }
  runs->resize(cells.size());
  return runs;
}

}  // namespace apfield
