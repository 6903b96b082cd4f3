#include "apfield/report/report.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "support/lab_fixtures.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apfield/core/overloaded.h"
#include "apfield/figure/animation_builder.h"
#include "apfield/io/scenario_file.h"

namespace apfield {
namespace {

namespace fs = std::filesystem;

using testing::read_file;
using ReportTest = testing::TemporaryDirectoryTest;

TEST_F(ReportTest, EveryFigureRendersInEveryFormat) {
  for (const auto& entry : fs::directory_iterator(testing::figure_set_dir(dir_ / "figures"))) {
    if (entry.path().extension() != ".yaml") continue;
    const auto rendered = render_scenario_file(
        entry.path(), dir_,
        {.formats = std::vector{ImageFormat::png, ImageFormat::svg, ImageFormat::pdf}});
    ASSERT_TRUE(rendered.ok()) << to_string(rendered.error());
    // The three formats, and a sweep's table of runs.
    const bool sweep = entry.path().stem().string().starts_with("sweep_");
    ASSERT_EQ(rendered.value().outputs.size(), sweep ? 4u : 3u) << entry.path();
    for (const FileContent& file : rendered.value().outputs) {
      EXPECT_EQ(read_file(file.path), file.content) << file.path;
      EXPECT_FALSE(file.content.empty());
    }
    EXPECT_FALSE(rendered.value().caption.empty()) << entry.path();
  }
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

TEST_F(ReportTest, EveryStyleDrawsEveryFigureKind) {
  // A map with its animation, a panel grid, a sweep beside its trajectories, a basin map coloured
  // by time, and a surface.
  const std::vector<std::string> kinds{"fig05_unicycle_trajectory", "beyond_circling",
                                       "sweep_q3_4_beta_ratio", "basin_two_discs_unicycle_time",
                                       "surface_two_discs"};
  for (const FigureStyle& style : kFigureStyles) {
    for (const std::string& stem : kinds) {
      const fs::path file = testing::figures_dir() / (stem + ".yaml");
      const auto rendered = render_scenario(
          file, dir_,
          {.formats = std::vector{ImageFormat::png}, .style = style.name, .animate = true});
      ASSERT_TRUE(rendered.ok()) << style.key << " " << stem << ": " << to_string(rendered.error());
      const RenderedScenario& figure = rendered.value();
      EXPECT_EQ(figure.figure.typography.title, style.typography.title) << stem;
      EXPECT_EQ(figure.dpi, style.dpi);
      const auto png =
          std::find_if(figure.outputs.begin(), figure.outputs.end(),
                       [](const FileContent& f) { return f.path.extension() == ".png"; });
      ASSERT_NE(png, figure.outputs.end()) << style.key << " " << stem;
      // The raster is the page at the style's dpi, so that it prints at the page's size.
      EXPECT_NEAR(big_endian(png->content, 16), figure.figure.width * style.dpi / 72.0, 0.5)
          << style.key << " " << stem;
      EXPECT_NEAR(big_endian(png->content, 20), figure.figure.height * style.dpi / 72.0, 0.5)
          << style.key << " " << stem;
      const double inches_wide = figure.figure.width / 72.0;
      EXPECT_LE(inches_wide, style.wide_page.width / 72.0 + 1e-9) << style.key << " " << stem;
      if (style.name == StyleName::paper) {
        EXPECT_GE(inches_wide, 3.5 - 1e-9) << stem;
      }
      if (stem == "fig05_unicycle_trajectory") {
        EXPECT_TRUE(std::any_of(figure.outputs.begin(), figure.outputs.end(),
                                [](const FileContent& f) { return f.path.extension() == ".gif"; }))
            << style.key << ": no animation";
      }
    }
  }
}

TEST_F(ReportTest, WritesTheSetWithGalleryDocumentAndManifest) {
  const auto report = build_report(
      {.figures_dir = testing::figure_set_dir(dir_ / "figures"), .out_dir = dir_ / "out"});
  ASSERT_TRUE(report.ok()) << to_string(report.error());
  const fs::path out = dir_ / "out";
  const auto manifest = nlohmann::json::parse(read_file(out / "manifest.json"));
  EXPECT_EQ(manifest["versions"]["apfield"], "0.1.0");
  EXPECT_EQ(manifest["versions"]["font"]["family"], "DejaVu Sans");
  std::size_t listed = 0;
  for (const auto& file : manifest["files"]) {
    const fs::path path = out / file["path"].get<std::string>();
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_EQ(sha256_hex(read_file(path)), file["sha256"]);
    EXPECT_EQ(fs::file_size(path), file["bytes"].get<std::uintmax_t>());
    ++listed;
  }
  // Every file in the folder is listed, but the manifest itself.
  std::size_t present = 0;
  for (const auto& entry : fs::directory_iterator(out))
    present += entry.is_regular_file() ? 1u : 0u;
  EXPECT_EQ(listed + 1, present);

  const std::string gallery = read_file(out / "index.html");
  for (const auto& figure : manifest["figures"]) {
    const std::string name = figure["name"];
    EXPECT_NE(gallery.find("id=\"" + name + "\""), std::string::npos) << name;
    // A basin map records its outcome shares instead of runs.
    EXPECT_TRUE(!figure["runs"].empty() || !figure["notes"].empty()) << name;
    EXPECT_EQ(figure["scenario_sha256"].get<std::string>().size(), 64u);
  }
  EXPECT_EQ(gallery.find("<script"), std::string::npos);
  // The sketch of Question 1.5 opens the reference report's figures, before Figure 1.
  EXPECT_EQ(manifest["figures"][0]["name"], "sketch_q1_5_circular_obstacle");
  EXPECT_LT(gallery.find("id=\"sketch_q1_5_circular_obstacle\""),
            gallery.find("id=\"fig01_integrator_field_initial\""));
  EXPECT_FALSE(fs::exists(out / "sketch_q1_5_circular_obstacle.gif"));
  // Every trajectory figure has its animation in the gallery; a basin map or a field has none.
  EXPECT_TRUE(fs::exists(out / "fig05_unicycle_trajectory.gif"));
  EXPECT_NE(gallery.find("<img src=\"fig05_unicycle_trajectory.gif\" loading=\"lazy\""),
            std::string::npos);
  EXPECT_NE(gallery.find("<img src=\"beyond_circling.gif\""), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "basin_two_discs_unicycle.gif"));
  EXPECT_FALSE(fs::exists(out / "fig01_integrator_field_initial.gif"));
  EXPECT_FALSE(fs::exists(out / "surface_two_discs.gif"));
  const std::string pdf = read_file(out / "report.pdf");
  EXPECT_NE(pdf.find("/Count " + std::to_string(manifest["figures"].size())), std::string::npos);
}

TEST_F(ReportTest, IsByteIdenticalFromRunToRun) {
  const fs::path figures = testing::figure_set_dir(dir_ / "figures");
  ASSERT_TRUE(build_report({.figures_dir = figures, .out_dir = dir_ / "a"}).ok());
  ASSERT_TRUE(build_report({.figures_dir = figures, .out_dir = dir_ / "b", .threads = 1}).ok());
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "a")) {
    ++compared;
    EXPECT_EQ(read_file(entry.path()), read_file(dir_ / "b" / entry.path().filename()))
        << entry.path();
  }
  EXPECT_EQ(compared, static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_ / "b"),
                                                             fs::directory_iterator())));
}

/// What a figure file makes, for the representative set's check.
std::string output_kind(const ScenarioDocument& document) {
  return std::visit(overloaded{[&](const SingleRun&) -> std::string {
                                 if (document.figure.kind == FigureKind::surface) return "surface";
                                 return animates(document.figure) ? "animated map" : "field map";
                               },
                               [&](const VariedRuns&) -> std::string {
                                 return animates(document.figure) ? "animated runs" : "runs";
                               },
                               [](const SweepPlan&) -> std::string { return "sweep"; },
                               [&](const BasinSpec&) -> std::string {
                                 return document.figure.basin_coloring == BasinColoring::time
                                            ? "basin by time"
                                            : "basin by outcome";
                               }},
                    document.study);
}

TEST(RepresentativeFigures, HoldEveryKindOfOutputOfTheWholeSet) {
  // The sanitize build tests the report over these only: they must make every kind of output
  // the whole set makes, so that no kind is left to the release suite alone.
  std::set<std::string> whole;
  for (const auto& entry : fs::directory_iterator(testing::figures_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    const auto document = load_scenario_document(entry.path());
    ASSERT_TRUE(document.ok()) << to_string(document.error());
    whole.insert(output_kind(document.value()));
  }
  std::set<std::string> representative;
  for (const std::string& stem : testing::kRepresentativeFigures) {
    const auto document = load_scenario_document(testing::figures_dir() / (stem + ".yaml"));
    ASSERT_TRUE(document.ok()) << stem << ": " << to_string(document.error());
    representative.insert(output_kind(document.value()));
  }
  EXPECT_EQ(representative, whole);
  EXPECT_GE(whole.size(), 7u);
}

TEST_F(ReportTest, ABadScenarioFailsTheWholeReportAndWritesNothing) {
  fs::create_directories(dir_ / "figures");
  fs::copy_file(testing::figures_dir() / "fig03_integrator_trajectory.yaml",
                dir_ / "figures" / "a.yaml");
  std::ofstream(dir_ / "figures" / "b.yaml") << "workspace: [0, 10, 0]\n";
  const auto report = build_report({.figures_dir = dir_ / "figures", .out_dir = dir_ / "out"});
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().kind, ErrorKind::bad_input);
  EXPECT_NE(to_string(report.error()).find("b.yaml:1:12"), std::string::npos)
      << to_string(report.error());
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(ReportTest, AnEmptyFolderIsBadInput) {
  const auto report = build_report({.figures_dir = dir_, .out_dir = dir_ / "out"});
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().kind, ErrorKind::bad_input);
}

TEST(Sha256, MatchesTheStandardTestVector) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

/// A basin shard made on one map must not merge with shards of another: the scenario's hash
/// covers its maps' cells, and without a map it is the hash of the text, as before.
TEST(Sha256, AScenariosHashCoversItsMaps) {
  ScenarioDocument document;
  document.text = "abc";
  EXPECT_EQ(scenario_sha256(document), sha256_hex("abc"));
  const OccupancyGrid grid{.width = 2, .height = 1, .cells = {Cell::free, Cell::occupied}};
  document.maps = {make_obstacle_map(grid, UnknownCells::occupied)};
  const std::string with_map = scenario_sha256(document);
  EXPECT_NE(with_map, sha256_hex("abc"));
  OccupancyGrid changed = grid;
  changed.cells = {Cell::unknown, Cell::occupied};
  document.maps = {make_obstacle_map(changed, UnknownCells::occupied)};
  EXPECT_NE(scenario_sha256(document), with_map);
  document.maps = {make_obstacle_map(grid, UnknownCells::free)};
  EXPECT_NE(scenario_sha256(document), with_map);
}

}  // namespace
}  // namespace apfield
