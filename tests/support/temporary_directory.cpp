#include "support/temporary_directory.h"

#include <fstream>
#include <sstream>

#include <unistd.h>

namespace apfield::testing {

void TemporaryDirectoryTest::SetUp() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  // The process id keeps two suites that run at once (a release and a sanitize build, or two
  // checkouts on one machine) out of each other's folders.
  dir_ = std::filesystem::temp_directory_path() /
         ("apfield_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
          std::to_string(::getpid()));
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
