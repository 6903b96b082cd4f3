#include "apfield/figure/marks.h"

#include <cstddef>

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(MarkStyles, RowsFollowTheEnumOrder) {
  for (std::size_t k = 0; k < kMarkStyles.size(); ++k) {
    EXPECT_EQ(static_cast<std::size_t>(kMarkStyles[k].mark), k);
  }
  EXPECT_EQ(mark_style(Mark::saddle).label, "saddle");
}

TEST(MarkStyles, EveryMarkHasItsOwnShapeAndColour) {
  for (std::size_t a = 0; a < kMarkStyles.size(); ++a) {
    for (std::size_t b = a + 1; b < kMarkStyles.size(); ++b) {
      EXPECT_NE(kMarkStyles[a].shape, kMarkStyles[b].shape)
          << kMarkStyles[a].label << " and " << kMarkStyles[b].label;
      EXPECT_NE(kMarkStyles[a].fill, kMarkStyles[b].fill)
          << kMarkStyles[a].label << " and " << kMarkStyles[b].label;
    }
  }
}

}  // namespace
}  // namespace apfield
