#include "annotation_section.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>

#include "apfield/figure/annotation_layout.h"
#include "apfield/figure/marks.h"

namespace apfield::detail {
namespace {

/// What an entry of `figure.annotations` draws: the key that names it, with the other keys it
/// takes.
enum class Kind { arrow, point, dimension, text };

constexpr std::array<std::pair<std::string_view, Kind>, 4> kKinds{{
    {"arrow", Kind::arrow},
    {"point", Kind::point},
    {"dimension", Kind::dimension},
    {"text", Kind::text},
}};

constexpr std::array<std::pair<std::string_view, LabelSide>, 9> kSides{{
    {"center", LabelSide::center},
    {"above", LabelSide::above},
    {"below", LabelSide::below},
    {"left", LabelSide::left},
    {"right", LabelSide::right},
    {"above_left", LabelSide::above_left},
    {"above_right", LabelSide::above_right},
    {"below_left", LabelSide::below_left},
    {"below_right", LabelSide::below_right},
}};

constexpr std::array<std::pair<std::string_view, Mark>, 7> kMarks{{
    {"start", Mark::start},
    {"goal", Mark::goal},
    {"end", Mark::end},
    {"robot", Mark::robot},
    {"local_minimum", Mark::local_minimum},
    {"saddle", Mark::saddle},
    {"local_maximum", Mark::local_maximum},
}};

/// The size of a point drawn as one of the figure's marks, pt: that of the start marker.
constexpr double kMarkSize = 9.0;

Kind read_kind(const YamlReader& yaml, const YAML::Node& entry, const std::string& path) {
  if (!entry.IsMap()) {
    yaml.fail(
        entry, path,
        "expected a mapping with one of arrow, point, dimension or text, got " + describe(entry));
  }
  std::optional<Kind> kind;
  for (const auto& [name, candidate] : kKinds) {
    if (!entry[std::string(name)]) continue;
    if (kind) {
      yaml.fail(entry, path, "give one of arrow, point, dimension or text per entry, not two");
    }
    kind = candidate;
  }
  if (!kind) yaml.fail(entry, path, "give one of arrow, point, dimension or text");
  return *kind;
}

void expect_entry_keys(const YamlReader& yaml, const YAML::Node& entry, const std::string& path,
                       Kind kind) {
  switch (kind) {
    case Kind::arrow:
      yaml.expect_keys(entry, path, {"arrow", "label", "label_at", "side", "color"});
      return;
    case Kind::point:
      yaml.expect_keys(entry, path, {"point", "label", "side", "mark", "color"});
      return;
    case Kind::dimension:
      yaml.expect_keys(entry, path, {"dimension", "label", "label_at", "side", "color"});
      return;
    case Kind::text:
      yaml.expect_keys(entry, path, {"text", "at", "side", "color"});
      return;
  }
}

/// The value `node` names in `table`: one table gives both the names a file may use and what
/// they stand for.
template <class Value, std::size_t N>
Value named(const YamlReader& yaml, const YAML::Node& node, const std::string& path,
            const std::array<std::pair<std::string_view, Value>, N>& table) {
  const std::string name = yaml.text(node, path);
  const auto row = std::find_if(table.begin(), table.end(),
                                [&name](const auto& entry) { return entry.first == name; });
  if (row != table.end()) return row->second;
  std::string names;
  for (const auto& entry : table) names += (names.empty() ? "" : ", ") + std::string(entry.first);
  yaml.fail(node, path, "'" + name + "' is not one of " + names);
}

RichText read_label(const YamlReader& yaml, const YAML::Node& node, const std::string& path) {
  const std::string markup = yaml.text(node, path);
  auto text = parse_rich_text(markup);
  if (!text) {
    yaml.fail(node, path,
              "'" + markup + "' at character " + std::to_string(text.error().offset + 1) + ": " +
                  text.error().message);
  }
  return std::move(text).value();
}

Color read_color(const YamlReader& yaml, const YAML::Node& node, const std::string& path) {
  const std::string hex = yaml.text(node, path);
  const bool well_formed =
      hex.size() == 7 && hex[0] == '#' &&
      std::all_of(hex.begin() + 1, hex.end(), [](char c) { return std::isxdigit(c) != 0; });
  if (!well_formed) {
    yaml.fail(node, path, "expected a colour as \"#rrggbb\" (quoted), got " + describe(node));
  }
  auto channel = [&hex](std::size_t at) {
    return std::stoi(hex.substr(at, 2), nullptr, 16) / 255.0;
  };
  return {channel(1), channel(3), channel(5)};
}

/// The two ends of an arrow or a dimension line, which must differ.
std::pair<Vec2, Vec2> read_ends(const YamlReader& yaml, const YAML::Node& node,
                                const std::string& path,
                                std::initializer_list<std::string_view> keys) {
  yaml.expect_keys(node, path, keys);
  const Vec2 from = yaml.point(yaml.required(node, path, "from"), path + ".from");
  const Vec2 to = yaml.point(yaml.required(node, path, "to"), path + ".to");
  if (from == to) yaml.fail(node, path, "from and to are the same point: nothing to draw");
  return {from, to};
}

/// Where on an arrow or dimension line its label goes: tail, middle, head, or a point.
Vec2 read_label_at(const YamlReader& yaml, const YAML::Node& node, const std::string& path,
                   const Vec2& from, const Vec2& to) {
  if (node.IsSequence()) return yaml.point(node, path);
  const std::string place = yaml.choice(node, path, {"tail", "middle", "head"});
  return place == "tail" ? from : place == "head" ? to : Vec2((from + to) / 2);
}

Annotation read_entry(const YamlReader& yaml, const YAML::Node& entry, const std::string& path) {
  const Kind kind = read_kind(yaml, entry, path);
  expect_entry_keys(yaml, entry, path, kind);
  Annotation annotation;
  if (entry["label"]) annotation.label = read_label(yaml, entry["label"], path + ".label");
  if (entry["color"]) annotation.color = read_color(yaml, entry["color"], path + ".color");
  if (entry["side"]) {
    annotation.side = named(yaml, entry["side"], path + ".side", kSides);
  }
  switch (kind) {
    case Kind::arrow: {
      const auto [from, to] = read_ends(yaml, entry["arrow"], path + ".arrow", {"from", "to"});
      annotation.shape = AnnotationArrow{from, to};
      if (entry["label_at"])
        annotation.label_at = read_label_at(yaml, entry["label_at"], path + ".label_at", from, to);
      break;
    }
    case Kind::point: {
      AnnotationPoint point{.at = yaml.point(entry["point"], path + ".point")};
      if (entry["mark"]) {
        const MarkStyle& style = mark_style(named(yaml, entry["mark"], path + ".mark", kMarks));
        point.shape = style.shape;
        point.size = kMarkSize;
        point.fill = style.fill;
        point.edge = {style.edge, 0.8};
      }
      annotation.shape = point;
      break;
    }
    case Kind::dimension: {
      const YAML::Node node = entry["dimension"];
      const auto [from, to] = read_ends(yaml, node, path + ".dimension", {"from", "to", "offset"});
      const double offset =
          node["offset"] ? yaml.number(node["offset"], path + ".dimension.offset") : 0.0;
      annotation.shape = AnnotationDimension{from, to, offset};
      if (entry["label_at"]) {
        const Vec2 along = (to - from).normalized();
        const Vec2 shift = Vec2(-along.y(), along.x()) * offset;
        annotation.label_at =
            read_label_at(yaml, entry["label_at"], path + ".label_at", from + shift, to + shift);
      }
      break;
    }
    case Kind::text:
      annotation.label = read_label(yaml, entry["text"], path + ".text");
      if (annotation.label.empty()) yaml.fail(entry["text"], path + ".text", "the text is empty");
      annotation.shape = AnnotationText{yaml.point(yaml.required(entry, path, "at"), path + ".at")};
      break;
  }
  return annotation;
}

}  // namespace

std::vector<Annotation> read_annotations(const YamlReader& yaml, const YAML::Node& node) {
  const std::string path = "figure.annotations";
  if (!node.IsSequence()) {
    yaml.fail(
        node, path,
        "expected a list of arrows, points, dimension lines and texts, got " + describe(node));
  }
  std::vector<Annotation> annotations;
  for (std::size_t i = 0; i < node.size(); ++i) {
    annotations.push_back(read_entry(yaml, node[i], path + "[" + std::to_string(i) + "]"));
  }
  return annotations;
}

Inset read_inset(const YamlReader& yaml, const YAML::Node& node, const Workspace& workspace) {
  const std::string path = "figure.inset";
  yaml.expect_keys(node, path, {"region", "corner"});
  const YAML::Node region_node = yaml.required(node, path, "region");
  const std::vector<double> region =
      yaml.numbers(region_node, path + ".region", 4, "[x_min, x_max, y_min, y_max]");
  if (!(region[0] < region[1]) || !(region[2] < region[3])) {
    yaml.fail(region_node, path + ".region", "needs x_min < x_max and y_min < y_max");
  }
  if (region[0] < workspace.x_min || region[1] > workspace.x_max || region[2] < workspace.y_min ||
      region[3] > workspace.y_max) {
    yaml.fail(region_node, path + ".region", "must lie within the workspace");
  }
  // The box takes 40 % of the frame's shorter side: a region up to a quarter of the workspace
  // is magnified at least 1.6 times.
  if (region[1] - region[0] > 0.25 * (workspace.x_max - workspace.x_min) ||
      region[3] - region[2] > 0.25 * (workspace.y_max - workspace.y_min)) {
    yaml.fail(region_node, path + ".region",
              "an inset magnifies: the region may be at most a quarter of the workspace's width "
              "and height");
  }
  Inset inset{region[0], region[1], region[2], region[3]};
  if (node["corner"]) {
    const std::string corner =
        yaml.choice(node["corner"], path + ".corner",
                    {"upper_left", "upper_right", "lower_left", "lower_right"});
    inset.corner = corner == "upper_left"    ? Corner::upper_left
                   : corner == "lower_left"  ? Corner::lower_left
                   : corner == "lower_right" ? Corner::lower_right
                                             : Corner::upper_right;
  }
  return inset;
}

}  // namespace apfield::detail
