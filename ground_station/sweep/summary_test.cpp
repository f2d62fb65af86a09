#include "ground_station/sweep/summary.h"

#include <gtest/gtest.h>

namespace swarm::sweep {
namespace {

using V = std::vector<std::optional<double>>;

TEST(Summary, QuantilesWithoutCensoring) {
  const Summary s = Summarize(V{5.0, 1.0, 3.0, 2.0, 4.0}, true);
  EXPECT_EQ(s.n, 5u);
  EXPECT_EQ(s.censored, 0u);
  EXPECT_DOUBLE_EQ(s.median->value, 3.0);
  EXPECT_DOUBLE_EQ(s.q1->value, 2.0);
  EXPECT_DOUBLE_EQ(s.q3->value, 4.0);
  // Even count: interpolated (R type 7).
  EXPECT_DOUBLE_EQ(Summarize(V{1.0, 2.0, 3.0, 4.0}, true).median->value, 2.5);
}

TEST(Summary, CensoredTrialsRankAboveEveryObservedValue) {
  // 2 of 5 censored: the median (3rd order statistic) is still observed,
  // the upper quartile (4th) is not.
  Summary s = Summarize(V{std::nullopt, 300.0, std::nullopt, 100.0, 200.0}, true);
  EXPECT_EQ(s.n, 5u);
  EXPECT_EQ(s.censored, 2u);
  EXPECT_FALSE(s.median->censored);
  EXPECT_DOUBLE_EQ(s.median->value, 300.0);
  EXPECT_DOUBLE_EQ(s.q1->value, 200.0);
  EXPECT_TRUE(s.q3->censored);
  EXPECT_EQ(FormatSummary(s, 0, "> 1800"), "300 [200, > 1800]");
  // Dropping the censored trials instead would give a median of 200: too low.
  // Half or more censored: the median is only known to exceed the cap.
  s = Summarize(V{std::nullopt, 100.0, std::nullopt, std::nullopt}, true);
  EXPECT_TRUE(s.median->censored);
  EXPECT_EQ(FormatSummary(s, 0, "> 1800"), "> 1800 [> 1800, > 1800]");
}

TEST(Summary, MissingValuesAreLeftOutWhenNotCensorable) {
  const Summary s = Summarize(V{0.2, std::nullopt, 0.4}, false);
  EXPECT_EQ(s.n, 2u);
  EXPECT_EQ(s.missing, 1u);
  EXPECT_EQ(s.censored, 0u);
  EXPECT_DOUBLE_EQ(s.median->value, 0.3);
  EXPECT_EQ(FormatSummary(s, 1, "", 100.0), "30.0 [25.0, 35.0]");
  EXPECT_EQ(FormatSummary(Summarize(V{}, true), 0, ""), "-");
}

}  // namespace
}  // namespace swarm::sweep
