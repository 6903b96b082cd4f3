#pragma once

#include <string>
#include <vector>

#include "apfield/report/report.h"

namespace apfield::detail {

/// index.html: every figure with its caption, parameters, outcome and metrics. Self-contained
/// (inline CSS, no scripts, images by relative path) so that it opens offline from a CI artifact.
std::string gallery_html(const std::vector<ReportEntry>& entries);

/// Text with &, <, > and " escaped for HTML.
std::string escape_html(const std::string& text);

}  // namespace apfield::detail
