#include "apfield/compare/baseline_update.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "file_copy.h"
#include "png_rows.h"

namespace apfield {
namespace {

namespace fs = std::filesystem;

/// What keeps `path` from being a baseline: it cannot be opened as a PNG or a row cannot be read.
std::optional<std::string> unreadable_png(const fs::path& path) {
  auto reader = detail::PngRowReader::open(path);
  if (!reader) return path.string() + ": " + reader.error();
  std::vector<unsigned char> row(std::size_t{4} * reader.value()->width());
  for (std::uint32_t y = 0; y < reader.value()->height(); ++y) {
    if (auto error = reader.value()->read_row(row.data())) return path.string() + ": " + *error;
  }
  return std::nullopt;
}

}  // namespace

Result<std::vector<BaselineUpdate>, Error> update_baselines(const FolderComparison& folders) {
  std::vector<BaselineUpdate> updates;
  for (const ImageResult& image : folders.images) {
    if (image.verdict == ImageVerdict::pass) continue;
    if (image.verdict == ImageVerdict::missing) {
      updates.push_back({image.relative, BaselineChange::kept, {}});
      continue;
    }
    const fs::path result = folders.results / image.relative;
    if (auto unreadable = unreadable_png(result)) {
      updates.push_back({image.relative, BaselineChange::refused, *unreadable});
      continue;
    }
    if (auto error = detail::copy_file_atomically(result, folders.baseline / image.relative)) {
      return Error{ErrorKind::runtime_failure, *error};
    }
    const bool added = image.verdict == ImageVerdict::new_image;
    updates.push_back(
        {image.relative, added ? BaselineChange::added : BaselineChange::updated, {}});
  }
  return updates;
}

std::string update_line(const BaselineUpdate& update) {
  const std::string name = update.relative.generic_string();
  switch (update.change) {
    case BaselineChange::updated:
      return "updated " + name;
    case BaselineChange::added:
      return "added " + name;
    case BaselineChange::refused:
      return "refused " + name + ": " + update.reason;
    case BaselineChange::kept:
      return "kept " + name + ": only in the baseline, not deleted";
  }
  return name;  // not reached: the switch names every change
}

bool passes_after_update(const std::vector<BaselineUpdate>& updates) {
  return std::none_of(updates.begin(), updates.end(), [](const BaselineUpdate& update) {
    return update.change == BaselineChange::refused || update.change == BaselineChange::kept;
  });
}

}  // namespace apfield
