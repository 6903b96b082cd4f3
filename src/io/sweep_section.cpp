#include "sweep_section.h"

#include <algorithm>
#include <cmath>
#include <regex>

#include "key_path.h"

#include "apfield/core/number_format.h"
#include "apfield/figure/parameters.h"

namespace apfield::detail {
namespace {

/// Where a swept key's values came from, for error messages.
struct Origin {
  const YamlReader& yaml;
  YAML::Node node;    ///< the file's `sweep.set.KEY` value; undefined for a --set
  std::string where;  ///< "sweep.set.KEY" or "--set KEY=VALUES"

  [[noreturn]] void fail(const std::string& message) const {
    if (node.IsDefined()) yaml.fail(node, where, message);
    throw ReadFailure{input_error({where, 0, 0}, message)};
  }
};

/// Splits at `separator` where no bracket is open.
std::vector<std::string> split_top_level(const std::string& text, char separator) {
  std::vector<std::string> parts(1);
  int depth = 0;
  for (char c : text) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == separator && depth == 0) {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  return parts;
}

/// A copy of a scalar or list without the marks of the text it was parsed from: a value typed on
/// the command line has no line in the scenario file, so its errors are reported at its --set.
YAML::Node unmarked(const YAML::Node& node) {
  if (!node.IsSequence()) return YAML::Node(node.Scalar());
  YAML::Node copy(YAML::NodeType::Sequence);
  copy.SetStyle(YAML::EmitterStyle::Flow);
  for (const YAML::Node& item : node) copy.push_back(unmarked(item));
  return copy;
}

YAML::Node load_value(const Origin& origin, const std::string& text) {
  try {
    const YAML::Node value = YAML::Load(text);
    if (value.IsMap() || !value.IsDefined() || value.IsNull()) {
      origin.fail("'" + text + "' is not a value (a number, a word or a list such as [3, 3])");
    }
    for (const YAML::Node& item : value) {
      if (item.IsMap())
        origin.fail("'" + text + "' holds a mapping; a value is a number, a word or a list");
    }
    return unmarked(value);
  } catch (const YAML::Exception&) {
    origin.fail("'" + text + "' is not a value (a number, a word or a list such as [3, 3])");
  }
}

/// The numbers of a range end: one number, or a list of numbers.
std::vector<double> range_end(const Origin& origin, const std::string& text) {
  const YAML::Node node = load_value(origin, text);
  std::vector<double> numbers;
  auto number = [&](const YAML::Node& item) {
    double value = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, value) || !std::isfinite(value)) {
      origin.fail("a range runs between numbers or lists of numbers, got '" + text + "'");
    }
    return value;
  };
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) numbers.push_back(number(item));
  } else {
    numbers.push_back(number(node));
  }
  return numbers;
}

YAML::Node number_node(const std::vector<double>& numbers, bool list) {
  if (!list) return YAML::Node(shortest(numbers.front()));
  YAML::Node node(YAML::NodeType::Sequence);
  node.SetStyle(YAML::EmitterStyle::Flow);
  for (double x : numbers) node.push_back(YAML::Node(shortest(x)));
  return node;
}

/// "FROM:TO:COUNT": COUNT values evenly from FROM to TO, both ends included.
std::vector<YAML::Node> expand_range(const Origin& origin, const std::string& text) {
  const std::vector<std::string> parts = split_top_level(text, ':');
  if (parts.size() != 3) {
    origin.fail("a range is FROM:TO:COUNT, e.g. 0.5:2:4 or [3,3]:[7,7]:9, got '" + text + "'");
  }
  const std::vector<double> from = range_end(origin, parts[0]);
  const std::vector<double> to = range_end(origin, parts[1]);
  const bool list = YAML::Load(parts[0]).IsSequence();
  if (from.size() != to.size() || list != YAML::Load(parts[1]).IsSequence()) {
    origin.fail("the ends of the range '" + text + "' have different shapes");
  }
  long long count = 0;
  const YAML::Node count_node = load_value(origin, parts[2]);
  if (!count_node.IsScalar() || !YAML::convert<long long>::decode(count_node, count) || count < 2 ||
      count > static_cast<long long>(kMaxSweepValues)) {
    origin.fail("the count of the range '" + text + "' must be a whole number from 2 to " +
                std::to_string(kMaxSweepValues));
  }
  std::vector<YAML::Node> values;
  for (long long i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(count - 1);
    std::vector<double> point(from.size());
    for (std::size_t c = 0; c < from.size(); ++c) {
      point[c] = i == count - 1 ? to[c] : tidy(from[c] + (to[c] - from[c]) * t);
    }
    values.push_back(number_node(point, list));
  }
  return values;
}

bool is_range(const std::string& text) { return split_top_level(text, ':').size() > 1; }

/// Values typed on the command line: comma-separated, each a value or a range.
std::vector<YAML::Node> command_line_values(const Origin& origin, const std::string& text) {
  std::vector<YAML::Node> values;
  for (const std::string& item : split_top_level(text, ',')) {
    if (item.empty()) origin.fail("an empty value in '" + text + "'");
    if (is_range(item)) {
      for (const YAML::Node& value : expand_range(origin, item)) values.push_back(value);
    } else {
      values.push_back(load_value(origin, item));
    }
  }
  return values;
}

/// Values written in the file: a list, or a range in a string.
std::vector<YAML::Node> file_values(const Origin& origin) {
  const YAML::Node& node = origin.node;
  if (node.IsScalar() && is_range(node.Scalar())) return expand_range(origin, node.Scalar());
  if (!node.IsSequence() || node.size() == 0) {
    origin.fail("expected a list of values or a range \"FROM:TO:COUNT\", got " + describe(node));
  }
  return {node.begin(), node.end()};
}

/// Fills the axis' label and plot positions from its key and values; a key that sets a parameter
/// of `scenario` is labelled as figures name that parameter.
void describe_axis(SweepAxis& axis, const std::vector<YAML::Node>& values,
                   const Scenario& scenario) {
  std::string unit;
  axis.label = axis.key;
  if (const std::optional<Parameter> parameter = parameter_at(scenario, axis.key)) {
    axis.label = parameter_label(*parameter);
    if (!parameter->unit.empty()) unit = " [" + parameter->unit + "]";
  }
  static const std::regex obstacle(R"(obstacles\[(\d+)\]\.(radius|center))");
  std::smatch match;
  if (std::regex_match(axis.key, match, obstacle)) {
    const std::string which = match[1].str() == "0" ? "" : " of obstacles[" + match[1].str() + "]";
    axis.label = (match[2].str() == "radius" ? "R" : "centre") + which;
  }
  static const std::regex metres(R"(.*(radius|center|position|goal)$)");
  if (unit.empty() && std::regex_match(axis.key, metres)) unit = " [m]";

  std::vector<std::vector<double>> numbers;
  for (const YAML::Node& value : values) {
    std::vector<double> point;
    auto add = [&point](const YAML::Node& item) {
      double x = 0.0;
      if (item.IsScalar() && YAML::convert<double>::decode(item, x) && std::isfinite(x)) {
        point.push_back(x);
        return true;
      }
      return false;
    };
    bool numeric = value.IsSequence() ? value.size() > 0 : add(value);
    if (value.IsSequence()) {
      for (const YAML::Node& item : value) numeric = add(item) && numeric;
    }
    if (!numeric) point.clear();
    numbers.push_back(point);
  }
  const bool all_scalars =
      std::all_of(numbers.begin(), numbers.end(), [](const auto& p) { return p.size() == 1; }) &&
      !values.front().IsSequence();
  const bool all_points = std::all_of(numbers.begin(), numbers.end(), [&](const auto& p) {
    return !p.empty() && p.size() == numbers.front().size();
  });
  for (std::size_t v = 0; v < values.size(); ++v) {
    if (all_scalars) {
      axis.positions.push_back(numbers[v].front());
    } else if (all_points) {
      double squared = 0.0;
      for (std::size_t c = 0; c < numbers[v].size(); ++c) {
        squared += (numbers[v][c] - numbers.front()[c]) * (numbers[v][c] - numbers.front()[c]);
      }
      axis.positions.push_back(std::sqrt(squared));
    } else {
      axis.positions.push_back(static_cast<double>(v + 1));
    }
  }
  if (all_scalars) {
    axis.position_label = axis.label + unit;
  } else if (all_points) {
    axis.position_label = axis.label + ": distance from " + axis.values.front() + unit;
  } else {
    axis.position_label = axis.label + " (value number)";
  }
}

SweepAxis make_axis(const Origin& origin, const std::string& key,
                    const std::vector<YAML::Node>& values, const Scenario& scenario) {
  if (parse_key_path(key).empty()) {
    origin.fail("'" + key +
                "' is not a key path such as potential.repulsive.weight or obstacles[0].center");
  }
  if (key.starts_with("figure") || key.starts_with("sweep") || key.starts_with("basin")) {
    origin.fail("'" + key + "' is not part of the scenario; only its values can be swept");
  }
  if (values.size() > kMaxSweepValues) {
    origin.fail(std::to_string(values.size()) + " values is more than the limit of " +
                std::to_string(kMaxSweepValues) + " for one key");
  }
  SweepAxis axis{.key = key};
  for (const YAML::Node& value : values) axis.values.push_back(flow_text(value));
  describe_axis(axis, values, scenario);
  return axis;
}

Metric read_metric(const Origin& origin, const std::string& name) {
  if (const auto metric = metric_from_string(name)) return *metric;
  std::string names;
  for (Metric metric : all_metrics()) {
    names += (names.empty() ? "" : ", ") + std::string(to_string(metric));
  }
  origin.fail("'" + name + "' is not a metric; the metrics are " + names);
}

/// What a list of obstacles costs a run to hold: a disc counts 1, a polygon its vertices.
std::size_t obstacle_weight(const YAML::Node& obstacles) {
  std::size_t weight = 0;
  for (const YAML::Node& entry : obstacles) {
    const YAML::Node polygon = entry.IsMap() ? entry["polygon"] : YAML::Node();
    weight += polygon.IsDefined() && polygon.IsSequence() ? polygon.size() : 1;
  }
  return weight;
}

/// The most obstacles one run can hold, polygons counted by their vertices: the file's, or the
/// heaviest list a swept `obstacles` sets, and a swept polygon's vertices beside them.
std::size_t most_obstacles(const YAML::Node& root, const std::vector<SweepAxis>& axes,
                           const std::vector<std::vector<YAML::Node>>& values) {
  std::size_t most = obstacle_weight(root["obstacles"]);
  std::size_t swept_polygons = 0;
  static const std::regex polygon(R"(obstacles\[\d+\]\.polygon)");
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const bool polygon_axis = std::regex_match(axes[a].key, polygon);
    if (axes[a].key != "obstacles" && !polygon_axis) continue;
    std::size_t heaviest = 0;
    for (const YAML::Node& value : values[a]) {
      heaviest = std::max(heaviest, polygon_axis ? value.size() : obstacle_weight(value));
    }
    if (polygon_axis) {
      swept_polygons += heaviest;
    } else {
      most = std::max(most, heaviest);
    }
  }
  return most + swept_polygons;
}

}  // namespace

SweepPlan read_sweep(const YamlReader& yaml, const YAML::Node& root, const Scenario& scenario,
                     const SweepRequest& request, const ReadScenario& read) {
  const YAML::Node section = root["sweep"];
  if (section) yaml.expect_keys(section, "sweep", {"set", "metric"});
  SweepPlan plan;
  std::vector<Origin> origins;
  std::vector<std::vector<YAML::Node>> values;
  if (!request.sets.empty()) {
    for (const std::string& set : request.sets) {
      const Origin origin{yaml, YAML::Node(YAML::NodeType::Undefined), "--set " + set};
      const std::size_t equals = set.find('=');
      if (equals == std::string::npos) origin.fail("expected PATH=VALUES");
      const std::string key = set.substr(0, equals);
      values.push_back(command_line_values(origin, set.substr(equals + 1)));
      plan.axes.push_back(make_axis(origin, key, values.back(), scenario));
      origins.push_back(origin);
    }
  } else {
    const YAML::Node set = yaml.required(section, "sweep", "set");
    if (!set.IsMap() || set.size() == 0) {
      yaml.fail(set, "sweep.set",
                "expected a mapping of key paths to values, got " + describe(set));
    }
    for (const auto& entry : set) {
      const std::string key = entry.first.Scalar();
      const Origin origin{yaml, entry.second, "sweep.set." + key};
      values.push_back(file_values(origin));
      plan.axes.push_back(make_axis(origin, key, values.back(), scenario));
      origins.push_back(origin);
    }
  }
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (plan.axes[a].key == plan.axes[b].key) origins[a].fail("the key is swept twice");
    }
  }
  if (request.metric) {
    plan.metric =
        read_metric({yaml, YAML::Node(YAML::NodeType::Undefined), "--metric"}, *request.metric);
  } else if (section && section["metric"]) {
    plan.metric = read_metric({yaml, section["metric"], "sweep.metric"},
                              yaml.text(section["metric"], "sweep.metric"));
  }

  double total = 1.0;
  for (const auto& axis_values : values) total *= static_cast<double>(axis_values.size());
  if (total > static_cast<double>(kMaxSweepRuns)) {
    origins.back().fail("the sweep has " + std::to_string(static_cast<long long>(total)) +
                        " runs, more than the limit of " + std::to_string(kMaxSweepRuns) +
                        " (each is a full simulation)");
  }
  const auto runs = static_cast<std::size_t>(total);
  if (runs * most_obstacles(root, plan.axes, values) > kMaxSweepObstacles) {
    origins.back().fail("the sweep's " + std::to_string(runs) + " runs would hold more than " +
                        std::to_string(kMaxSweepObstacles) +
                        " obstacles in all (a polygon counting its vertices), the limit (each run "
                        "keeps its own copy of them)");
  }
  std::vector<std::vector<PathStep>> steps;
  for (const SweepAxis& axis : plan.axes) steps.push_back(parse_key_path(axis.key));
  YAML::Node base = YAML::Clone(root);
  base.remove("figure");
  base.remove("sweep");
  base.remove("basin");
  for (std::size_t r = 0; r < runs; ++r) {
    SweepRun run;
    YAML::Node document = YAML::Clone(base);
    std::size_t rest = r;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      const std::size_t v = rest % values[a].size();
      rest /= values[a].size();
      run.value_index.push_back(v);
      if (const auto error = set_at_path(document, steps[a], values[a][v], plan.axes[a].key)) {
        origins[a].fail(*error);
      }
      run.label +=
          (run.label.empty() ? "" : ", ") + plan.axes[a].label + " = " + plan.axes[a].values[v];
    }
    try {
      run.scenario = read(document);
    } catch (const ReadFailure& failure) {
      // The file without the sweep is valid, so the swept values caused this: it is reported at
      // the key that set them, whatever node the problem showed at.
      std::size_t a = 0;
      while (a + 1 < plan.axes.size() && failure.error.message.find(plan.axes[a].key) != 0) ++a;
      origins[a].fail(run.label + " leads to an invalid scenario: " + failure.error.message);
    }
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

}  // namespace apfield::detail
