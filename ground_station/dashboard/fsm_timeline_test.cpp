#include "ground_station/dashboard/fsm_timeline.h"

#include <gtest/gtest.h>

namespace swarm::dashboard {
namespace {

constexpr int64_t kS = 1'000'000'000;

TEST(FsmTimeline, StoresOnlyStateChanges) {
  FsmTimeline t;
  for (int i = 0; i < 100; ++i) t.Add(i * kS / 100, i < 30 ? 1 : 3);
  ASSERT_EQ(t.segments().size(), 2u);
  EXPECT_EQ(t.segments()[1].state, 3);
  EXPECT_EQ(t.segments()[1].t_start_ns, 30 * kS / 100);
}

TEST(FsmTimeline, BinsTakeTheDominantStateAndMarkUnknownTime) {
  FsmTimeline t;
  t.Add(0, 0);
  t.Add(3 * kS, 1);  // state 0 on [0, 3), state 1 on [3, 10]
  t.Add(10 * kS, 1);
  const std::vector<int> bins = t.Binned(0, 20 * kS, 4);  // 5 s bins
  ASSERT_EQ(bins.size(), 4u);
  EXPECT_EQ(bins[0], 0);   // 3 s of state 0 vs 2 s of state 1
  EXPECT_EQ(bins[1], 1);
  EXPECT_EQ(bins[2], 1);   // the last sample at exactly 10 s
  EXPECT_EQ(bins[3], -1);  // after the last sample
}

TEST(FsmTimeline, EmptyOrDegenerateRangeGivesUnknown) {
  FsmTimeline t;
  EXPECT_EQ(t.Binned(0, kS, 3), std::vector<int>(3, -1));
  t.Add(0, 2);
  EXPECT_EQ(t.Binned(kS, kS, 2), std::vector<int>(2, -1));
}

}  // namespace
}  // namespace swarm::dashboard
