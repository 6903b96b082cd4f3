#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "apfield/core/scenario.h"

namespace apfield::detail {

/// A key path component: a mapping key, or a list index.
struct PathStep {
  std::string key;
  std::optional<std::size_t> index;
};

/// "obstacles[0].center" as steps; empty when the text is not a key path.
std::vector<PathStep> parse_key_path(const std::string& path);

/// Sets the value at `steps` below `root`. Missing mappings on the way are created (a section the
/// file leaves to its defaults can still be varied); list indices must exist. Returns what is
/// wrong when the path leads nowhere; `key` is the path as the user wrote it.
std::optional<std::string> set_at_path(YAML::Node& root, const std::vector<PathStep>& steps,
                                       const YAML::Node& value, const std::string& key);

/// Reads one scenario from a copy of the document with a varied or swept value set; throws
/// ReadFailure.
using ReadScenario = std::function<Scenario(const YAML::Node& document)>;

/// A node as YAML flow text: "20", "[3, 3]".
std::string flow_text(const YAML::Node& node);

}  // namespace apfield::detail
