#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "apfield/core/error.h"
#include "apfield/core/vec2.h"

namespace apfield::detail {

/// Thrown inside the reader only; parse_scenario turns it into a returned Error.
struct ReadFailure {
  Error error;  ///< a bad_input error with its location
};

/// Typed, checked access to a YAML document: every failure names the file, the node's line and
/// column, the key's path in the document ("robot.start.position") and what is allowed.
class YamlReader {
 public:
  /// `document` names the file's top level in messages about it ("scenario", "map file").
  explicit YamlReader(std::string file_name, std::string document = "scenario")
      : file_name_(std::move(file_name)), document_(std::move(document)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const;
  [[noreturn]] void fail_at(const YAML::Mark& mark, const std::string& message) const;

  /// Checks that `node` is a mapping whose keys are all in `allowed`, each once.
  void expect_keys(const YAML::Node& node, const std::string& path,
                   std::initializer_list<std::string_view> allowed) const;
  /// The value under `key`; fails when it is missing.
  YAML::Node required(const YAML::Node& map, const std::string& path, const std::string& key) const;

  double number(const YAML::Node& node, const std::string& path) const;
  double non_negative(const YAML::Node& node, const std::string& path) const;
  double positive(const YAML::Node& node, const std::string& path) const;
  long long whole_number(const YAML::Node& node, const std::string& path, long long min,
                         long long max, std::string_view limit_reason) const;
  bool boolean(const YAML::Node& node, const std::string& path) const;
  std::string text(const YAML::Node& node, const std::string& path) const;
  /// One of `choices`, as written.
  std::string choice(const YAML::Node& node, const std::string& path,
                     std::initializer_list<std::string_view> choices) const;
  /// A list of exactly `count` numbers, described to the user as `shape` ("[x, y]").
  std::vector<double> numbers(const YAML::Node& node, const std::string& path, std::size_t count,
                              std::string_view shape) const;
  Vec2 point(const YAML::Node& node, const std::string& path) const;

 private:
  std::string file_name_;
  std::string document_;
};

/// yaml-cpp's syntax error in `file_name` as a bad_input Error at its line and column.
Error yaml_syntax_error(const std::string& file_name, const YAML::Exception& error);

/// What kind of YAML node this is, as a user would call it ("a mapping", "a list", "'abc'").
std::string describe(const YAML::Node& node);

/// Of `candidates`, the one closest to `word` by edit distance, if it is close enough to be a typo.
std::optional<std::string_view> closest_match(std::string_view word,
                                              std::initializer_list<std::string_view> candidates);

/// "a, b, c".
std::string join(std::initializer_list<std::string_view> words);

}  // namespace apfield::detail
