#include "figure_section.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "annotation_section.h"
#include "key_path.h"

#include "apfield/core/number_format.h"
#include "apfield/figure/parameters.h"

namespace apfield::detail {
namespace {

struct ElementName {
  std::string_view name;
  FigureElement element;
};

constexpr std::array<ElementName, 12> kElements{{
    {"field", FigureElement::field},
    {"potential", FigureElement::potential},
    {"contours", FigureElement::contours},
    {"obstacles", FigureElement::obstacles},
    {"goal", FigureElement::goal},
    {"start", FigureElement::start},
    {"end", FigureElement::end},
    {"path", FigureElement::path},
    {"pose", FigureElement::pose},
    {"critical_points", FigureElement::critical_points},
    {"distance", FigureElement::distance},
    {"footprint", FigureElement::footprint},
}};

std::string_view element_name(FigureElement element) {
  return std::find_if(kElements.begin(), kElements.end(),
                      [element](const ElementName& e) { return e.element == element; })
      ->name;
}

std::string element_names() {
  std::string names;
  for (const ElementName& entry : kElements)
    names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

std::vector<ImageFormat> read_formats(const YamlReader& yaml, const YAML::Node& node) {
  const std::string path = "figure.formats";
  if (!node.IsSequence() || node.size() == 0) {
    yaml.fail(node, path, "expected a list of formats from png, svg, pdf, got " + describe(node));
  }
  std::vector<ImageFormat> formats;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string name =
        yaml.choice(node[i], path + "[" + std::to_string(i) + "]", {"png", "svg", "pdf"});
    const ImageFormat format = *image_format_from_string(name);
    if (std::find(formats.begin(), formats.end(), format) != formats.end()) {
      yaml.fail(node[i], path, "'" + name + "' is listed twice");
    }
    formats.push_back(format);
  }
  return formats;
}

std::vector<FigureElement> read_show(const YamlReader& yaml, const YAML::Node& node) {
  const std::string path = "figure.show";
  if (!node.IsSequence()) {
    yaml.fail(node, path, "expected a list of " + element_names() + ", got " + describe(node));
  }
  std::vector<FigureElement> show;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    const std::string name = yaml.text(node[i], item_path);
    const auto entry = std::find_if(kElements.begin(), kElements.end(),
                                    [&name](const ElementName& e) { return e.name == name; });
    if (entry == kElements.end()) {
      yaml.fail(node[i], item_path, "'" + name + "' is not one of " + element_names());
    }
    show.push_back(entry->element);
  }
  return show;
}

struct UnitName {
  std::string_view suffix;
  LengthUnit unit;
};

constexpr std::array<UnitName, 4> kUnits{{
    {"px", LengthUnit::px},
    {"in", LengthUnit::in},
    {"mm", LengthUnit::mm},
    {"pt", LengthUnit::pt},
}};

/// A side of figure.size: a plain number of pixels, or a number with a unit ("3.5in", "89mm").
Length read_length(const YamlReader& yaml, const YAML::Node& node, const std::string& path) {
  const std::string text = node.IsScalar() ? node.Scalar() : std::string();
  for (const UnitName& unit : kUnits) {
    if (text.size() <= unit.suffix.size() || !text.ends_with(unit.suffix)) continue;
    const std::string number = text.substr(0, text.size() - unit.suffix.size());
    char* end = nullptr;
    const double value = std::strtod(number.c_str(), &end);
    if (end == number.c_str() + number.size() && std::isfinite(value) && value > 0) {
      return {value, unit.unit};
    }
  }
  if (node.IsScalar()) {
    try {
      return {node.as<double>(), LengthUnit::px};
    } catch (const YAML::BadConversion&) {
    }
  }
  yaml.fail(node, path,
            "expected a number of pixels or a positive length in in, mm or pt (3.5in, 89mm, "
            "252pt), got " +
                describe(node));
}

void check_pixels(const YamlReader& yaml, const YAML::Node& node, const Length& side) {
  if (side.value < 200 || side.value > 10'000 || side.value != std::floor(side.value)) {
    yaml.fail(
        node, "figure.size",
        "each side in pixels must be a whole number from 200 to 10000, got " + flow_text(node));
  }
}

/// A physical side: from 1 in to 40 in, and at most 10000 px at the figure's dpi.
void check_physical(const YamlReader& yaml, const YAML::Node& node, const Length& side,
                    double dpi) {
  const double length = inches(side, dpi);
  if (length < 1.0 - 1e-9 || length > 40.0 + 1e-9) {
    yaml.fail(node, "figure.size",
              "each side must be from 1 in to 40 in (25.4 to 1016 mm, 72 to 2880 pt), got " +
                  flow_text(node));
  }
  if (length * dpi > 10'000) {
    yaml.fail(node, "figure.size",
              flow_text(node) + " is " + std::to_string(std::lround(length * dpi)) + " px at " +
                  shortest(dpi) + " dpi, more than 10000: lower figure.dpi or the size");
  }
}

void read_size(const YamlReader& yaml, const YAML::Node& node, FigureSpec& spec) {
  if (!node.IsSequence() || node.size() != 2) {
    yaml.fail(
        node, "figure.size",
        "expected [width, height] in pixels or with units ([3.5in, 3in]), got " + describe(node));
  }
  const std::array<Length, 2> size{read_length(yaml, node[0], "figure.size[0]"),
                                   read_length(yaml, node[1], "figure.size[1]")};
  const double dpi = spec.raster_dpi();
  for (std::size_t i = 0; i < size.size(); ++i) {
    if (size[i].unit == LengthUnit::px) {
      check_pixels(yaml, node[i], size[i]);
    } else {
      check_physical(yaml, node[i], size[i], dpi);
    }
  }
  spec.size = size;
}

void read_field(const YamlReader& yaml, const YAML::Node& node, FigureSpec& spec) {
  yaml.expect_keys(node, "figure.field", {"spacing", "color"});
  if (node["spacing"]) spec.field_spacing = yaml.positive(node["spacing"], "figure.field.spacing");
  if (node["color"]) {
    spec.field_coloring =
        yaml.choice(node["color"], "figure.field.color", {"uniform", "magnitude"}) == "magnitude"
            ? FieldColoring::magnitude
            : FieldColoring::uniform;
  }
}

void read_path(const YamlReader& yaml, const YAML::Node& node, FigureSpec& spec) {
  yaml.expect_keys(node, "figure.path", {"color"});
  if (!node["color"]) return;
  const std::string color =
      yaml.choice(node["color"], "figure.path.color", {"uniform", "time", "speed"});
  spec.path_coloring = color == "time"    ? PathColoring::time
                       : color == "speed" ? PathColoring::speed
                                          : PathColoring::uniform;
}

LegendPlacement read_legend(const YamlReader& yaml, const YAML::Node& node) {
  const std::string placement =
      yaml.choice(node, "figure.legend", {"auto", "inside", "outside", "none"});
  if (placement == "inside") return LegendPlacement::inside;
  if (placement == "outside") return LegendPlacement::outside;
  if (placement == "none") return LegendPlacement::none;
  return LegendPlacement::automatic;
}

void read_vary_layout(const YamlReader& yaml, const YAML::Node& vary, FigureSpec& spec) {
  if (vary["layout"]) {
    spec.layout =
        yaml.choice(vary["layout"], "figure.vary.layout", {"overlay", "panels"}) == "panels"
            ? VariationLayout::panels
            : VariationLayout::overlay;
  }
  if (vary["columns"]) {
    spec.columns = static_cast<int>(
        yaml.whole_number(vary["columns"], "figure.vary.columns", 1, 6, "a readable grid"));
  }
}

void read_view(const YamlReader& yaml, const YAML::Node& node, FigureSpec& spec) {
  yaml.expect_keys(node, "figure.view", {"azimuth", "elevation", "projection"});
  if (node["azimuth"]) spec.view.azimuth = yaml.number(node["azimuth"], "figure.view.azimuth");
  if (node["elevation"]) {
    spec.view.elevation = yaml.number(node["elevation"], "figure.view.elevation");
    if (spec.view.elevation < -90 || spec.view.elevation > 90) {
      yaml.fail(node["elevation"], "figure.view.elevation", "must be from -90 to 90 degrees");
    }
  }
  if (node["projection"]) {
    spec.view.perspective = yaml.choice(node["projection"], "figure.view.projection",
                                        {"orthographic", "perspective"}) == "perspective";
  }
}

void read_surface(const YamlReader& yaml, const YAML::Node& node, FigureSpec& spec) {
  yaml.expect_keys(node, "figure.surface", {"resolution", "cap"});
  if (node["resolution"]) {
    spec.view.resolution = static_cast<int>(yaml.whole_number(
        node["resolution"], "figure.surface.resolution", 10, 400, "triangles cost render time"));
  }
  if (node["cap"]) spec.view.cap = yaml.number(node["cap"], "figure.surface.cap");
}

/// Only one colour scale fits beside an axes: refuse figures that would need two.
void check_one_color_scale(const YamlReader& yaml, const YAML::Node& figure,
                           const FigureSpec& spec) {
  int scales = 0;
  scales += spec.shows(FigureElement::potential) ? 1 : 0;
  scales += spec.shows(FigureElement::distance) ? 1 : 0;
  scales += spec.shows(FigureElement::field) && spec.field_coloring == FieldColoring::magnitude;
  scales += spec.shows(FigureElement::path) && spec.path_coloring != PathColoring::uniform;
  if (scales > 1) {
    yaml.fail(figure, "figure",
              "a figure has one colour bar: choose one of the potential heat map, the distance "
              "heat map, field color: magnitude, and path color: time or speed");
  }
}

/// Whether an error message is about the value at `key` or inside it.
bool concerns(const std::string& message, const std::string& key) {
  return message.starts_with(key) && message.size() > key.size() &&
         std::string_view(":.[").find(message[key.size()]) != std::string_view::npos;
}

/// Reads one varied copy of the document. The copy's nodes have no place in the file (YAML::Clone
/// puts them all at line 1, column 1), so a problem is reported at the varied value when it is
/// about the value, and otherwise at `figure.vary.key`, which caused it.
Scenario read_variant(const YamlReader& yaml, const YAML::Node& key_node, const YAML::Node& value,
                      const YAML::Node& copy, const ReadScenario& read) {
  try {
    return read(copy);
  } catch (const ReadFailure& failure) {
    const std::string& key = key_node.Scalar();
    if (concerns(failure.error.message, key)) yaml.fail_at(value.Mark(), failure.error.message);
    yaml.fail(key_node, "figure.vary.key",
              "'" + key + "' leads to an invalid scenario: " + failure.error.message);
  }
}

/// Refuses a field of more arrows than kMaxArrows over this scenario's workspace.
void check_arrow_count(const YamlReader& yaml, const YAML::Node& where, const FigureSpec& figure,
                       const Scenario& scenario) {
  if (!figure.shows(FigureElement::field)) return;
  const Workspace& w = scenario.workspace;
  const double spacing = field_spacing(figure, w, 1);
  const double columns = std::floor((w.x_max - w.x_min) / spacing) + 1;
  const double rows = std::floor((w.y_max - w.y_min) / spacing) + 1;
  if (columns * rows > kMaxArrows) {
    yaml.fail(where, "figure.field.spacing",
              "a spacing of " + std::to_string(spacing) + " m gives " +
                  std::to_string(static_cast<long long>(columns * rows)) +
                  " arrows over this workspace, more than the limit of " +
                  std::to_string(kMaxArrows) + "; use a larger spacing");
  }
}

/// Refuses a footprint of a robot without a size: it would be a band of no width.
void check_footprint(const YamlReader& yaml, const YAML::Node& where, const FigureSpec& figure,
                     const Scenario& scenario) {
  if (!figure.shows(FigureElement::footprint)) return;
  if (scenario.simulation.field.environment.robot_radius > 0) return;
  yaml.fail(where, "figure.show",
            "'footprint' draws the band the robot's disc sweeps, but this robot is a point "
            "(robot.radius is 0): give robot.radius or remove footprint");
}

}  // namespace

FigureSpec read_figure_section(const YamlReader& yaml, const YAML::Node& figure,
                               const Scenario& scenario) {
  yaml.expect_keys(
      figure, "figure",
      {"title", "caption", "kind", "style", "size", "dpi", "formats", "show", "field", "contours",
       "path", "legend", "parameters", "vary", "view", "surface", "axes", "annotations", "inset"});
  FigureSpec spec;
  if (figure["title"]) spec.title = yaml.text(figure["title"], "figure.title");
  if (figure["caption"]) spec.caption = yaml.text(figure["caption"], "figure.caption");
  if (figure["style"]) {
    spec.style = *style_named(
        yaml.choice(figure["style"], "figure.style",
                    {kFigureStyles[0].key, kFigureStyles[1].key, kFigureStyles[2].key}));
  }
  if (figure["dpi"]) {
    spec.dpi = yaml.positive(figure["dpi"], "figure.dpi");
    if (*spec.dpi < 36 || *spec.dpi > 1200) {
      yaml.fail(figure["dpi"], "figure.dpi", "must be from 36 to 1200");
    }
  }
  if (figure["size"]) read_size(yaml, figure["size"], spec);
  if (figure["formats"]) spec.formats = read_formats(yaml, figure["formats"]);
  if (figure["show"]) spec.show = read_show(yaml, figure["show"]);
  if (figure["field"]) read_field(yaml, figure["field"], spec);
  if (figure["contours"]) {
    spec.contour_levels = static_cast<int>(yaml.whole_number(
        figure["contours"], "figure.contours", 1, 50, "more lines than a reader can follow"));
  }
  if (figure["path"]) read_path(yaml, figure["path"], spec);
  if (figure["legend"]) spec.legend = read_legend(yaml, figure["legend"]);
  if (figure["parameters"])
    spec.parameters = yaml.boolean(figure["parameters"], "figure.parameters");
  if (figure["vary"]) read_vary_layout(yaml, figure["vary"], spec);
  if (figure["kind"]) {
    spec.kind = yaml.choice(figure["kind"], "figure.kind", {"map", "surface"}) == "surface"
                    ? FigureKind::surface
                    : FigureKind::map;
  }
  if (figure["view"]) read_view(yaml, figure["view"], spec);
  if (figure["surface"]) read_surface(yaml, figure["surface"], spec);
  if (spec.kind == FigureKind::surface && (figure["vary"] || figure["field"])) {
    yaml.fail(figure, "figure",
              "a surface figure draws one run and no field arrows: remove vary and field");
  }
  for (const char* key : {"annotations", "inset"}) {
    if (spec.kind == FigureKind::surface && figure[key]) {
      yaml.fail(figure[key], std::string("figure.") + key, "is drawn on maps, not on a surface");
    }
  }
  for (const FigureElement element : {FigureElement::distance, FigureElement::footprint}) {
    if (spec.kind == FigureKind::surface && spec.shows(element)) {
      yaml.fail(figure["show"], "figure.show",
                "'" + std::string(element_name(element)) + "' is drawn on maps, not on a surface");
    }
  }
  if (figure["axes"]) spec.axes = yaml.boolean(figure["axes"], "figure.axes");
  if (figure["annotations"]) spec.annotations = read_annotations(yaml, figure["annotations"]);
  if (figure["inset"]) spec.inset = read_inset(yaml, figure["inset"], scenario.workspace);
  check_one_color_scale(yaml, figure, spec);
  check_footprint(yaml, figure["show"] ? figure["show"] : figure, spec, scenario);
  check_arrow_count(yaml, figure["field"] ? figure["field"] : figure, spec, scenario);
  return spec;
}

void check_figure_fits(const YamlReader& yaml, const YAML::Node& where, const FigureSpec& figure,
                       const Scenario& scenario) {
  check_footprint(yaml, where, figure, scenario);
  check_arrow_count(yaml, where, figure, scenario);
}

std::string varied_key(const YamlReader& yaml, const YAML::Node& vary) {
  yaml.expect_keys(vary, "figure.vary", {"key", "values", "labels", "name", "layout", "columns"});
  const YAML::Node key = yaml.required(vary, "figure.vary", "key");
  const std::string path = yaml.text(key, "figure.vary.key");
  const std::vector<PathStep> steps = parse_key_path(path);
  if (steps.empty()) {
    yaml.fail(key, "figure.vary.key",
              "'" + path +
                  "' is not a key path such as potential.repulsive.weight or "
                  "obstacles[0].center");
  }
  if (steps.front().key == "figure") {
    yaml.fail(key, "figure.vary.key", "the figure section itself cannot be varied");
  }
  return path;
}

/// How labels name the varied parameter: `figure.vary.name`, else as figures name the parameter
/// the key sets, else the key's last step.
std::string varied_name(const YamlReader& yaml, const YAML::Node& vary,
                        const std::optional<Parameter>& parameter) {
  const std::string key = vary["key"].Scalar();
  const std::vector<PathStep> steps = parse_key_path(key);
  return vary["name"]         ? yaml.text(vary["name"], "figure.vary.name")
         : parameter          ? parameter_label(*parameter)
         : steps.back().index ? key
                              : steps.back().key;
}

std::optional<VariedNumbers> varied_numbers(const YamlReader& yaml, const YAML::Node& vary,
                                            const Scenario& scenario) {
  VariedNumbers numbers;
  for (const YAML::Node& value : vary["values"]) {
    double number = 0.0;
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, number) ||
        !std::isfinite(number)) {
      return std::nullopt;
    }
    numbers.values.push_back(number);
  }
  const std::optional<Parameter> parameter = parameter_at(scenario, vary["key"].Scalar());
  const std::string unit =
      parameter && !parameter->unit.empty() ? " [" + parameter->unit + "]" : "";
  numbers.label = varied_name(yaml, vary, parameter) + unit;
  return numbers;
}

std::vector<std::pair<std::string, Scenario>> read_variants(const YamlReader& yaml,
                                                            const YAML::Node& root,
                                                            const Scenario& scenario,
                                                            const YAML::Node& vary,
                                                            const ReadScenario& read) {
  const YAML::Node key_node = vary["key"];
  const std::string key = key_node.Scalar();
  const std::vector<PathStep> steps = parse_key_path(key);
  const YAML::Node values = yaml.required(vary, "figure.vary", "values");
  if (!values.IsSequence() || values.size() < 2 || values.size() > kMaxVariations) {
    yaml.fail(values, "figure.vary.values",
              "expected a list of 2 to " + std::to_string(kMaxVariations) + " values, got " +
                  describe(values));
  }
  const YAML::Node labels = vary["labels"];
  if (labels && (!labels.IsSequence() || labels.size() != values.size())) {
    yaml.fail(labels, "figure.vary.labels",
              "expected one label per value (" + std::to_string(values.size()) + "), got " +
                  describe(labels));
  }
  const std::string name = varied_name(yaml, vary, parameter_at(scenario, key));
  std::vector<std::pair<std::string, Scenario>> scenarios;
  for (std::size_t v = 0; v < values.size(); ++v) {
    YAML::Node copy = YAML::Clone(root);
    copy.remove("figure");
    if (const auto error = set_at_path(copy, steps, values[v], key)) {
      yaml.fail(key_node, "figure.vary.key", *error);
    }
    const std::string label =
        labels ? yaml.text(labels[v], "figure.vary.labels") : name + " = " + flow_text(values[v]);
    scenarios.emplace_back(label, read_variant(yaml, key_node, values[v], copy, read));
  }
  return scenarios;
}

}  // namespace apfield::detail
