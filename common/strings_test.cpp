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

TEST(Strings, SplitAtGivesOneMoreItemThanSeparators) {
  EXPECT_EQ(SplitAt("", '.'), (std::vector<std::string>{""}));
  EXPECT_EQ(SplitAt("controller.rho", '.'), (std::vector<std::string>{"controller", "rho"}));
  EXPECT_EQ(SplitAt("a,,b,", ','), (std::vector<std::string>{"a", "", "b", ""}));
  // The inverse of JoinWithCommas.
  EXPECT_EQ(JoinWithCommas(SplitAt(",x,,", ',')), ",x,,");
}

TEST(Strings, ParseWholeDoubleTakesOnlyAWholeNumber) {
  EXPECT_EQ(ParseWholeDouble("1.5"), 1.5);
  EXPECT_EQ(ParseWholeDouble("2e3"), 2000.0);
  EXPECT_EQ(ParseWholeDouble("-0.25"), -0.25);
  for (const char* bad : {"", "1.5x", "x1", "abc", "1,5", "1e999"}) {
    EXPECT_FALSE(ParseWholeDouble(bad).has_value()) << bad;
  }
}

}  // namespace
}  // namespace swarm::common
