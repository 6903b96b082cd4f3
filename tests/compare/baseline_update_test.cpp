#include "apfield/compare/baseline_update.h"

#include "compare/png_folders.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::write_test_png;

using BaselineUpdate = testing::PngFoldersTest;

TEST_F(BaselineUpdate, CopiesChangedAndNewResultsAndDeletesNothing) {
  write_test_png(dir_ / "baseline/same.png");
  write_test_png(dir_ / "results/same.png");
  write_test_png(dir_ / "baseline/changed.png", 8, 0);
  write_test_png(dir_ / "results/changed.png", 8, 6);
  write_test_png(dir_ / "results/deep/er/new.png");
  write_test_png(dir_ / "baseline/gone.png");
  const std::string same_before = read_file(dir_ / "baseline/same.png");

  const auto updates = update_baselines(compare());
  ASSERT_TRUE(updates.ok()) << updates.error().message;
  std::vector<std::string> lines;
  for (const auto& update : updates.value()) lines.push_back(update_line(update));
  EXPECT_EQ(lines, (std::vector<std::string>{"updated changed.png", "added deep/er/new.png",
                                             "kept gone.png: only in the baseline, not deleted"}));
  EXPECT_FALSE(passes_after_update(updates.value())) << "a missing image still fails";

  EXPECT_EQ(read_file(dir_ / "baseline/changed.png"), read_file(dir_ / "results/changed.png"));
  EXPECT_EQ(read_file(dir_ / "baseline/deep/er/new.png"),
            read_file(dir_ / "results/deep/er/new.png"));
  EXPECT_TRUE(fs::exists(dir_ / "baseline/gone.png"));
  EXPECT_EQ(read_file(dir_ / "baseline/same.png"), same_before);
  for (const auto& entry : fs::recursive_directory_iterator(dir_ / "baseline")) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  const FolderComparison after = compare();
  EXPECT_EQ(after.totals().failed(), 1u);
  EXPECT_EQ(after.totals().missing, 1u);
}

TEST_F(BaselineUpdate, RefusesAResultThatIsNoReadablePngAndRepairsABrokenBaseline) {
  write_test_png(dir_ / "baseline/a.png");
  testing::write_text_file(dir_ / "results/a.png", "junk");
  testing::write_text_file(dir_ / "baseline/b.png", "junk");
  write_test_png(dir_ / "results/b.png");
  const auto updates = update_baselines(compare());
  ASSERT_TRUE(updates.ok());
  ASSERT_EQ(updates.value().size(), 2u);
  EXPECT_EQ(updates.value()[0].change, BaselineChange::refused);
  EXPECT_EQ(update_line(updates.value()[0]),
            "refused a.png: " + (dir_ / "results/a.png").string() + ": is not a PNG file");
  EXPECT_EQ(updates.value()[1].change, BaselineChange::updated);
  EXPECT_FALSE(passes_after_update(updates.value()));
  EXPECT_EQ(read_file(dir_ / "baseline/b.png"), read_file(dir_ / "results/b.png"));
  EXPECT_NE(read_file(dir_ / "baseline/a.png"), "junk");
}

TEST_F(BaselineUpdate, PassesOnceEveryChangeIsCopied) {
  write_test_png(dir_ / "baseline/a.png", 8, 0);
  write_test_png(dir_ / "results/a.png", 8, 1);
  const auto updates = update_baselines(compare());
  ASSERT_TRUE(updates.ok());
  EXPECT_TRUE(passes_after_update(updates.value()));
  EXPECT_TRUE(compare().passed());
}

}  // namespace
}  // namespace apfield
