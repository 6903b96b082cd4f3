#include "exit_codes.h"

#include <string>

#include <gtest/gtest.h>

namespace apfield::cli {
namespace {

TEST(ExitCode, IsTheDocumentedCodeOfEachKind) {
  EXPECT_EQ(exit_code(ErrorKind::runtime_failure), 1);
  EXPECT_EQ(exit_code(ErrorKind::bad_input), 2);
  EXPECT_EQ(exit_code(ErrorKind::interrupted), 130);
}

TEST(ExitCode, EveryCodeIsInTheHelp) {
  const std::string help = kExitCodesHelp;
  for (ErrorKind kind :
       {ErrorKind::runtime_failure, ErrorKind::bad_input, ErrorKind::interrupted}) {
    EXPECT_NE(help.find("; " + std::to_string(exit_code(kind)) + " "), std::string::npos)
        << exit_code(kind);
  }
  EXPECT_EQ(help.find("Exit codes: " + std::to_string(kExitOk) + " success"), 0u);
}

}  // namespace
}  // namespace apfield::cli
