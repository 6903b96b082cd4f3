#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace apfield::testing {

/// A fixture with a fresh, empty folder of its own, named after the test and the process (test
/// cases run in parallel processes) and removed afterwards.
class TemporaryDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  std::filesystem::path dir_;
};

/// The whole content of a file, or "" when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace apfield::testing
