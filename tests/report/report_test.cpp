#include "apfield/report/report.h"

#include <fstream>
#include <sstream>

#include "support/lab_fixtures.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace apfield {
namespace {

namespace fs = std::filesystem;

using testing::read_file;
using ReportTest = testing::TemporaryDirectoryTest;

TEST_F(ReportTest, EveryFigureRendersInEveryFormat) {
  for (const auto& entry : fs::directory_iterator(testing::figures_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    const auto rendered = render_scenario_file(
        entry.path(), dir_, std::vector{ImageFormat::png, ImageFormat::svg, ImageFormat::pdf});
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

TEST_F(ReportTest, WritesTheSetWithGalleryDocumentAndManifest) {
  const auto report =
      build_report({.figures_dir = testing::figures_dir(), .out_dir = dir_ / "out"});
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
  ASSERT_TRUE(build_report({.figures_dir = testing::figures_dir(), .out_dir = dir_ / "a"}).ok());
  ASSERT_TRUE(
      build_report({.figures_dir = testing::figures_dir(), .out_dir = dir_ / "b", .threads = 1})
          .ok());
  for (const auto& entry : fs::directory_iterator(dir_ / "a")) {
    EXPECT_EQ(read_file(entry.path()), read_file(dir_ / "b" / entry.path().filename()))
        << entry.path();
  }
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

}  // namespace
}  // namespace apfield
