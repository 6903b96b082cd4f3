#include "apfield/compare/folder_compare.h"

#include <vector>

#include "compare/png_folders.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

namespace fs = std::filesystem;
using testing::write_test_png;
using testing::write_text_file;

using FolderCompare = testing::PngFoldersTest;

std::vector<std::string> relatives(const FolderComparison& folders) {
  std::vector<std::string> names;
  for (const ImageResult& image : folders.images) names.push_back(image.relative.generic_string());
  return names;
}

TEST_F(FolderCompare, NestedFoldersOfEqualImagesPassInPathOrder) {
  write_both("b.png");
  write_both("a/z.png");
  write_both("a/deeper/c.png");
  write_text_file(baseline() / "notes.txt", "not an image");
  const FolderComparison folders = compare();
  EXPECT_EQ(relatives(folders), (std::vector<std::string>{"a/deeper/c.png", "a/z.png", "b.png"}));
  EXPECT_TRUE(folders.passed());
  EXPECT_EQ(folders.totals().passed, 3u);
  for (const ImageResult& image : folders.images) {
    EXPECT_EQ(image.verdict, ImageVerdict::pass);
    EXPECT_TRUE(image.reason.empty());
  }
}

TEST_F(FolderCompare, ChangedMissingNewAndCorruptImagesEachFailAlone) {
  write_both("same.png");
  write_test_png(baseline() / "changed.png", 8, 0);
  write_test_png(results() / "changed.png", 8, 3);
  write_test_png(baseline() / "gone.png");
  write_test_png(results() / "sub/extra.png");
  write_test_png(baseline() / "corrupt.png");
  write_text_file(results() / "corrupt.png", "not a PNG at all");
  write_test_png(baseline() / "resized.png", 8);
  write_test_png(results() / "resized.png", 9);

  const FolderComparison folders = compare();
  ASSERT_EQ(relatives(folders),
            (std::vector<std::string>{"changed.png", "corrupt.png", "gone.png", "resized.png",
                                      "same.png", "sub/extra.png"}));
  const auto& images = folders.images;
  EXPECT_EQ(images[0].verdict, ImageVerdict::fail);
  ASSERT_TRUE(images[0].comparison);
  EXPECT_EQ(images[0].comparison->diff_pixels, 3u);
  EXPECT_EQ(images[0].reason.rfind("rms=", 0), 0u) << images[0].reason;
  EXPECT_EQ(images[1].verdict, ImageVerdict::error);
  EXPECT_NE(images[1].reason.find((results() / "corrupt.png").string() + ": is not a PNG file"),
            std::string::npos)
      << images[1].reason;
  EXPECT_EQ(images[2].verdict, ImageVerdict::missing);
  EXPECT_EQ(images[3].verdict, ImageVerdict::fail);
  EXPECT_FALSE(images[3].comparison);
  EXPECT_NE(images[3].reason.find("sizes differ"), std::string::npos) << images[3].reason;
  EXPECT_EQ(images[4].verdict, ImageVerdict::pass);
  EXPECT_EQ(images[5].verdict, ImageVerdict::new_image);

  const FolderTotals totals = folders.totals();
  EXPECT_EQ(totals.images, 6u);
  EXPECT_EQ(totals.passed, 1u);
  EXPECT_EQ(totals.changed, 2u);
  EXPECT_EQ(totals.missing, 1u);
  EXPECT_EQ(totals.new_images, 1u);
  EXPECT_EQ(totals.errors, 1u);
  EXPECT_EQ(totals.failed(), 5u);
  EXPECT_FALSE(folders.passed());
  EXPECT_EQ(totals_line(totals),
            "6 images: 1 passed, 5 failed (2 changed, 1 missing, 1 new, 1 unreadable)");
}

TEST_F(FolderCompare, LinesNameEachImageAsThePairFormDoes) {
  write_both("same.png");
  write_test_png(baseline() / "gone.png");
  write_test_png(results() / "extra.png");
  write_test_png(baseline() / "bad.png");
  write_text_file(results() / "bad.png", "");
  const FolderComparison folders = compare();
  std::vector<std::string> lines;
  for (const ImageResult& image : folders.images) {
    lines.push_back(image_line(image, folders.tolerance));
  }
  EXPECT_EQ(lines,
            (std::vector<std::string>{
                "bad.png: ERROR " + (results() / "bad.png").string() + ": is empty, not a PNG",
                "extra.png: NEW only in the results: no baseline",
                "gone.png: MISSING only in the baseline: no result",
                "same.png: PASS rms=0.000 (tol 0), 0 px (0.00%) differ (max 0)"}));
}

TEST_F(FolderCompare, TheToleranceAppliesToEveryImage) {
  write_test_png(baseline() / "a.png", 8, 0);
  write_test_png(results() / "a.png", 8, 2);
  auto strict = compare_folders(baseline(), results(), {});
  ASSERT_TRUE(strict.ok());
  EXPECT_FALSE(strict.value().passed());
  auto loose = compare_folders(baseline(), results(), {.rms = 100, .max_diff_pixels = 2});
  ASSERT_TRUE(loose.ok());
  EXPECT_TRUE(loose.value().passed());
}

TEST_F(FolderCompare, ResultsDoNotDependOnTheThreads) {
  for (int i = 0; i < 12; ++i) {
    write_test_png(baseline() / ("image" + std::to_string(i) + ".png"), 8, 0);
    write_test_png(results() / ("image" + std::to_string(i) + ".png"), 8,
                   static_cast<std::uint32_t>(i % 3));
  }
  const FolderComparison one = compare({.threads = 1});
  const FolderComparison four = compare({.threads = 4});
  ASSERT_EQ(relatives(one), relatives(four));
  for (std::size_t i = 0; i < one.images.size(); ++i) {
    EXPECT_EQ(image_line(one.images[i], one.tolerance), image_line(four.images[i], four.tolerance));
  }
}

TEST_F(FolderCompare, TheSkippedFolderIsNotSearched) {
  write_both("a.png");
  write_test_png(results() / "report/images/a.png/actual.png");
  const FolderComparison folders = compare({.skip_folder = results() / "report"});
  EXPECT_EQ(relatives(folders), (std::vector<std::string>{"a.png"}));
}

TEST_F(FolderCompare, AFolderThatIsNoneIsBadInput) {
  write_both("a.png");
  const auto absent = compare_folders(baseline(), dir_ / "absent", {});
  ASSERT_FALSE(absent.ok());
  EXPECT_EQ(absent.error().kind, ErrorKind::bad_input);
  EXPECT_EQ(absent.error().message, (dir_ / "absent").string() + ": no such folder");
  const auto file = compare_folders(baseline() / "a.png", results(), {});
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message, (baseline() / "a.png").string() + ": not a folder");
}

TEST(VerdictNames, AreWhatSummaryJsonWrites) {
  EXPECT_EQ(verdict_name(ImageVerdict::pass), "pass");
  EXPECT_EQ(verdict_name(ImageVerdict::fail), "fail");
  EXPECT_EQ(verdict_name(ImageVerdict::missing), "missing");
  EXPECT_EQ(verdict_name(ImageVerdict::new_image), "new");
  EXPECT_EQ(verdict_name(ImageVerdict::error), "error");
}

}  // namespace
}  // namespace apfield
