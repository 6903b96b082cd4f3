#include "apfield/io/input_error.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(InputError, PrintsLikeACompilerDiagnostic) {
  EXPECT_EQ(to_string(InputError{"a.yaml", 3, 7, "bad"}), "a.yaml:3:7: bad");
  EXPECT_EQ(to_string(InputError{"a.yaml", 3, 0, "bad"}), "a.yaml:3: bad");
  EXPECT_EQ(to_string(InputError{"a.yaml", 0, 0, "no such file"}), "a.yaml: no such file");
}

}  // namespace
}  // namespace apfield
