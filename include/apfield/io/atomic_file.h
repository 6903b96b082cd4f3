#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apfield/core/error.h"

namespace apfield {

/// A file to be written, whole.
struct FileContent {
  std::filesystem::path path;
  std::string content;
};

/// Writes every file or none: each goes to a temporary file beside its target first, and only when
/// all were written completely are they renamed into place, so a reader never sees a partial file
/// and a failed write (a missing folder, a full disk) creates or changes no target and leaves no
/// temporary file behind. Returns the runtime_failure, naming the file, if any.
std::optional<Error> write_files_atomically(const std::vector<FileContent>& files);

}  // namespace apfield
