#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace apfield::detail {

/// Copies `source` over `target` through a temporary file beside it (TARGET.tmp-XXXXXX) renamed
/// into place, so that a reader of `target` sees the old file or the whole new one; creates the
/// target's missing folders. Returns what went wrong, naming the file, when it cannot.
std::optional<std::string> copy_file_atomically(const std::filesystem::path& source,
                                                const std::filesystem::path& target);

/// Writes `content` as the file `target` in the same way.
std::optional<std::string> write_file_atomically(const std::filesystem::path& target,
                                                 std::string_view content);

}  // namespace apfield::detail
