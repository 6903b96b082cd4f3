#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/core/scenario.h"

namespace apfield {

/// One number of a scenario as figures name it: "η = 20", "ρ₀ = 2 m", "299 steps".
struct Parameter {
  std::string name;          ///< words before the symbol that say whose it is ("vortex", "offset
                             ///< point"); usually empty
  std::string symbol;        ///< "η", "K₁", "dt"; for a count, what it counts: "steps"
  double value = 0.0;        ///< in `unit`
  std::string unit;          ///< "m", "s", "1/s"; empty for a pure number
  std::string key_path;      ///< the scenario-file key that sets it: "potential.repulsive.weight"
  bool count = false;        ///< written "299 steps" rather than "steps = 299"
  bool unit_in_line = true;  ///< false where the parameter line leaves the unit to the reader
                             ///< ("K₁ = 1") but an axis states it ("K₁ [1/s]")
};

/// One item of the parameter line: a part of the scenario (the robot, a potential term, the time
/// integration) with its numbers, written "NAME MAIN (NOTE, DETAILS..., LAST_NOTE)".
struct ParameterItem {
  std::string key_path;            ///< the scenario-file key of that part: "potential.repulsive"
  std::string name;                ///< "unicycle", "navigation function", "RK4"; may be empty
  std::optional<Parameter> main;   ///< the number the item is about: "η = 20"
  std::string note;                ///< first in the brackets: "FIRAS", "conic"; may be empty
  std::vector<Parameter> details;  ///< then in the brackets: "ρ₀ = 2 m"
  std::string last_note;           ///< last in the brackets: "saturated"; may be empty
};

/// The items of the scenario's parameter line, in its order: the robot, each potential term, the
/// integrator when it is not Euler's, dt and the steps.
std::vector<ParameterItem> parameter_items(const Scenario& scenario);

/// Every number of the scenario that figures name: those of parameter_items(), in their order,
/// then those the line leaves out (a unicycle's start speed and heading, the goal tolerance).
std::vector<Parameter> parameters(const Scenario& scenario);

/// The parameter of `scenario` that `key_path` sets; empty when none does.
std::optional<Parameter> parameter_at(const Scenario& scenario, std::string_view key_path);

/// How an axis or a legend names the parameter: its name and symbol, "K₁", "vortex η".
std::string parameter_label(const Parameter& parameter);

/// True when a and b are the same part of a scenario with the same numbers, whatever their values.
bool alike(const ParameterItem& a, const ParameterItem& b);

/// The item as the parameter line writes it for one or more runs, whose versions of it are all
/// alike(): "η = 20 (FIRAS, ρ₀ = 2 m)"; a number that differs between them lists its values,
/// "η ∈ {1, 5, 20} (FIRAS, ρ₀ = 2 m)". Precondition: at least one version.
std::string item_text(const std::vector<ParameterItem>& versions);

}  // namespace apfield
