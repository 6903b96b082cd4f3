#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "apfield/core/critical_points.h"
#include "apfield/core/scenario.h"
#include "apfield/core/simulation.h"

namespace apfield::python {

/// One simulated run, Python's `apfield.Run`: what simulate() gave and the scenario it ran.
struct Run {
  std::shared_ptr<const Scenario> scenario;
  SimulationResult result;
  std::string label;  ///< a sweep run's ("β = 20"); empty for apfield.simulate
  /// U's critical points for the scenario's field, found when first asked for (they cost more
  /// than many runs).
  std::optional<std::vector<CriticalPoint>> critical_points;
};

/// Every metric by its CSV name, NaN where the run has no value: the cells of a sweep or basin
/// CSV row, unrounded.
pybind11::dict metrics_dict(const RunSummary& run, double dt);

/// Adds the class `Run` to `module`.
void add_run_class(pybind11::module_& module);

}  // namespace apfield::python
