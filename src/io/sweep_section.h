#pragma once

#include <optional>
#include <string>
#include <vector>

#include "key_path.h"
#include "yaml_reader.h"
#include <yaml-cpp/yaml.h>

#include "apfield/io/scenario_file.h"

namespace apfield::detail {

/// The sweep of `root`, which reads as `scenario`: its axes from `sweep.set` (or the request's
/// sets), each labelled as figures name the parameter it sets in `scenario`, and one run per point
/// of their grid, each read with `read`. A value that leads to an invalid scenario is reported at
/// the key that set it.
SweepPlan read_sweep(const YamlReader& yaml, const YAML::Node& root, const Scenario& scenario,
                     const SweepRequest& request, const ReadScenario& read);

}  // namespace apfield::detail
