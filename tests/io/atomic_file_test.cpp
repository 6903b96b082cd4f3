#include "apfield/io/atomic_file.h"

#include <algorithm>

#include "support/temporary_directory.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

namespace fs = std::filesystem;

class WriteFilesAtomically : public testing::TemporaryDirectoryTest {
 protected:
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  static std::string read(const fs::path& path) { return testing::read_file(path); }
};

TEST_F(WriteFilesAtomically, WritesEveryFile) {
  const auto error = write_files_atomically({{dir_ / "a.csv", "1,2\n"}, {dir_ / "b.json", "{}"}});
  ASSERT_FALSE(error.has_value()) << error->message;
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.csv", "b.json"}));
  EXPECT_EQ(read(dir_ / "a.csv"), "1,2\n");
  EXPECT_EQ(read(dir_ / "b.json"), "{}");
}

TEST_F(WriteFilesAtomically, ReplacesAnExistingFile) {
  ASSERT_FALSE(write_files_atomically({{dir_ / "a.csv", "old"}}));
  ASSERT_FALSE(write_files_atomically({{dir_ / "a.csv", "new"}}));
  EXPECT_EQ(read(dir_ / "a.csv"), "new");
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.csv"}));
}

TEST_F(WriteFilesAtomically, WritesNothingWhenOneFileCannotBeWritten) {
  const auto error =
      write_files_atomically({{dir_ / "a.csv", "1,2\n"}, {dir_ / "missing" / "b.json", "{}"}});
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, ErrorKind::runtime_failure);
  EXPECT_NE(error->message.find("missing/b.json"), std::string::npos) << error->message;
  EXPECT_TRUE(entries().empty());
}

TEST_F(WriteFilesAtomically, LeavesNoTemporaryWhenTheTargetIsADirectory) {
  fs::create_directories(dir_ / "taken");
  const auto error = write_files_atomically({{dir_ / "taken", "x"}});
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(entries(), (std::vector<std::string>{"taken"}));
}

TEST_F(WriteFilesAtomically, RenamesStagedFilesIntoPlaceWithTheOthers) {
  auto staged = StagedFile::create(dir_ / "big.csv");
  ASSERT_TRUE(staged.ok()) << staged.error().message;
  StagedFile file = std::move(staged).value();
  ASSERT_FALSE(file.append("x,y\n"));
  ASSERT_FALSE(file.write_at(8, "5,6\n"));
  ASSERT_FALSE(file.write_at(4, "3,4\n"));
  EXPECT_EQ(read(file.staged_path()), "x,y\n3,4\n5,6\n");
  EXPECT_FALSE(fs::exists(dir_ / "big.csv"));
  std::vector<StagedFile> staged_files;
  staged_files.push_back(std::move(file));
  ASSERT_FALSE(write_files_atomically({{dir_ / "a.json", "{}"}}, std::move(staged_files)));
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.json", "big.csv"}));
  EXPECT_EQ(read(dir_ / "big.csv"), "x,y\n3,4\n5,6\n");
}

TEST_F(WriteFilesAtomically, RemovesAStagedFileThatIsNotCommitted) {
  {
    auto staged = StagedFile::create(dir_ / "big.csv");
    ASSERT_TRUE(staged.ok());
    StagedFile file = std::move(staged).value();
    ASSERT_FALSE(file.append("x,y\n"));
    EXPECT_EQ(entries().size(), 1u);
  }
  EXPECT_TRUE(entries().empty());
  const auto missing = StagedFile::create(dir_ / "missing" / "big.csv");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("missing/big.csv"), std::string::npos);
}

}  // namespace
}  // namespace apfield
