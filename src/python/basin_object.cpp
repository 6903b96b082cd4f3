#include "basin_object.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "apfield/core/metric.h"
#include "apfield/core/outcome.h"

namespace py = pybind11;

namespace apfield::python {
namespace {

/// Cells simulated at a time, so that a 2000 x 2000 map's run summaries (about 200 bytes each)
/// are not all held at once, only its arrays (the 13 metrics' 8 bytes and the outcome's 1).
constexpr std::size_t kCellsPerSlice = std::size_t{1} << 16;

py::array_t<double> centres(const Workspace& workspace, int grid, bool along_x) {
  const auto n = static_cast<std::size_t>(grid);
  py::array_t<double> values(grid);
  auto cells = values.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 centre = cell_center(workspace, grid, along_x ? i : i * n);
    cells(static_cast<py::ssize_t>(i)) = along_x ? centre.x() : centre.y();
  }
  return values;
}

}  // namespace

BasinInProgress::BasinInProgress(const Scenario& scenario, int grid)
    : basin_{.grid = grid,
             .x = centres(scenario.workspace, grid, true),
             .y = centres(scenario.workspace, grid, false),
             .outcome = py::none(),
             .metrics = {}},
      outcome_codes_({grid, grid}),
      codes_(outcome_codes_.mutable_data()) {
  for (Metric metric : all_metrics()) {
    py::array_t<double> cells({grid, grid});
    metric_cells_.push_back(cells.mutable_data());
    basin_.metrics[py::str(std::string(to_string(metric)))] = std::move(cells);
  }
}

bool BasinInProgress::simulate(const Scenario& scenario, const BasinSpec& spec,
                               const std::atomic<bool>& stop, WorkProgress& progress) {
  const auto total = static_cast<std::size_t>(spec.grid) * static_cast<std::size_t>(spec.grid);
  const auto headings = static_cast<std::size_t>(std::max(spec.headings, 1));
  const double dt = scenario.simulation.settings.dt;
  const std::span<const Metric> metrics = all_metrics();
  progress.report(0, total * headings);
  for (std::size_t begin = 0; begin < total; begin += kCellsPerSlice) {
    const IndexRange part{begin, std::min(begin + kCellsPerSlice, total)};
    const BatchOptions batch{.stop = &stop, .progress = [&](std::size_t done, std::size_t) {
                               progress.report(begin * headings + done, total * headings);
                             }};
    const auto runs = simulate_basin(scenario, spec, part, batch);
    if (!runs) return false;
    for (std::size_t r = 0; r < runs->size(); ++r) {
      const RunSummary& run = (*runs)[r];
      codes_[begin + r] = static_cast<std::uint8_t>(run.outcome);
      for (std::size_t m = 0; m < metrics.size(); ++m) {
        metric_cells_[m][begin + r] =
            metric_value(run, dt, metrics[m]).value_or(std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  return true;
}

Basin BasinInProgress::finish() && {
  py::list names;
  for (Outcome outcome : kOutcomes) names.append(std::string(to_string(outcome)));
  basin_.outcome = py::module_::import("numpy").attr("array")(names)[outcome_codes_];
  return std::move(basin_);
}

void add_basin_class(py::module_& module) {
  py::class_<Basin>(module, "Basin",
                    "A basin map: which start points reach the goal. Cell [r, c] starts at "
                    "(x[c], y[r]); row 0 is the bottom of the workspace.")
      .def_readonly("grid", &Basin::grid, "cells along each side")
      .def_readonly("x", &Basin::x, "numpy float64 array (grid,): cell centres along x, m")
      .def_readonly("y", &Basin::y, "numpy float64 array (grid,): cell centres along y, m")
      .def_readonly("outcome", &Basin::outcome,
                    "numpy str array (grid, grid): each cell's outcome (its worst over the "
                    "headings)")
      .def_readonly("metrics", &Basin::metrics,
                    "dict: metric name -> numpy float64 array (grid, grid), NaN where a cell's "
                    "run has no value")
      .def("__repr__", [](const Basin& basin) {
        return "<apfield.Basin " + std::to_string(basin.grid) + " x " + std::to_string(basin.grid) +
               ">";
      });
}

}  // namespace apfield::python
