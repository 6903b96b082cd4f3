#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "apfield/compare/folder_compare.h"
#include "apfield/core/error.h"
#include "apfield/core/result.h"

namespace apfield {

/// What `--update` did with one failing image.
enum class BaselineChange {
  updated,  ///< the result was copied over its baseline
  added,    ///< a new result was copied in as its baseline
  refused,  ///< the result is no readable PNG: the baseline is left as it was
  kept,     ///< the result is missing: the baseline is left, never deleted
};

/// One failing image and what the update did with it.
struct BaselineUpdate {
  std::filesystem::path relative;  ///< its path under both folders
  BaselineChange change = BaselineChange::updated;
  std::string reason;  ///< why a result was refused; empty otherwise
};

/// Makes the results the new baselines: copies every result that differs from its baseline (or
/// whose baseline is unreadable) over it and every new result into the baseline folder (creating
/// its subfolders), each through a temporary file renamed into place. A result that is no
/// readable PNG is refused; a baseline without a result is kept: none is ever deleted. Returns
/// one entry per failing image, in the comparison's order, or the runtime_failure of the first
/// copy that fails (the ones before it are made).
Result<std::vector<BaselineUpdate>, Error> update_baselines(const FolderComparison& folders);

/// "updated PATH", "added PATH", "refused PATH: REASON" or "kept PATH: only in the baseline".
std::string update_line(const BaselineUpdate& update);

/// Whether every image passes after the update: no result was refused and none is missing.
bool passes_after_update(const std::vector<BaselineUpdate>& updates);

}  // namespace apfield
