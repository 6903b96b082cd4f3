#include "apfield/core/error.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

Error at(int line, int column, std::string message) {
  return {ErrorKind::bad_input, std::move(message), FileLocation{"a.yaml", line, column}};
}

TEST(Error, PrintsLikeACompilerDiagnostic) {
  EXPECT_EQ(to_string(at(3, 7, "bad")), "a.yaml:3:7: bad");
  EXPECT_EQ(to_string(at(3, 0, "bad")), "a.yaml:3: bad");
  EXPECT_EQ(to_string(at(0, 0, "no such file")), "a.yaml: no such file");
}

TEST(Error, WithoutALocationIsItsMessage) {
  EXPECT_EQ(to_string(Error{ErrorKind::runtime_failure, "out.png: cannot write"}),
            "out.png: cannot write");
}

}  // namespace
}  // namespace apfield
