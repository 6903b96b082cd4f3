#include "map_section.h"

#include <algorithm>

#include "apfield/io/occupancy_map.h"

namespace apfield::detail {

Result<std::shared_ptr<const ObstacleMap>, Error> MapCache::get(const std::string& file,
                                                                UnknownCells unknown) {
  const std::filesystem::path written(file);
  const std::filesystem::path path = written.is_relative() ? folder_ / written : written;
  const auto same = [&](const Entry& entry) {
    return entry.file == path && entry.unknown == unknown;
  };
  if (const auto found = std::find_if(entries_.begin(), entries_.end(), same);
      found != entries_.end()) {
    return found->map;
  }
  auto grid = load_occupancy_map(path);
  if (!grid) return grid.error();
  entries_.push_back({path, unknown, make_obstacle_map(std::move(grid).value(), unknown)});
  return entries_.back().map;
}

std::vector<std::shared_ptr<const ObstacleMap>> MapCache::maps() const {
  std::vector<std::shared_ptr<const ObstacleMap>> maps;
  for (const Entry& entry : entries_) maps.push_back(entry.map);
  return maps;
}

std::shared_ptr<const ObstacleMap> read_map_section(const YamlReader& yaml, const YAML::Node& node,
                                                    MapCache& cache) {
  yaml.expect_keys(node, "map", {"file", "unknown"});
  const YAML::Node file = yaml.required(node, "map", "file");
  const std::string path = yaml.text(file, "map.file");
  if (path.empty()) yaml.fail(file, "map.file", "must name a map_server YAML file");
  UnknownCells unknown = UnknownCells::occupied;
  if (node["unknown"]) {
    unknown = yaml.choice(node["unknown"], "map.unknown", {"occupied", "free"}) == "free"
                  ? UnknownCells::free
                  : UnknownCells::occupied;
  }
  auto map = cache.get(path, unknown);
  if (!map) yaml.fail(file, "map.file", "cannot use the map: " + to_string(map.error()));
  return std::move(map).value();
}

}  // namespace apfield::detail
