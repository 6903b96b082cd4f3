#include "apfield/compare/folder_report.h"

#include "compare/png_folders.h"
#include "png_rows.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace apfield {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::write_test_png;

class FolderReport : public testing::PngFoldersTest {
 protected:
  void SetUp() override {
    PngFoldersTest::SetUp();
    write_both("a_pass.png");
    write_test_png(dir_ / "baseline/plots/<b>&.png", 8, 0);
    write_test_png(dir_ / "results/plots/<b>&.png", 8, 5);
    write_test_png(dir_ / "baseline/z_gone.png");
    write_test_png(dir_ / "results/new.png");
  }
  fs::path report() const { return dir_ / "out/report"; }
};

TEST_F(FolderReport, ListsFailuresFirstWithTheirImagesAndFoldsThePasses) {
  ASSERT_FALSE(write_folder_report(compare(), report()));
  const std::string html = read_file(report() / "index.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos) << "the report must work offline";
  const auto failures = html.find("<h2>Failures (3)</h2>");
  const auto changed = html.find("<h3>plots/&lt;b&gt;&amp;.png <span class=\"verdict\">fail");
  const auto passes = html.find("<details>\n<summary>1 passed</summary>");
  const auto passed = html.find("<tr><td>a_pass.png</td>");
  ASSERT_NE(failures, std::string::npos) << html;
  ASSERT_NE(changed, std::string::npos) << html;
  ASSERT_NE(passes, std::string::npos) << html;
  ASSERT_NE(passed, std::string::npos) << html;
  EXPECT_LT(failures, changed);
  EXPECT_LT(changed, passes);
  EXPECT_LT(passes, passed);
  EXPECT_NE(html.find("<img src=\"images/plots/%3Cb%3E%26.png/diff.png\""), std::string::npos)
      << html;
  EXPECT_EQ(html.find("<b>&"), std::string::npos) << "every name is escaped";

  const fs::path images = report() / "images/plots/<b>&.png";
  EXPECT_EQ(read_file(images / "expected.png"), read_file(dir_ / "baseline/plots/<b>&.png"));
  EXPECT_EQ(read_file(images / "actual.png"), read_file(dir_ / "results/plots/<b>&.png"));
  auto diff = detail::PngRowReader::open(images / "diff.png");
  ASSERT_TRUE(diff.ok()) << diff.error();
  EXPECT_EQ(diff.value()->width(), 8u) << "the difference alone, beside the other two";
  EXPECT_TRUE(fs::exists(report() / "images/z_gone.png/expected.png"));
  EXPECT_FALSE(fs::exists(report() / "images/z_gone.png/actual.png"));
  EXPECT_NE(html.find("<td class=\"none\">none</td>"), std::string::npos);
  EXPECT_TRUE(fs::exists(report() / "images/new.png/actual.png"));
  EXPECT_FALSE(fs::exists(report() / "images/a_pass.png")) << "passes keep no images";

  EXPECT_EQ(nlohmann::json::parse(read_file(report() / "summary.json"))["totals"]["failed"], 3);
  EXPECT_NE(read_file(report() / "summary.md").find("| new.png | new |"), std::string::npos);
}

TEST_F(FolderReport, ReplacesAnEarlierReportWholeAndLeavesNoStagingFolder) {
  ASSERT_FALSE(write_folder_report(compare(), report()));
  ASSERT_TRUE(fs::exists(report() / "images/new.png/actual.png"));
  fs::remove(dir_ / "results/new.png");
  ASSERT_FALSE(check_report_folder(report()));
  ASSERT_FALSE(write_folder_report(compare(), report()));
  EXPECT_FALSE(fs::exists(report() / "images/new.png")) << "nothing of the old report stays";
  EXPECT_TRUE(fs::exists(report() / "index.html"));
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(report().parent_path())) {
    EXPECT_EQ(entry.path(), report());
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
}

TEST_F(FolderReport, AFolderNamedWithATrailingSlashIsThatFolder) {
  ASSERT_FALSE(write_folder_report(compare(), report().string() + "/"));
  ASSERT_FALSE(write_folder_report(compare(), report().string() + "/"));
  EXPECT_TRUE(fs::exists(report() / "index.html"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(report())) ++entries;
  EXPECT_EQ(entries, 4u) << "index.html, summary.json, summary.md, images";
}

TEST_F(FolderReport, RefusesAFolderThatIsNoReport) {
  EXPECT_FALSE(check_report_folder(dir_ / "not/there/yet"));
  fs::create_directories(dir_ / "empty");
  EXPECT_FALSE(check_report_folder(dir_ / "empty"));
  const auto refused = check_report_folder(dir_ / "baseline");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->kind, ErrorKind::bad_input);
  EXPECT_NE(refused->message.find("--report needs a new or empty folder"), std::string::npos);
  EXPECT_TRUE(check_report_folder(dir_ / "baseline/a_pass.png"));
}

TEST_F(FolderReport, AFailedWriteLeavesTheEarlierReport) {
  ASSERT_FALSE(write_folder_report(compare(), report()));
  const std::string before = read_file(report() / "index.html");
  // A result that vanishes between the comparison and the report cannot be copied.
  const FolderComparison folders = compare();
  fs::remove(dir_ / "results/plots/<b>&.png");
  const auto error = write_folder_report(folders, report());
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind, ErrorKind::runtime_failure);
  EXPECT_EQ(read_file(report() / "index.html"), before);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(report().parent_path())) {
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace apfield
