#include "key_path.h"

#include <algorithm>
#include <regex>

namespace apfield::detail {

std::vector<PathStep> parse_key_path(const std::string& path) {
  static const std::regex step(R"(([A-Za-z_][A-Za-z0-9_]*)((?:\[\d{1,9}\])*))");
  static const std::regex index(R"(\[(\d+)\])");
  std::vector<PathStep> steps;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('.', start), path.size());
    const std::string part = path.substr(start, end - start);
    std::smatch match;
    if (!std::regex_match(part, match, step)) return {};
    steps.push_back({match[1].str(), std::nullopt});
    const std::string indices = match[2].str();
    for (std::sregex_iterator it(indices.begin(), indices.end(), index), last; it != last; ++it) {
      steps.push_back({"", std::stoul((*it)[1].str())});
    }
    start = end + 1;
  }
  return steps;
}

std::optional<std::string> set_at_path(YAML::Node& root, const std::vector<PathStep>& steps,
                                       const YAML::Node& value, const std::string& key) {
  const std::string not_a_value = "'" + key + "' does not name a value in this scenario";
  // A node assigned into another document merges the two documents' node pools for as long as
  // either lives; setting one value into thousands of copies made each copy hold all the others
  // (10,000 sweep runs of a 200-byte file took minutes and gigabytes). A copy of the value joins
  // only this document.
  const YAML::Node own_value = YAML::Clone(value);
  YAML::Node parent;
  parent.reset(root);
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const bool last = s + 1 == steps.size();
    if (steps[s].index) {
      const std::size_t index = *steps[s].index;
      if (!parent.IsSequence()) return not_a_value;
      if (index >= parent.size()) {
        return "'" + key + "' indexes past the end of its list (" + std::to_string(parent.size()) +
               " items)";
      }
      if (last) {
        parent[index] = own_value;
        return std::nullopt;
      }
      YAML::Node child = parent[index];
      parent.reset(child);
      continue;
    }
    if (!parent.IsMap() && !parent.IsNull()) return not_a_value;
    if (last) {
      parent[steps[s].key] = own_value;
      return std::nullopt;
    }
    YAML::Node child = parent[steps[s].key];
    if (!child.IsDefined() || child.IsNull()) child = YAML::Node(YAML::NodeType::Map);
    parent.reset(child);
  }
  return not_a_value;
}

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace apfield::detail
