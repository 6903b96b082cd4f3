#pragma once

#include <vector>

#include "yaml_reader.h"
#include <yaml-cpp/yaml.h>

#include "apfield/core/scenario.h"
#include "apfield/figure/figure.h"

namespace apfield::detail {

/// Reads `figure.annotations`: a list of labelled arrows, points, dimension lines and texts.
std::vector<Annotation> read_annotations(const YamlReader& yaml, const YAML::Node& node);

/// Reads `figure.inset`: a region of the workspace and the corner its magnified view goes in.
Inset read_inset(const YamlReader& yaml, const YAML::Node& node, const Workspace& workspace);

}  // namespace apfield::detail
