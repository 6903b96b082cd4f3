#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "yaml_reader.h"
#include <yaml-cpp/yaml.h>

#include "apfield/core/error.h"
#include "apfield/core/obstacle_map.h"
#include "apfield/core/result.h"

namespace apfield::detail {

/// The maps a scenario document reads, each loaded and transformed once: a sweep or `figure.vary`
/// reads the document once per run, and all its runs share one map.
class MapCache {
 public:
  /// Relative map paths lead from `folder`: the scenario file's, or empty for the current one.
  explicit MapCache(std::filesystem::path folder) : folder_(std::move(folder)) {}

  /// The map of the map_server YAML file `file` with its unknown cells taken as `unknown`, read on
  /// first use; `file` relative to the folder. Fails as load_occupancy_map() does.
  Result<std::shared_ptr<const ObstacleMap>, Error> get(const std::string& file,
                                                        UnknownCells unknown);

  /// Every map read, in the order first read.
  std::vector<std::shared_ptr<const ObstacleMap>> maps() const;

 private:
  struct Entry {
    std::filesystem::path file;
    UnknownCells unknown = UnknownCells::occupied;
    std::shared_ptr<const ObstacleMap> map;
  };
  std::filesystem::path folder_;
  std::vector<Entry> entries_;
};

/// The scenario's `map: {file: PATH, unknown: occupied | free}` section, its map taken from
/// `cache`. A map that cannot be read fails at `map.file`, quoting the map reader's error (which
/// names the map's file).
std::shared_ptr<const ObstacleMap> read_map_section(const YamlReader& yaml, const YAML::Node& node,
                                                    MapCache& cache);

}  // namespace apfield::detail
