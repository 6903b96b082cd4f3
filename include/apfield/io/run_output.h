#pragma once

#include <string>

#include "apfield/core/critical_points.h"
#include "apfield/core/scenario.h"
#include "apfield/core/simulation.h"

namespace apfield {

/// The trajectory as CSV: a header `step,t,x,y` (integrator) or `step,t,x,y,v,theta` (unicycle),
/// then one row per state from the initial one. Numbers are printed in their shortest form that
/// reads back to the same double.
std::string trajectory_csv(const Scenario& scenario, const SimulationResult& result);

/// The run's outcome and metrics as a JSON object (docs/commands.md lists the keys), with
/// `critical_points`, those find_critical_points gives for the scenario's field and workspace.
std::string run_json(const Scenario& scenario, const std::string& scenario_file,
                     const SimulationResult& result,
                     const std::vector<CriticalPoint>& critical_points);

/// A few lines a person reads: outcome, final position, distance to the goal, clearance, steps,
/// and `critical_points` (as for run_json).
std::string run_summary(const Scenario& scenario, const std::string& scenario_file,
                        const SimulationResult& result,
                        const std::vector<CriticalPoint>& critical_points);

/// The columns a CSV row of one run's summary has: `outcome`, then every metric by name.
std::string summary_csv_header();

/// One run's summary as those columns: numbers to 12 significant digits in their shortest form (a
/// time of 191 steps of 0.01 s is 1.91), a metric the run does not have left empty.
std::string summary_csv_cells(const RunSummary& run, double dt);

/// Appends summary_csv_cells(run, dt) to `out`, formatting in place: for files of millions of rows.
void append_summary_csv_cells(std::string& out, const RunSummary& run, double dt);

}  // namespace apfield
