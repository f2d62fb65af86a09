#include "robot_agent/agent/loop_priority.h"

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace swarm::agent {
namespace {

struct Outcome {
  std::string error;
  int policy = -1;
  int priority = -1;
};

// On a thread of its own, so the test runner's thread keeps its scheduling.
Outcome SetOnAThread(int priority) {
  Outcome out;
  std::thread t([&] {
    out.error = SetLoopThreadPriority(priority);
    sched_param param{};
    pthread_getschedparam(pthread_self(), &out.policy, &param);
    out.priority = param.sched_priority;
  });
  t.join();
  return out;
}

TEST(LoopPriority, ZeroLeavesNormalScheduling) {
  const Outcome o = SetOnAThread(0);
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.policy, SCHED_OTHER);
}

TEST(LoopPriority, OutOfRangeIsRefusedWithTheRange) {
  try {
    SetLoopThreadPriority(100);
    FAIL() << "priority 100 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "loop priority 100: must be 0 (normal) or 1..99 (SCHED_FIFO)");
  }
  EXPECT_THROW(SetLoopThreadPriority(-1), std::invalid_argument);
}

TEST(LoopPriority, FifoOnTheCallingThreadOnlyOrAReason) {
  const Outcome o = SetOnAThread(10);
  if (geteuid() != 0 && !o.error.empty()) {
    // Unprivileged: the reason says what is missing, and nothing changed.
    EXPECT_NE(o.error.find("Operation not permitted (needs root, CAP_SYS_NICE or LimitRTPRIO)"), std::string::npos)
        << o.error;
    EXPECT_EQ(o.policy, SCHED_OTHER);
    return;
  }
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.policy, SCHED_FIFO);
  EXPECT_EQ(o.priority, 10);
  int policy = -1;
  sched_param param{};
  pthread_getschedparam(pthread_self(), &policy, &param);
  EXPECT_EQ(policy, SCHED_OTHER) << "the caller's thread changed too";
}

}  // namespace
}  // namespace swarm::agent
