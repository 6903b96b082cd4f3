#include "sections.h"

#include <array>
#include <utility>

namespace apfield::detail {

ReportSection report_section(std::string_view stem) {
  constexpr std::string_view kReport = "The reference report: Figures 1–10 and its studies";
  constexpr std::string_view kViews = "The potential in 3D";
  constexpr std::string_view kScale = "Studies at scale: parameter sweeps and basin maps";
  constexpr std::string_view kBeyond = "Beyond the lab: APF's failures and their remedies";
  constexpr std::string_view kMaps = "On real maps";
  constexpr std::array<std::pair<std::string_view, ReportSection>, 9> kPrefixes{{
      {"sketch_", {0, kReport, 0}},
      {"fig", {0, kReport}},
      {"study_", {0, kReport}},
      {"potential_", {0, kReport}},
      {"surface_", {1, kViews}},
      {"sweep_", {2, kScale}},
      {"basin_", {2, kScale}},
      {"beyond_", {3, kBeyond}},
      {"map_", {4, kMaps}},
  }};
  for (const auto& [prefix, section] : kPrefixes) {
    if (stem.starts_with(prefix)) return section;
  }
  return {5, "More figures"};
}

}  // namespace apfield::detail
