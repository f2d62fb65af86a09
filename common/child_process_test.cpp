#include "common/child_process.h"

#include <signal.h>

#include <chrono>
#include <stdexcept>

#include <gtest/gtest.h>

namespace swarm::common {
namespace {

using namespace std::chrono_literals;

TEST(ChildProcess, ExitCodeOfAChildThatEnds) {
  const pid_t pid = SpawnChild({"/bin/sh", "-c", "exit 7"});
  const ChildExit e = WaitChild(pid, 10s);
  EXPECT_TRUE(e.reaped);
  EXPECT_FALSE(e.timed_out);
  EXPECT_EQ(e.exit_code, 7);
  EXPECT_EQ(e.ShellCode(), 7);
  EXPECT_EQ(e.Describe(), "exited with code 7");
}

TEST(ChildProcess, AChildPastItsTimeoutIsKilledAndReaped) {
  const pid_t pid = SpawnChild({"/bin/sleep", "30"});
  const auto t0 = std::chrono::steady_clock::now();
  const ChildExit e = WaitChild(pid, 100ms);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);
  EXPECT_TRUE(e.reaped);
  EXPECT_TRUE(e.timed_out);
  EXPECT_EQ(e.signal, SIGKILL);
  EXPECT_EQ(e.ShellCode(), 128 + SIGKILL);
  EXPECT_FALSE(PollChild(pid) && !PollChild(pid)->reaped);  // nothing left to wait for
}

TEST(ChildProcess, StopChildSendsTheSignal) {
  const pid_t pid = SpawnChild({"/bin/sleep", "30"});
  const ChildExit e = StopChild(pid, SIGTERM, 10s);
  EXPECT_FALSE(e.timed_out);
  EXPECT_EQ(e.signal, SIGTERM);
}

TEST(ChildProcess, OutputGoesToTheFile) {
  const std::string out = ::testing::TempDir() + "child_process_test.out";
  const pid_t pid = SpawnChild({"/bin/sh", "-c", "echo to-stdout; echo to-stderr >&2"}, out);
  EXPECT_EQ(WaitChild(pid, 10s).exit_code, 0);
  EXPECT_TRUE(WaitForFileText(out, "to-stdout", 1s));
  EXPECT_TRUE(WaitForFileText(out, "to-stderr", 1s));
  EXPECT_FALSE(WaitForFileText(out, "never printed", 50ms));
}

TEST(ChildProcess, AMissingProgramThrowsNamingIt) {
#ifdef SWARM_TEST_UNDER_QEMU_USER
  GTEST_SKIP() << "qemu-user runs posix_spawn's vfork as a fork: a failed exec is not seen";
#endif
  try {
    SpawnChild({"/nonexistent/program"});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/program"), std::string::npos) << e.what();
  }
}

TEST(ChildProcess, KillChildOfNothingIsANoOp) {
  KillChild(-1);
  KillChild(0);
}

}  // namespace
}  // namespace swarm::common
