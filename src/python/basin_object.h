#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "long_call.h"
#include <pybind11/numpy.h>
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

/// A basin map being made: the arrays its cells are written into without the GIL, each cell's
/// outcome as its index in kOutcomes until outcome_names() turns them into names.
class BasinInProgress {
 public:
  /// Allocates the arrays of a grid x grid map over `scenario`'s workspace (the GIL held).
  BasinInProgress(const Scenario& scenario, int grid);

  /// Simulates the map `spec` asks for with simulate_basin(), as `apfield basin` does, writing
  /// each slice of cells into the arrays; false when `stop` ended it. Called without the GIL.
  bool simulate(const Scenario& scenario, const BasinSpec& spec, const std::atomic<bool>& stop,
                WorkProgress& progress);

  /// The finished map (the GIL held).
  Basin finish() &&;

 private:
  Basin basin_;
  pybind11::array_t<std::uint8_t> outcome_codes_;
  std::uint8_t* codes_ = nullptr;
  std::vector<double*> metric_cells_;  ///< one per metric of all_metrics()
};

/// Adds the class `Basin` to `module`.
void add_basin_class(pybind11::module_& module);

}  // namespace apfield::python
