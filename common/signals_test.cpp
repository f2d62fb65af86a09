#include "common/signals.h"

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "common/child_process.h"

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

// The shutdown deadline, on a process of its own (it ends the process).
struct DeadlineChild {
  std::string out = ::testing::TempDir() + "deadline_child.out";
  std::string flushed = ::testing::TempDir() + "deadline_child.flushed";
  pid_t pid = -1;

  explicit DeadlineChild(const std::string& mode) {
    std::remove(flushed.c_str());
    pid = SpawnChild({SHUTDOWN_DEADLINE_CHILD, mode, flushed}, out);
  }
  ~DeadlineChild() { KillChild(pid); }
};

// The deadline tests start shutdown_deadline_child, a target program.
#ifdef SWARM_TEST_UNDER_QEMU_USER
#define SKIP_UNDER_QEMU_USER() GTEST_SKIP() << "qemu-user: no binfmt handler here to start a target program"
#else
#define SKIP_UNDER_QEMU_USER() (void)0
#endif

TEST(ShutdownDeadline, AStuckProcessFlushesAndExitsWith124) {
  SKIP_UNDER_QEMU_USER();
  DeadlineChild child("stuck");
  ASSERT_TRUE(WaitForFileText(child.out, "ready", 10s)) << ReadWholeFile(child.out);
  const auto t0 = std::chrono::steady_clock::now();
  const ChildExit e = StopChild(child.pid, SIGTERM, 10s);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  child.pid = -1;
  const std::string out = ReadWholeFile(child.out);
  EXPECT_FALSE(e.timed_out) << out;
  EXPECT_EQ(e.exit_code, kShutdownDeadlineExitCode) << e.Describe() << "\n" << out;
  EXPECT_LT(took_s, 5.0);
  EXPECT_GE(took_s, 0.9 * std::chrono::duration<double>(kShutdownDeadline).count());
  EXPECT_NE(out.find("shutdown deadline"), std::string::npos) << out;
  EXPECT_NE(out.find("waiting for a lock nobody releases"), std::string::npos) << out;
  EXPECT_NE(ReadWholeFile(child.flushed).find("flushed"), std::string::npos) << out;
}

TEST(ShutdownDeadline, AnOrderlyStopIsNotCut) {
  SKIP_UNDER_QEMU_USER();
  DeadlineChild child("orderly");
  ASSERT_TRUE(WaitForFileText(child.out, "ready", 10s)) << ReadWholeFile(child.out);
  const ChildExit e = StopChild(child.pid, SIGINT, 10s);
  child.pid = -1;
  EXPECT_EQ(e.exit_code, 0) << e.Describe() << "\n" << ReadWholeFile(child.out);
  EXPECT_TRUE(ReadWholeFile(child.flushed).empty());  // the hook runs only at the deadline
}

// A stop requested from code (a trial ended) is not a signal: no deadline.
TEST(ShutdownDeadline, RequestStopDoesNotArmIt) {
  ResetStopForTesting();
  bool ran = false;
  ShutdownFlush hook("test hook", [&] { ran = true; });
  RequestStop();
  std::this_thread::sleep_for(kShutdownDeadline + 500ms);
  EXPECT_FALSE(ran);
  ResetStopForTesting();
}

}  // namespace
}  // namespace swarm::common
