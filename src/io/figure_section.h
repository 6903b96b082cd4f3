#pragma once

#include <string>
#include <utility>
#include <vector>

#include "key_path.h"
#include "yaml_reader.h"
#include <yaml-cpp/yaml.h>

#include "apfield/core/scenario.h"
#include "apfield/figure/figure_builder.h"

namespace apfield::detail {

/// The most field arrows one figure may draw: beyond this a quiver is a grey smear, and SVG and
/// PDF files grow past what a viewer opens comfortably.
inline constexpr int kMaxArrows = 40'000;

/// The most runs one `figure.vary` may ask for.
inline constexpr std::size_t kMaxVariations = 24;

/// Reads the `figure:` section, checked against the scenario it draws.
FigureSpec read_figure_section(const YamlReader& yaml, const YAML::Node& figure,
                               const Scenario& scenario);

/// Fails when the figure cannot be drawn for this (varied) scenario, e.g. too many arrows.
void check_figure_fits(const YamlReader& yaml, const YAML::Node& where, const FigureSpec& figure,
                       const Scenario& scenario);

/// The key path that `figure.vary` changes, checked for form ("obstacles[0].center").
std::string varied_key(const YamlReader& yaml, const YAML::Node& vary);

/// The values of `figure.vary` when every one is a number, with what a colour bar calls them;
/// nothing when any is not (a point, a list, a word).
std::optional<VariedNumbers> varied_numbers(const YamlReader& yaml, const YAML::Node& vary,
                                            const Scenario& scenario);

/// One scenario per value of `figure.vary`, each read with `read` from a copy of `root` (which
/// reads as `scenario`) with the key set to the value, and labelled for the legend or panel title:
/// by `labels`, or NAME = VALUE, NAME being `name` or else how figures name the parameter the key
/// sets in `scenario`. Each copy is dropped once read, so that only one is in memory however large
/// the file.
std::vector<std::pair<std::string, Scenario>> read_variants(const YamlReader& yaml,
                                                            const YAML::Node& root,
                                                            const Scenario& scenario,
                                                            const YAML::Node& vary,
                                                            const ReadScenario& read);

}  // namespace apfield::detail
