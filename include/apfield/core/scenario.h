#pragma once

#include <string>

#include "apfield/core/simulation.h"
#include "apfield/core/workspace.h"

namespace apfield {

/// One navigation problem, as a scenario file describes it.
struct Scenario {
  std::string title;  ///< may be empty
  Workspace workspace;
  SimulationInput simulation;
};

}  // namespace apfield
