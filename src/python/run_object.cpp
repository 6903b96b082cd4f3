#include "run_object.h"

#include <cstddef>
#include <limits>
#include <string>
#include <variant>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "apfield/core/metric.h"
#include "apfield/core/outcome.h"

namespace py = pybind11;

namespace apfield::python {
namespace {

bool is_unicycle(const Scenario& scenario) {
  return std::holds_alternative<UnicycleRobot>(scenario.simulation.robot);
}

const std::vector<RobotState>& states_of(const Run& run) { return run.result.trajectory.states; }

/// t of each state, computed as the trajectory CSV computes it (k dt), s.
py::array_t<double> times(const Run& run) {
  const std::size_t count = states_of(run).size();
  const double dt = run.scenario->simulation.settings.dt;
  py::array_t<double> t(static_cast<py::ssize_t>(count));
  auto cells = t.mutable_unchecked<1>();
  for (std::size_t k = 0; k < count; ++k) {
    cells(static_cast<py::ssize_t>(k)) = static_cast<double>(k) * dt;
  }
  return t;
}

/// One row per state: x, y, then with `full_state` a unicycle's v and theta.
py::array_t<double> state_rows(const Run& run, bool full_state) {
  const std::vector<RobotState>& states = states_of(run);
  const py::ssize_t columns = full_state && is_unicycle(*run.scenario) ? 4 : 2;
  py::array_t<double> rows({static_cast<py::ssize_t>(states.size()), columns});
  auto cells = rows.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < cells.shape(0); ++k) {
    const RobotState& state = states[static_cast<std::size_t>(k)];
    cells(k, 0) = state.position.x();
    cells(k, 1) = state.position.y();
    if (columns == 4) {
      cells(k, 2) = state.speed;
      cells(k, 3) = state.heading;
    }
  }
  return rows;
}

/// The critical points as `apfield simulate --json` lists them: kind, position, potential.
py::list critical_points(Run& run) {
  // Found with the GIL held, so that two threads asking the same Run cannot race on its cache;
  // they take milliseconds.
  if (!run.critical_points) {
    run.critical_points =
        find_critical_points(run.scenario->simulation.field, run.scenario->workspace);
  }
  py::list points;
  for (const CriticalPoint& point : *run.critical_points) {
    py::dict entry;
    entry["kind"] = std::string(to_string(point.kind));
    entry["position"] = py::make_tuple(point.position.x(), point.position.y());
    entry["potential"] = point.potential;
    points.append(entry);
  }
  return points;
}

std::string run_repr(const Run& run) {
  std::string text = "<apfield.Run " + std::string(to_string(run.result.outcome)) + " after " +
                     std::to_string(run.result.metrics.steps) + " steps";
  if (!run.label.empty()) text += ", " + run.label;
  return text + ">";
}

}  // namespace

py::dict metrics_dict(const RunSummary& run, double dt) {
  py::dict metrics;
  for (Metric metric : all_metrics()) {
    metrics[py::str(std::string(to_string(metric)))] =
        metric_value(run, dt, metric).value_or(std::numeric_limits<double>::quiet_NaN());
  }
  return metrics;
}

void add_run_class(py::module_& module) {
  py::class_<Run>(module, "Run", "One simulated run: its states, how it ended and its metrics.")
      .def_property_readonly("t", &times,
                             "numpy float64 array (N,): the time of each state, k dt, s")
      .def_property_readonly(
          "positions", [](const Run& run) { return state_rows(run, false); },
          "numpy float64 array (N, 2): x, y of each state, m")
      .def_property_readonly(
          "states", [](const Run& run) { return state_rows(run, true); },
          "numpy float64 array (N, 2) for an integrator, (N, 4) for a unicycle: x, y, v, theta")
      .def_property_readonly(
          "outcome", [](const Run& run) { return std::string(to_string(run.result.outcome)); },
          "how the run ended, as the CSV files name it: reached, stalled, oscillating, "
          "max_steps, collided or diverged")
      .def_property_readonly(
          "outcome_step", [](const Run& run) { return run.result.outcome_step; },
          "the step at which the outcome happened")
      .def_property_readonly(
          "metrics",
          [](const Run& run) {
            return metrics_dict(run.result, run.scenario->simulation.settings.dt);
          },
          "dict: every metric by its CSV column name, NaN where the run has none")
      .def_property_readonly("critical_points", &critical_points,
                             "list of dicts {kind, position: (x, y), potential}: the minima, "
                             "saddles and maxima of U, as `apfield simulate --json` lists them")
      .def_property_readonly(
          "label", [](const Run& run) { return run.label; },
          "a sweep run's values (\"β = 20\"); empty for apfield.simulate")
      .def("__repr__", &run_repr);
}

}  // namespace apfield::python
