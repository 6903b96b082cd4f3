#include "apfield/compare/folder_summary.h"

#include <sstream>

#include "comparison_json.h"
#include "markup.h"
#include <nlohmann/json.hpp>

#include "apfield/core/number_format.h"

namespace apfield {
namespace {

nlohmann::ordered_json totals_json(const FolderTotals& totals) {
  return {{"images", totals.images},   {"passed", totals.passed},   {"failed", totals.failed()},
          {"changed", totals.changed}, {"missing", totals.missing}, {"new", totals.new_images},
          {"errors", totals.errors}};
}

nlohmann::ordered_json image_json(const ImageResult& image, const CompareTolerance& tolerance) {
  nlohmann::ordered_json json{{"path", image.relative.generic_string()},
                              {"verdict", verdict_name(image.verdict)},
                              {"reason", image.reason}};
  if (image.comparison) json.update(detail::measurements_json(*image.comparison));
  json["tolerance"] = detail::tolerance_json(tolerance);
  return json;
}

/// Text safe in a Markdown table cell: HTML's specials escaped (GitHub renders inline HTML), and
/// the characters Markdown would read as a cell border or emphasis escaped with a backslash.
std::string markdown_cell(const std::string& text) {
  std::string out;
  for (const char c : detail::escape_markup(text)) {
    if (c == '|' || c == '\\' || c == '`' || c == '*' || c == '_' || c == '[' || c == ']') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

}  // namespace

std::string tolerance_text(const CompareTolerance& tolerance) {
  return "rms ≤ " + readable(tolerance.rms) + ", ≤ " + std::to_string(tolerance.max_diff_pixels) +
         " differing px, threshold " + readable(tolerance.pixel_threshold);
}

std::string folder_summary_json(const FolderComparison& folders) {
  nlohmann::ordered_json images = nlohmann::ordered_json::array();
  for (const ImageResult& image : folders.images) {
    images.push_back(image_json(image, folders.tolerance));
  }
  const nlohmann::ordered_json json{{"baseline", folders.baseline.string()},
                                    {"results", folders.results.string()},
                                    {"passed", folders.passed()},
                                    {"tolerance", detail::tolerance_json(folders.tolerance)},
                                    {"totals", totals_json(folders.totals())},
                                    {"images", images}};
  // File names are bytes: any that are not UTF-8 are written with U+FFFD, not refused.
  return json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string folder_summary_markdown(const FolderComparison& folders) {
  const FolderTotals totals = folders.totals();
  std::ostringstream text;
  text << "### apfield compare: " << (folders.passed() ? "passed" : "failed") << "\n\n"
       << "**" << totals_line(totals) << "**, " << tolerance_text(folders.tolerance) << ".\n\n";
  if (totals.failed() > 0) {
    text << "| image | verdict | rms | differing px | reason |\n|---|---|---|---|---|\n";
    for (const ImageResult& image : folders.images) {
      if (image.verdict == ImageVerdict::pass) continue;
      const Comparison* measured = image.comparison ? &*image.comparison : nullptr;
      text << "| " << markdown_cell(image.relative.generic_string()) << " | "
           << verdict_name(image.verdict) << " | "
           << (measured ? readable(measured->rms) : std::string()) << " | "
           << (measured ? std::to_string(measured->diff_pixels) : std::string()) << " | "
           << markdown_cell(image.reason) << " |\n";
    }
    text << '\n';
  }
  text << totals.passed << (totals.passed == 1 ? " image passes" : " images pass") << ".\n";
  return text.str();
}

std::string folder_junit_xml(const FolderComparison& folders) {
  const FolderTotals totals = folders.totals();
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites tests=\"" << totals.images << "\" failures=\"" << totals.failed()
      << "\" errors=\"0\">\n"
      << "  <testsuite name=\"apfield compare\" tests=\"" << totals.images << "\" failures=\""
      << totals.failed() << "\" errors=\"0\" skipped=\"0\">\n";
  for (const ImageResult& image : folders.images) {
    xml << "    <testcase classname=\"compare\" name=\""
        << detail::escape_markup(image.relative.generic_string()) << "\"";
    if (image.verdict == ImageVerdict::pass) {
      xml << "/>\n";
    } else {
      const std::string line = detail::escape_markup(image_line(image, folders.tolerance));
      xml << ">\n      <failure message=\"" << detail::escape_markup(image.reason) << "\" type=\""
          << verdict_name(image.verdict) << "\">" << line << "</failure>\n    </testcase>\n";
    }
  }
  xml << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

}  // namespace apfield
