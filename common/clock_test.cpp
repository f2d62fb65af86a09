#include "common/clock.h"

#include <chrono>

#include <gtest/gtest.h>

namespace swarm::common {
namespace {

TEST(Clock, MonotonicNeverGoesBack) {
  int64_t last = MonotonicNowNs();
  for (int i = 0; i < 1000; ++i) {
    const int64_t now = MonotonicNowNs();
    EXPECT_GE(now, last);
    last = now;
  }
}

TEST(Clock, RealtimeIsTheSystemClock) {
  const int64_t sys = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count();
  EXPECT_NEAR(static_cast<double>(RealtimeNowNs()), static_cast<double>(sys), 1e9);
  EXPECT_GT(RealtimeNowNs(), int64_t{1'600'000'000} * 1'000'000'000);  // after 2020
}

TEST(Clock, Conversions) {
  EXPECT_EQ(SToNs(1.5), 1'500'000'000);
  EXPECT_EQ(SToNs(0.001), 1'000'000);
  EXPECT_DOUBLE_EQ(NsToS(2'500'000'000), 2.5);
  EXPECT_EQ(ToNs(timespec{3, 7}), 3'000'000'007);
}

}  // namespace
}  // namespace swarm::common
