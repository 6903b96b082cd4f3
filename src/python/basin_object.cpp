#include "basin_object.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <pybind11/numpy.h>

#include "apfield/core/metric.h"
#include "apfield/core/outcome.h"

namespace py = pybind11;

namespace apfield::python {
namespace {

/// Cells simulated at a time, so that the starts of a 2000 x 2000 map are not all held at once.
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

/// Outcome names as a numpy str array: the names indexed by each cell's outcome.
py::object outcome_names(int grid, const std::vector<RunSummary>& cells) {
  py::array_t<std::uint8_t> codes({grid, grid});
  std::uint8_t* code = codes.mutable_data();
  for (const RunSummary& cell : cells) *code++ = static_cast<std::uint8_t>(cell.outcome);
  py::list names;
  for (Outcome outcome : kOutcomes) names.append(std::string(to_string(outcome)));
  return py::module_::import("numpy").attr("array")(names)[codes];
}

py::array_t<double> metric_cells(int grid, const std::vector<RunSummary>& cells, double dt,
                                 Metric metric) {
  py::array_t<double> values({grid, grid});
  double* value = values.mutable_data();
  for (const RunSummary& cell : cells) {
    *value++ = metric_value(cell, dt, metric).value_or(std::numeric_limits<double>::quiet_NaN());
  }
  return values;
}

}  // namespace

std::optional<std::vector<RunSummary>> simulate_basin_map(const Scenario& scenario,
                                                          const BasinSpec& spec,
                                                          const std::atomic<bool>& stop,
                                                          WorkProgress& progress) {
  const auto total = static_cast<std::size_t>(spec.grid) * static_cast<std::size_t>(spec.grid);
  const auto headings = static_cast<std::size_t>(std::max(spec.headings, 1));
  progress.report(0, total * headings);
  std::vector<RunSummary> cells;
  cells.reserve(total);
  for (std::size_t begin = 0; begin < total; begin += kCellsPerSlice) {
    const IndexRange part{begin, std::min(begin + kCellsPerSlice, total)};
    const BatchOptions batch{.stop = &stop, .progress = [&](std::size_t done, std::size_t) {
                               progress.report(begin * headings + done, total * headings);
                             }};
    auto runs = simulate_basin(scenario, spec, part, batch);
    if (!runs) return std::nullopt;
    cells.insert(cells.end(), runs->begin(), runs->end());
  }
  return cells;
}

Basin basin_arrays(const Scenario& scenario, int grid, const std::vector<RunSummary>& cells) {
  Basin basin{.grid = grid,
              .x = centres(scenario.workspace, grid, true),
              .y = centres(scenario.workspace, grid, false),
              .outcome = outcome_names(grid, cells),
              .metrics = {}};
  for (Metric metric : all_metrics()) {
    basin.metrics[py::str(std::string(to_string(metric)))] =
        metric_cells(grid, cells, scenario.simulation.settings.dt, metric);
  }
  return basin;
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
