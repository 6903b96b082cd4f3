#include "apfield/compare/folder_summary.h"

#include <cstdlib>
#include <fstream>

#include "compare/png_folders.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace apfield {
namespace {

namespace fs = std::filesystem;
using testing::write_test_png;

/// Two folders with one image of each verdict, one of them with a name that needs escaping.
class FolderSummary : public testing::PngFoldersTest {
 protected:
  void SetUp() override {
    PngFoldersTest::SetUp();
    write_both("same.png");
    write_test_png(dir_ / "baseline/a<b>&'q\"|x.png", 8, 0);
    write_test_png(dir_ / "results/a<b>&'q\"|x.png", 8, 4);
    write_test_png(dir_ / "baseline/gone.png");
    write_test_png(dir_ / "results/sub/extra.png");
    testing::write_text_file(dir_ / "results/broken.png", "junk");
    write_test_png(dir_ / "baseline/broken.png");
    auto compared = compare_folders(dir_ / "baseline", dir_ / "results", {.rms = 0.5});
    ASSERT_TRUE(compared.ok());
    folders_ = compared.value();
  }
  FolderComparison folders_;
};

TEST_F(FolderSummary, JsonHoldsEveryImageAndTheTotals) {
  const auto json = nlohmann::json::parse(folder_summary_json(folders_));
  EXPECT_EQ(json["passed"], false);
  EXPECT_EQ(json["baseline"], (dir_ / "baseline").string());
  EXPECT_EQ(json["tolerance"]["rms"], 0.5);
  EXPECT_EQ(json["totals"]["images"], 5);
  EXPECT_EQ(json["totals"]["passed"], 1);
  EXPECT_EQ(json["totals"]["failed"], 4);
  EXPECT_EQ(json["totals"]["changed"], 1);
  EXPECT_EQ(json["totals"]["missing"], 1);
  EXPECT_EQ(json["totals"]["new"], 1);
  EXPECT_EQ(json["totals"]["errors"], 1);
  ASSERT_EQ(json["images"].size(), 5u);
  const auto& changed = json["images"][0];
  EXPECT_EQ(changed["path"], "a<b>&'q\"|x.png");
  EXPECT_EQ(changed["verdict"], "fail");
  EXPECT_EQ(changed["diff_pixels"], 4);
  EXPECT_EQ(changed["width"], 8);
  EXPECT_EQ(changed["tolerance"]["rms"], 0.5);
  EXPECT_EQ(json["images"][1]["verdict"], "error");
  EXPECT_FALSE(json["images"][1].contains("rms"));
  EXPECT_EQ(json["images"][2]["verdict"], "missing");
  EXPECT_EQ(json["images"][3]["verdict"], "pass");
  EXPECT_EQ(json["images"][3]["reason"], "");
  EXPECT_EQ(json["images"][4]["path"], "sub/extra.png");
  EXPECT_EQ(json["images"][4]["verdict"], "new");
}

TEST_F(FolderSummary, JsonReplacesBytesThatAreNotUtf8) {
  folders_.images[0].relative = "bad\xff.png";
  const auto json = nlohmann::json::parse(folder_summary_json(folders_));
  EXPECT_EQ(json["images"][0]["path"], "bad\xEF\xBF\xBD.png");
}

TEST_F(FolderSummary, MarkdownTablesTheFailuresAndCountsThePasses) {
  const std::string markdown = folder_summary_markdown(folders_);
  EXPECT_EQ(markdown.rfind("### apfield compare: failed\n\n**5 images: 1 passed, 4 failed "
                           "(1 changed, 1 missing, 1 new, 1 unreadable)**, rms ≤ 0.5",
                           0),
            0u)
      << markdown;
  EXPECT_NE(markdown.find("| a&lt;b&gt;&amp;&#39;q&quot;\\|x.png | fail | "), std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("| gone.png | missing |  |  | only in the baseline: no result |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("| sub/extra.png | new |"), std::string::npos) << markdown;
  EXPECT_EQ(markdown.find("same.png"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("\n1 image passes.\n"), std::string::npos) << markdown;
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t found = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++found;
  return found;
}

TEST_F(FolderSummary, JunitHasOneCasePerImageAndAFailurePerFailingOne) {
  const std::string xml = folder_junit_xml(folders_);
  EXPECT_NE(xml.find("<testsuite name=\"apfield compare\" tests=\"5\" failures=\"4\""),
            std::string::npos)
      << xml;
  EXPECT_EQ(count(xml, "<testcase classname=\"compare\" name=\""), 5u);
  EXPECT_EQ(count(xml, "<failure message=\""), 4u);
  EXPECT_NE(xml.find("name=\"a&lt;b&gt;&amp;&#39;q&quot;|x.png\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"only in the results: no baseline\" type=\"new\">"),
            std::string::npos)
      << xml;
#ifdef APFIELD_XMLLINT
  const fs::path file = dir_ / "junit.xml";
  std::ofstream(file, std::ios::binary) << xml;
  const std::string command = std::string(APFIELD_XMLLINT) + " --noout '" + file.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
#endif
}

TEST_F(FolderSummary, AllPassingNeedsNoTable) {
  fs::remove_all(dir_ / "baseline");
  fs::remove_all(dir_ / "results");
  write_test_png(dir_ / "baseline/same.png");
  write_test_png(dir_ / "results/same.png");
  auto compared = compare_folders(dir_ / "baseline", dir_ / "results", {});
  ASSERT_TRUE(compared.ok());
  const std::string markdown = folder_summary_markdown(compared.value());
  EXPECT_EQ(markdown,
            "### apfield compare: passed\n\n**1 image: 1 passed, 0 failed (0 changed, 0 missing, "
            "0 new, 0 unreadable)**, rms ≤ 0, ≤ 0 differing px, threshold 0.1.\n\n"
            "1 image passes.\n");
  EXPECT_EQ(count(folder_junit_xml(compared.value()), "<failure"), 0u);
}

}  // namespace
}  // namespace apfield
