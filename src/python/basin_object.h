#pragma once

#include <atomic>
#include <optional>

#include "long_call.h"
#include <pybind11/pybind11.h>

#include "apfield/core/basin.h"
#include "apfield/core/scenario.h"

namespace apfield::python {

/// A basin map, Python's `apfield.Basin`: numpy arrays, row r and column c being the cell whose
/// centre is (x[c], y[r]).
struct Basin {
  int grid = 0;
  pybind11::object x;        ///< float64 (grid,): the cells' centres along x, m
  pybind11::object y;        ///< float64 (grid,): the cells' centres along y, m
  pybind11::object outcome;  ///< str (grid, grid): each cell's outcome name
  pybind11::dict metrics;    ///< metric name -> float64 (grid, grid), NaN where none
};

/// Simulates the map `spec` asks for of `scenario` with simulate_basin(), as `apfield basin`
/// does, `stop` ending it early; called without the GIL. The cells' summaries in cell order, or
/// empty when stopped.
std::optional<std::vector<RunSummary>> simulate_basin_map(const Scenario& scenario,
                                                          const BasinSpec& spec,
                                                          const std::atomic<bool>& stop,
                                                          WorkProgress& progress);

/// The map's summaries as numpy arrays (the GIL held).
Basin basin_arrays(const Scenario& scenario, int grid, const std::vector<RunSummary>& cells);

/// Adds the class `Basin` to `module`.
void add_basin_class(pybind11::module_& module);

}  // namespace apfield::python
