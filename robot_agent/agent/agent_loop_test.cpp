#include "robot_agent/agent/agent_loop.h"

#include <algorithm>
#include <array>
#include <functional>
#include <stdexcept>

#include <gtest/gtest.h>

#include "robot_agent/agent/test_sinks.h"

namespace swarm::agent {
namespace {

using wire::TrialAction;

// Virtual monotonic time: sleeping jumps to the target. `on_sleep` lets a
// test act at a given iteration (post commands, stop the loop).
class FakeClock final : public Clock {
 public:
  int64_t NowNs() override { return now_ns; }
  void SleepUntilNs(int64_t t) override {
    sleeps.push_back(t);
    now_ns = std::max(now_ns, t);
    if (on_sleep) on_sleep(sleeps.size());
  }
  int64_t now_ns = 1'000'000'000;
  std::vector<int64_t> sleeps;
  std::function<void(size_t)> on_sleep;
};

class FakeBody final : public body::Body {
 public:
  explicit FakeBody(FakeClock& clock) : clock_(clock) {}
  controller::SensorFrame Exchange(const controller::WheelCommand& command) override {
    commands.push_back(command);
    clock_.now_ns += work_ns;  // the exchange takes time
    if (fail_at && commands.size() == fail_at) throw std::runtime_error("spi: no reply");
    if (pacing) clock_.now_ns += 123'456;  // whatever: time must come from ticks
    return frame;
  }
  void Stop() noexcept override { ++stops; }
  std::string name() const override { return "fake"; }
  bool paces_loop() const override { return pacing; }
  bool simulated() const override { return sim; }
  void OnTrialStart() override { ++starts; }

  FakeClock& clock_;
  std::vector<controller::WheelCommand> commands;
  int64_t work_ns = 100'000;
  size_t fail_at = 0;
  bool pacing = false;
  bool sim = false;
  controller::SensorFrame frame;  // what every Exchange returns
  int stops = 0, starts = 0;
};

class AgentLoopTest : public ::testing::Test {
 protected:
  static AgentIdentity Identity() {
    AgentIdentity id;
    id.robot_id = "epuck-11";
    return id;
  }
  // Runs the loop; START is posted before iteration 1 and the loop stops
  // after `iterations` sleeps (or at iteration `stop_at` from inside a pacing run).
  int RunFor(size_t iterations) {
    mailbox_.Post(Command("t1", TrialAction::kStart, 1));
    clock_.on_sleep = [&](size_t n) {
      if (n >= iterations) stop_ = true;
    };
    return loop_.Run([this] { return stop_.load(); });
  }
  RecordingSink sink_;
  AgentCore core_{Identity(), AgentCoreOptions{}, sink_};
  Mailbox<wire::TrialCommand> mailbox_;
  FakeClock clock_;
  FakeBody body_{clock_};
  AgentLoop loop_{body_, core_, mailbox_, clock_};
  std::atomic<bool> stop_{false};
};

// Mixed trials (virtual_ir_mixer.h). The hardware sees nothing over the
// threshold; the virtual robot for this robot is right in front of IR0.
class AgentLoopVirtualIrTest : public AgentLoopTest {
 protected:
  void SetUp() override {
    body_.frame.ir = {10, 20, 30, 40, 50, 60, 70, 80};
    wire::VirtualProximity own;
    own.robot_id = "epuck-11";
    own.ir = {1000, 5, 0, 0, 0, 0, 0, 0};
    wire::VirtualProximity other = own;
    other.robot_id = "epuck-9";
    other.ir = {3000, 3000, 3000, 3000, 3000, 3000, 3000, 3000};
    ASSERT_TRUE(mixer_.Update(own, clock_.now_ns));
    ASSERT_FALSE(mixer_.Update(other, clock_.now_ns));  // another robot's: ignored
  }
  // START, then `ticks` iterations of a loop that has the mixer.
  void RunTicks(int ticks) {
    AgentLoop loop(body_, core_, mailbox_, clock_, {}, &mixer_);
    mailbox_.Post(Command("t1", TrialAction::kStart, 1));
    for (int i = 0; i < ticks; ++i) loop.Iterate();
  }
  bool Confirmed() const {
    return std::any_of(sink_.events.begin(), sink_.events.end(),
                       [](const wire::RobotEvent& e) { return e.kind == wire::EventKind::kObstacleConfirmed; });
  }
  VirtualIrMixer mixer_{"epuck-11"};  // max age 200 ms
  static constexpr std::array<uint16_t, 8> kHardware{10, 20, 30, 40, 50, 60, 70, 80};
  static constexpr std::array<uint16_t, 8> kCombined{1010, 25, 30, 40, 50, 60, 70, 80};
};

TEST_F(AgentLoopVirtualIrTest, RealBodySeesHardwarePlusOwnVirtualIr) {
  ASSERT_TRUE(MixesVirtualIr(body_));
  RunTicks(400);  // 400 x 0.1 ms of fake exchange time: the reading stays fresh
  ASSERT_FALSE(sink_.telemetry.empty());
  for (const wire::Telemetry& t : sink_.telemetry) ASSERT_EQ(t.ir, kCombined) << "tick " << t.tick;
  // The controller got the same frame: the virtual robot is an obstacle.
  EXPECT_TRUE(Confirmed());
}

TEST_F(AgentLoopVirtualIrTest, StaleVirtualIrIsDropped) {
  clock_.now_ns += 200'000'001;  // the sim stopped publishing 0.2 s ago
  RunTicks(400);
  ASSERT_FALSE(sink_.telemetry.empty());
  for (const wire::Telemetry& t : sink_.telemetry) ASSERT_EQ(t.ir, kHardware) << "tick " << t.tick;
  EXPECT_FALSE(Confirmed());
}

TEST_F(AgentLoopVirtualIrTest, SimulatedBodyIgnoresVirtualIr) {
  // Its world already holds the other robots: adding them would count twice.
  body_.sim = true;
  ASSERT_FALSE(MixesVirtualIr(body_));
  RunTicks(400);
  ASSERT_FALSE(sink_.telemetry.empty());
  for (const wire::Telemetry& t : sink_.telemetry) ASSERT_EQ(t.ir, kHardware) << "tick " << t.tick;
  EXPECT_FALSE(Confirmed());
}

TEST_F(AgentLoopTest, AbsoluteDeadlinesDoNotDrift) {
  body_.work_ns = 3'000'000;  // 3 ms of work per tick
  EXPECT_EQ(RunFor(500), 0);
  const int64_t t0 = 1'000'000'000;  // the clock at Run(): deadline origin
  for (size_t k = 0; k < clock_.sleeps.size(); ++k) {
    ASSERT_EQ(clock_.sleeps[k] - t0, static_cast<int64_t>(k + 1) * 10'000'000) << k;
  }
  EXPECT_EQ(loop_.overruns(), 0u);
  EXPECT_EQ(body_.starts, 1);
}

TEST_F(AgentLoopTest, OverrunsCountedByRun) {
  body_.work_ns = 12'000'000;
  mailbox_.Post(Command("t1", TrialAction::kStart, 1));
  // Never sleeps (always behind), but falls behind by 2 ms per tick: after
  // ~125 ticks it is 250 ms late -> loop stall FAULT, which stops the motors.
  clock_.on_sleep = [&](size_t) { stop_ = true; };
  const int rc = loop_.Run([this] { return stop_.load(); });
  EXPECT_EQ(rc, 1);
  EXPECT_GE(loop_.overruns(), 100u);
  EXPECT_EQ(core_.state(), wire::AgentState::kFault);
  EXPECT_NE(sink_.status.back().message.find("control loop stalled"), std::string::npos) << sink_.status.back().message;
  EXPECT_GE(body_.stops, 1);
}

TEST_F(AgentLoopTest, BodyFailureStopsMotorsAndFaults) {
  body_.fail_at = 20;
  EXPECT_EQ(RunFor(100), 1);
  EXPECT_EQ(body_.commands.size(), 20u);  // no exchange after the failure
  EXPECT_GE(body_.stops, 1);
  EXPECT_EQ(core_.state(), wire::AgentState::kFault);
  EXPECT_EQ(sink_.events.back().kind, wire::EventKind::kFault);
  EXPECT_NE(sink_.events.back().detail.find("spi: no reply"), std::string::npos);
}

TEST_F(AgentLoopTest, StopCommandStopsTheMotorsAndTheExchanges) {
  mailbox_.Post(Command("t1", TrialAction::kStart, 1));
  clock_.on_sleep = [&](size_t n) {
    if (n == 50) mailbox_.Post(Command("t1", TrialAction::kStop, 2));
    if (n == 80) stop_ = true;
  };
  EXPECT_EQ(loop_.Run([this] { return stop_.load(); }), 0);
  EXPECT_EQ(body_.commands.size(), 50u);
  EXPECT_EQ(core_.state(), wire::AgentState::kFinished);
  EXPECT_GE(body_.stops, 2);  // STOP, then the exit
}

TEST_F(AgentLoopTest, SignalEndsTheRunningTrial) {
  EXPECT_EQ(RunFor(30), 0);
  EXPECT_EQ(sink_.events.back().kind, wire::EventKind::kTrialStop);
  EXPECT_EQ(sink_.events.back().detail, "signal");
  EXPECT_GE(body_.stops, 1);
}

TEST_F(AgentLoopTest, PacingBodyIsNotSleptForAndTimeIsTicks) {
  body_.pacing = true;
  mailbox_.Post(Command("t1", TrialAction::kStart, 1));
  loop_.Iterate();  // START + first tick
  for (int i = 0; i < 99; ++i) loop_.Iterate();
  EXPECT_TRUE(clock_.sleeps.empty());
  // Telemetry at 20 Hz: tick 100 at t = 99 x 10 ms, whatever the clock did.
  ASSERT_FALSE(sink_.telemetry.empty());
  EXPECT_EQ(sink_.telemetry.back().tick, 100u);
  EXPECT_EQ(sink_.telemetry.back().t_ns, 99 * 10'000'000);
}

TEST_F(AgentLoopTest, IdleLoopDoesNotTouchTheBody) {
  clock_.on_sleep = [&](size_t n) {
    if (n >= 20) stop_ = true;
  };
  EXPECT_EQ(loop_.Run([this] { return stop_.load(); }), 0);
  EXPECT_TRUE(body_.commands.empty());
}

}  // namespace
}  // namespace swarm::agent
