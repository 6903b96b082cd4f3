#include "manifest.h"

#include <nlohmann/json.hpp>

#include "apfield/render2d/render2d.h"
#include "apfield/version.h"

namespace apfield::detail {
namespace {

using Json = nlohmann::ordered_json;

Json file_json(const WrittenFile& file, const std::filesystem::path& out_dir) {
  return {{"path", file.path.lexically_relative(out_dir).generic_string()},
          {"sha256", file.sha256},
          {"bytes", file.size}};
}

Json versions() {
  Json json{{"apfield", kVersion}, {"cairo", cairo_version()}};
  const auto font = figure_font();
  if (font) {
    json["font"] = {{"family", font.value().family},
                    {"version", font.value().version},
                    {"file", font.value().file}};
  }
  return json;
}

}  // namespace

std::string manifest_json(const Report& report, const std::filesystem::path& out_dir) {
  Json figures = Json::array();
  for (const ReportEntry& entry : report.entries) {
    const RenderedScenario& figure = entry.figure;
    Json runs = Json::array();
    for (const RunRecord& run : figure.runs) {
      Json record = Json::parse(run.json);
      record.erase("scenario");
      record.erase("title");
      runs.push_back({{"label", run.label}, {"result", record}});
    }
    Json files = Json::array();
    for (const WrittenFile& file : entry.files) files.push_back(file_json(file, out_dir));
    figures.push_back({{"name", figure.stem},
                       {"scenario", figure.scenario_file.filename().generic_string()},
                       {"scenario_sha256", figure.scenario_sha256},
                       {"title", figure.title},
                       {"caption", figure.caption},
                       {"parameters", figure.parameters},
                       {"notes", figure.notes},
                       {"varied_key", figure.varied_key},
                       {"runs", runs},
                       {"files", files}});
  }
  Json files = Json::array();
  for (const WrittenFile& file : report.files) files.push_back(file_json(file, out_dir));
  const Json manifest{{"generator", "apfield report"},
                      {"versions", versions()},
                      {"figures", figures},
                      {"files", files}};
  return manifest.dump(2) + "\n";
}

}  // namespace apfield::detail
