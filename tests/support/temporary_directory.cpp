#include "support/temporary_directory.h"

#include <fstream>
#include <sstream>

namespace apfield::testing {

void TemporaryDirectoryTest::SetUp() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  dir_ = std::filesystem::temp_directory_path() /
         ("apfield_" + std::string(test->test_suite_name()) + "_" + test->name());
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

void TemporaryDirectoryTest::TearDown() { std::filesystem::remove_all(dir_); }

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace apfield::testing
