#include "ground_station/orchestrator/silence_watch.h"

#include <gtest/gtest.h>

namespace swarm::orchestrator {
namespace {

constexpr int64_t kS = 1'000'000'000;

TEST(SilenceWatch, ARobotUnheardForLongerThanTheLimitIsSilent) {
  SilenceWatch w(2 * kS, 1 * kS);
  int64_t t = 100 * kS;
  const int64_t heard = t;
  for (; t <= heard + 3 * kS; t += kS / 10) {
    EXPECT_EQ(w.BeginRound(t), 0);
    EXPECT_EQ(w.Silent(heard, t), t - heard > 2 * kS) << (t - heard);
  }
}

// The ground station stopped for 5.8 s (as once seen on a loaded VM): the
// robots were not silent for it, their telemetry is still to be delivered.
TEST(SilenceWatch, AfterTheWatchItselfDidNotRunSilenceIsTimedAgain) {
  SilenceWatch w(2 * kS, 1 * kS);
  const int64_t heard = 100 * kS;
  EXPECT_EQ(w.BeginRound(heard), 0);
  const int64_t resumed = heard + 5'800'000'000;
  EXPECT_EQ(w.BeginRound(resumed), 5'800'000'000);
  EXPECT_FALSE(w.Silent(heard, resumed));
  EXPECT_EQ(w.SilenceNs(heard, resumed), 0);
  // Still nothing 2.1 s after it runs again: now it is silence.
  for (int64_t t = resumed + kS / 10; t <= resumed + 2'100'000'000; t += kS / 10) EXPECT_EQ(w.BeginRound(t), 0);
  EXPECT_TRUE(w.Silent(heard, resumed + 2'100'000'000));
  // A robot heard after the pause is timed from when it was heard.
  EXPECT_FALSE(w.Silent(resumed + kS, resumed + 2'100'000'000));
}

TEST(SilenceWatch, RoundsWithinThePauseLimitChangeNothing) {
  SilenceWatch w(2 * kS, 1 * kS);
  EXPECT_EQ(w.BeginRound(0), 0);
  EXPECT_EQ(w.BeginRound(kS), 0);  // exactly the limit: not a pause
  EXPECT_TRUE(w.Silent(-kS - 1, kS));
}

}  // namespace
}  // namespace swarm::orchestrator
