#include "common/strings.h"

#include <gtest/gtest.h>

namespace swarm::common {
namespace {

TEST(Strings, JoinWithCommasKeepsEveryItemsPlace) {
  EXPECT_EQ(JoinWithCommas({}), "");
  EXPECT_EQ(JoinWithCommas({"a"}), "a");
  EXPECT_EQ(JoinWithCommas({"a", "b", "c"}), "a,b,c");
  // Empty CSV cells (a metric with no value) keep their column.
  EXPECT_EQ(JoinWithCommas({"", "x", "", ""}), ",x,,");
}

}  // namespace
}  // namespace swarm::common
