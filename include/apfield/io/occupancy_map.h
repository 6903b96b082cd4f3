#pragma once

#include <cstdint>
#include <filesystem>

#include "apfield/core/error.h"
#include "apfield/core/occupancy_grid.h"
#include "apfield/core/result.h"

namespace apfield {

/// The most cells a map image may have (a 4,000 x 4,000 map, 200 m a side at 5 cm): a header
/// claiming more is refused before anything is allocated.
inline constexpr std::uint64_t kMaxMapCells = 16'000'000;

/// Reads a map in ROS map_server's format: the YAML file `yaml_file` (keys `image`, `resolution`,
/// `origin`, `negate`, `occupied_thresh`, `free_thresh`, optional `mode`: trinary, scale or raw)
/// and the PGM or PNG image it names, relative to the YAML file. The grid's row 0 is the image's
/// bottom row. Fails with a bad_input Error naming the file (and line and column for a key of the
/// YAML file) and what is wrong; docs/scenarios.md, "Occupancy maps (reader)".
Result<OccupancyGrid, Error> load_occupancy_map(const std::filesystem::path& yaml_file);

}  // namespace apfield
