#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace apfield::testing {

/// Writes a `side` x `side` grey PNG with its first `marked` pixels red, creating its folders.
void write_test_png(const std::filesystem::path& path, std::uint32_t side = 8,
                    std::uint32_t marked = 0);

/// Writes `content` as the file `path` (a corrupt image, say), creating its folders.
void write_text_file(const std::filesystem::path& path, const std::string& content);

}  // namespace apfield::testing
