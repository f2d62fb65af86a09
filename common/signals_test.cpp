#include "common/signals.h"

#include <signal.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace swarm::common {
namespace {

using namespace std::chrono_literals;

TEST(Signals, NoStopTimesOut) {
  InstallStopSignals();
  ResetStopForTesting();
  EXPECT_FALSE(StopRequested());
  EXPECT_FALSE(WaitForStop(20ms));
}

TEST(Signals, SigtermRequestsStop) {
  InstallStopSignals();
  ResetStopForTesting();
  ASSERT_EQ(raise(SIGTERM), 0);  // the process survives: the handler runs
  EXPECT_TRUE(StopRequested());
  EXPECT_TRUE(WaitForStop(10s));
}

TEST(Signals, SigintWakesEveryWaiter) {
  InstallStopSignals();
  ResetStopForTesting();
  bool a = false, b = false;
  std::thread ta([&] { a = WaitForStop(60s); });
  std::thread tb([&] { b = WaitForStop(60s); });
  std::this_thread::sleep_for(20ms);
  ASSERT_EQ(raise(SIGINT), 0);
  ta.join();
  tb.join();
  EXPECT_TRUE(a);
  EXPECT_TRUE(b);
}

TEST(Signals, RequestStopFromCode) {
  ResetStopForTesting();
  std::thread t([] { RequestStop(); });
  EXPECT_TRUE(WaitForStop(60s));
  t.join();
  ResetStopForTesting();
  EXPECT_FALSE(StopRequested());
}

}  // namespace
}  // namespace swarm::common
