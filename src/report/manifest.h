#pragma once

#include <filesystem>
#include <string>

#include "apfield/report/report.h"

namespace apfield::detail {

/// manifest.json: every file the report wrote (paths relative to out_dir) with its SHA-256 and
/// size; per figure its scenario file's SHA-256, outcomes and metrics; the versions of apfield,
/// Cairo and the font.
std::string manifest_json(const Report& report, const std::filesystem::path& out_dir);

}  // namespace apfield::detail
