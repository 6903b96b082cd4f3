#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "apfield/input_error.h"
#include "apfield/result.h"
#include "apfield/scenario.h"

namespace apfield {

/// The largest scenario file apfield reads, bytes: hand-written scenarios are a few hundred bytes,
/// and the limit keeps a mistaken path (a log, an image) from being parsed at all.
inline constexpr std::size_t kMaxScenarioFileBytes = 1 << 20;

/// The largest number of obstacles one scenario may hold: each costs work at every step.
inline constexpr std::size_t kMaxObstacles = 10'000;

/// Reads and checks a scenario file (YAML, schema in README.md). Every error names the file, line
/// and column, what is wrong and what is allowed.
Result<Scenario, InputError> load_scenario(const std::filesystem::path& path);

/// The same for YAML text already in memory; `file_name` is used in error messages only.
Result<Scenario, InputError> parse_scenario(std::string_view yaml, const std::string& file_name);

}  // namespace apfield
