#include "yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <vector>

#include "apfield/core/number_format.h"

namespace apfield::detail {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool is_scalar(const YAML::Node& node) { return node.IsDefined() && node.IsScalar(); }

}  // namespace

Error yaml_syntax_error(const std::string& file_name, const YAML::Exception& error) {
  const bool known = !error.mark.is_null();
  return input_error(
      {file_name, known ? error.mark.line + 1 : 0, known ? error.mark.column + 1 : 0},
      "not valid YAML: " + error.msg);
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "'" + node.Scalar() + "'";
}

std::string join(std::initializer_list<std::string_view> words) {
  std::string joined;
  for (std::string_view word : words) {
    if (!joined.empty()) joined += ", ";
    joined += word;
  }
  return joined;
}

std::optional<std::string_view> closest_match(std::string_view word,
                                              std::initializer_list<std::string_view> candidates) {
  std::optional<std::string_view> best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (std::string_view candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

void YamlReader::fail_at(const YAML::Mark& mark, const std::string& message) const {
  const bool known = !mark.is_null();
  throw ReadFailure{
      input_error({file_name_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0}, message)};
}

void YamlReader::fail(const YAML::Node& node, const std::string& path,
                      const std::string& message) const {
  // The document itself has no path: "the file: expected a mapping ..." rather than ": ...".
  fail_at(node.IsDefined() ? node.Mark() : YAML::Mark::null_mark(),
          (path.empty() ? std::string("the file") : path) + ": " + message);
}

void YamlReader::expect_keys(const YAML::Node& node, const std::string& path,
                             std::initializer_list<std::string_view> allowed) const {
  if (!node.IsMap()) {
    fail(node, path, "expected a mapping with keys " + join(allowed) + ", got " + describe(node));
  }
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const YAML::Node& key = entry.first;
    if (!key.IsScalar()) fail(key, path, "a key must be a plain name, got " + describe(key));
    const std::string& name = key.Scalar();
    const std::string key_path = path.empty() ? name : path + "." + name;
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string message = "unknown key";
      if (const auto suggestion = closest_match(name, allowed)) {
        message += "; did you mean '" + std::string(*suggestion) + "'?";
      }
      fail(key, key_path, message + " Allowed here: " + join(allowed));
    }
    if (!seen.insert(name).second) fail(key, key_path, "given twice; give each key once");
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& path,
                                const std::string& key) const {
  const YAML::Node value = map[key];
  if (!value.IsDefined()) {
    fail(map, path.empty() ? document_ : path, "missing required key '" + key + "'");
  }
  return value;
}

double YamlReader::number(const YAML::Node& node, const std::string& path) const {
  double value = 0.0;
  if (!is_scalar(node) || !YAML::convert<double>::decode(node, value)) {
    fail(node, path, "expected a number, got " + describe(node));
  }
  if (!std::isfinite(value)) fail(node, path, "expected a finite number, got " + node.Scalar());
  return value;
}

double YamlReader::non_negative(const YAML::Node& node, const std::string& path) const {
  const double value = number(node, path);
  if (value < 0.0) fail(node, path, "must be >= 0, got " + shortest(value));
  return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& path) const {
  const double value = number(node, path);
  if (value <= 0.0) fail(node, path, "must be > 0, got " + shortest(value));
  return value;
}

long long YamlReader::whole_number(const YAML::Node& node, const std::string& path, long long min,
                                   long long max, std::string_view limit_reason) const {
  long long value = 0;
  if (!is_scalar(node) || !YAML::convert<long long>::decode(node, value)) {
    fail(node, path,
         "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
             ", got " + describe(node));
  }
  if (value < min) {
    fail(node, path, "must be at least " + std::to_string(min) + ", got " + std::to_string(value));
  }
  if (value > max) {
    fail(node, path,
         std::to_string(value) + " is more than the limit of " + std::to_string(max) + " (" +
             std::string(limit_reason) + ")");
  }
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& path) const {
  bool value = false;
  if (!is_scalar(node) || !YAML::convert<bool>::decode(node, value)) {
    fail(node, path, "expected true or false, got " + describe(node));
  }
  return value;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& path) const {
  if (!is_scalar(node)) fail(node, path, "expected text, got " + describe(node));
  return node.Scalar();
}

std::string YamlReader::choice(const YAML::Node& node, const std::string& path,
                               std::initializer_list<std::string_view> choices) const {
  if (!is_scalar(node))
    fail(node, path, "expected one of " + join(choices) + ", got " + describe(node));
  const std::string& value = node.Scalar();
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    std::string message = "'" + value + "' is not one of " + join(choices);
    if (const auto suggestion = closest_match(value, choices)) {
      message += "; did you mean '" + std::string(*suggestion) + "'?";
    }
    fail(node, path, message);
  }
  return value;
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& path,
                                        std::size_t count, std::string_view shape) const {
  const std::string expected =
      "expected a list of " + std::to_string(count) + " numbers " + std::string(shape);
  if (!node.IsDefined() || !node.IsSequence())
    fail(node, path, expected + ", got " + describe(node));
  if (node.size() != count) {
    fail(node, path, expected + ", got " + std::to_string(node.size()) + " items");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) {
    values.push_back(number(node[i], path + "[" + std::to_string(i) + "]"));
  }
  return values;
}

Vec2 YamlReader::point(const YAML::Node& node, const std::string& path) const {
  const std::vector<double> xy = numbers(node, path, 2, "[x, y]");
  return {xy[0], xy[1]};
}

}  // namespace apfield::detail
