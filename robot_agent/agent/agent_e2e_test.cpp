// End to end on loopback: a ground-station-like test participant publishes
// START; the robot_agent process (replay body, golden_script.txt) publishes
// status, telemetry and events; they must match the controller's own trace
// for the same script and seed; STOP halts it; SIGTERM exits cleanly. Both
// vendor pairings (agent Cyclone / test Fast DDS and the other way round).
// DDS domains 40-59 belong to these tests.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "robot_agent/body/replay_body.h"
#include "common/test_util.h"
#include "robot_agent/agent/e2e_test_util.h"
#include "robot_agent/controller/controller.h"
#include "swarm_dds/participant.h"

extern char** environ;

namespace swarm::agent {
namespace {

using namespace std::chrono_literals;
using testing::JoinAsTest;
using testing::Pairing;
using testing::PairingName;
using testing::Reaper;
using testing::Spawn;
using testing::WaitExit;

const std::string kScript = std::string(ROBOT_AGENT_TESTDATA_DIR) + "/golden_script.txt";

using testing::Collect;
using testing::Observer;



// The ground-station side of a test: readers of everything the agent
// publishes and the swarm/trial writer, on one vendor and domain.
struct TestStation {
  TestStation(dds::Vendor vendor, int domain)
      : participant(JoinAsTest(vendor, domain, "agent_e2e_test")),
        status(*participant, Collect(o, &Observer::status)),
        telemetry(*participant, Collect(o, &Observer::telemetry)),
        events(*participant, Collect(o, &Observer::events)),
        trial(*participant) {}
  // Waits until the agent's writers and its trial reader are matched with
  // ours (events are volatile: only matched readers get them).
  bool WaitMatched(std::chrono::milliseconds timeout) {
    return common::testing::PollUntil(
        [&] { return events.MatchedWriters() >= 1 && telemetry.MatchedWriters() >= 1 && trial.MatchedReaders() >= 1; },
        timeout);
  }
  static wire::TrialCommand Command(const std::string& trial_id, wire::TrialAction action, uint32_t seq,
                                    std::vector<std::string> robots) {
    wire::TrialCommand c;
    c.trial_id = trial_id;
    c.action = action;
    c.seq = seq;
    c.seed = 42;
    c.robot_ids = std::move(robots);
    return c;
  }

  Observer o;
  std::unique_ptr<dds::Participant> participant;
  dds::Reader<wire::AgentStatus> status;
  dds::Reader<wire::Telemetry> telemetry;
  dds::Reader<wire::RobotEvent> events;
  dds::Writer<wire::TrialCommand> trial;
};



// The same controller, seed and script in this process: its events up to
// `last_tick` and its pose at every tick to a little past it.
struct ReferenceRun {
  std::vector<controller::Event> events;
  std::map<uint64_t, wire::Pose2D> pose_at;
};

ReferenceRun RunReference(const wire::ControllerParams& params, uint64_t seed, uint64_t last_tick) {
  body::ReplayBody body(body::LoadReplayScript(kScript));
  body.OnTrialStart();
  controller::Controller reference(params, seed);
  ReferenceRun run;
  controller::WheelCommand cmd;
  for (uint64_t t = 0; t < last_tick + 200; ++t) {
    const controller::StepOutput out = reference.Step(body.Exchange(cmd));
    if (reference.tick() <= last_tick) run.events.insert(run.events.end(), out.events.begin(), out.events.end());
    run.pose_at[reference.tick()] = out.pose_odom;
    cmd = out.command;
  }
  return run;
}

// The agent's events: contiguous seq from 0, trial_start first, trial_stop
// last, the controller's events in between, identical to `expected`.
void ExpectTheControllersEvents(const std::vector<wire::RobotEvent>& events, const std::string& trial_id,
                                const std::vector<controller::Event>& expected) {
  ASSERT_GE(events.size(), 2u);
  for (size_t i = 0; i < events.size(); ++i) {
    ASSERT_EQ(events[i].seq, i) << "event lost or reordered";
    EXPECT_EQ(events[i].robot_id, "epuck-11");
    EXPECT_EQ(events[i].trial_id, trial_id);
  }
  EXPECT_EQ(events.front().kind, wire::EventKind::kTrialStart);
  EXPECT_EQ(events.back().detail, "stop");
  const size_t controller_events = events.size() - 2;
  ASSERT_GE(controller_events, 8u);  // the first two obstacles: confirm, camera, store, repel each
  ASSERT_GE(expected.size(), controller_events);
  for (size_t i = 0; i < controller_events; ++i) {
    const wire::RobotEvent& got = events[i + 1];
    const controller::Event& want = expected[i];
    EXPECT_EQ(got.kind, want.kind) << i;
    EXPECT_EQ(got.pose, want.pose_odom) << i;
    EXPECT_EQ(got.point_x_m, want.point_x_m) << i;
    EXPECT_EQ(got.point_y_m, want.point_y_m) << i;
    EXPECT_EQ(got.obstacle_kind, want.obstacle_kind) << i;
    EXPECT_EQ(got.camera_class, want.camera_class) << i;
    EXPECT_EQ(got.sensor, want.sensor) << i;
    EXPECT_EQ(got.angle_rad, want.angle_rad) << i;
  }
}

class AgentEndToEnd : public ::testing::TestWithParam<Pairing> {};

TEST_P(AgentEndToEnd, StartTelemetryEventsStop) {
  const Pairing p = GetParam();
  TestStation station(dds::ParseVendor(p.test_vendor), p.domain);
  Observer& o = station.o;

  const pid_t agent = Spawn({ROBOT_AGENT_EXE, "--id", "epuck-11", "--body", "replay", "--replay", kScript, "--dds",
                             p.agent_vendor, "--domain", std::to_string(p.domain), "--log-level", "warn"});
  ASSERT_GT(agent, 0);
  Reaper reaper{agent};

  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kIdle); }, 15s)) << "no IDLE status";
  ASSERT_TRUE(station.WaitMatched(10s));
  EXPECT_EQ(o.status.back().dds_vendor, p.agent_vendor);
  EXPECT_EQ(o.status.back().kind, wire::AgentKind::kReal);

  wire::TrialCommand start =
      TestStation::Command("e2e-" + std::to_string(p.domain), wire::TrialAction::kStart, 1, {"epuck-9", "epuck-11"});
  start.params.memory_time_s = 10.0;
  ASSERT_TRUE(station.trial.Write(start));

  // Run past the first obstacles of the script (tick ~510 and ~1010, 100 Hz).
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kRunning); }, 10s));
  ASSERT_TRUE(o.WaitFor([&] { return !o.telemetry.empty() && o.telemetry.back().tick >= 1100; }, 30s))
      << "telemetry stalled";

  wire::TrialCommand stop = start;
  stop.action = wire::TrialAction::kStop;
  stop.seq = 2;
  ASSERT_TRUE(station.trial.Write(stop));
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kFinished); }, 10s));
  ASSERT_TRUE(o.WaitFor([&] { return !o.events.empty() && o.events.back().kind == wire::EventKind::kTrialStop; }, 5s));
  // Halted: no telemetry after the stop.
  std::this_thread::sleep_for(300ms);
  size_t telemetry_after_stop;
  {
    std::lock_guard lock(o.mutex);
    telemetry_after_stop = o.telemetry.size();
  }
  std::this_thread::sleep_for(500ms);

  std::lock_guard lock(o.mutex);
  EXPECT_EQ(o.telemetry.size(), telemetry_after_stop) << "telemetry after STOP";

  const ReferenceRun reference =
      RunReference(start.params, controller::RobotSeed(42, "epuck-11"), o.telemetry.back().tick);
  ExpectTheControllersEvents(o.events, start.trial_id, reference.events);
  // Telemetry: poses equal the reference's at the same tick (best effort: most arrive).
  EXPECT_GT(o.telemetry.size(), 150u);
  for (const wire::Telemetry& t : o.telemetry) {
    ASSERT_EQ(t.pose, reference.pose_at.at(t.tick)) << "tick " << t.tick;
    ASSERT_EQ(t.trial_id, start.trial_id);
  }

  // SIGTERM: clean exit.
  EXPECT_EQ(reaper.Terminate(10s), 0);
}

// SIGINT during a trial: motors stopped, trial_stop "signal", FINISHED, exit 0.
TEST(AgentProcess, SigintMidTrialStopsCleanly) {
  TestStation station(dds::Vendor::kCycloneDds, 42);
  Observer& o = station.o;
  const pid_t agent = Spawn({ROBOT_AGENT_EXE, "--id", "epuck-3", "--body", "replay", "--body-opt", "script=" + kScript,
                             "--dds", "fastdds", "--domain", "42", "--telemetry-hz", "10", "--log-level", "warn"});
  ASSERT_GT(agent, 0);
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kIdle); }, 15s));
  ASSERT_TRUE(station.WaitMatched(10s));
  ASSERT_TRUE(station.trial.Write(TestStation::Command("sigint", wire::TrialAction::kStart, 1, {"epuck-3"})));
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kRunning); }, 10s));
  std::this_thread::sleep_for(500ms);
  kill(agent, SIGINT);
  EXPECT_EQ(WaitExit(agent, 5s), 0);  // every process ends within 5 s of a stop signal
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kFinished); }, 5s));
  std::lock_guard lock(o.mutex);
  ASSERT_FALSE(o.events.empty());
  EXPECT_EQ(o.events.back().kind, wire::EventKind::kTrialStop);
  EXPECT_EQ(o.events.back().detail, "signal");
}

// A body that cannot be made (missing script): FAULT status naming the
// problem, exit 1; a bad flag: usage error, exit non-zero, no crash.
TEST(AgentProcess, BadBodyPublishesFaultAndExits) {
  TestStation station(dds::Vendor::kFastDds, 43);
  Observer& o = station.o;
  const pid_t agent = Spawn({ROBOT_AGENT_EXE, "--id", "epuck-4", "--body", "replay", "--replay", "/nonexistent.txt",
                             "--dds", "cyclonedds", "--domain", "43", "--log-level", "off"});
  ASSERT_GT(agent, 0);
  EXPECT_EQ(WaitExit(agent, 15s), 1);
  // Transient-local status: seen even if it arrived before matching completed.
  EXPECT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kFault); }, 5s));
  {
    std::lock_guard lock(o.mutex);
    ASSERT_FALSE(o.status.empty());
    EXPECT_NE(o.status.back().message.find("/nonexistent.txt"), std::string::npos) << o.status.back().message;
  }
  const pid_t bad_flag = Spawn({ROBOT_AGENT_EXE, "--id", "x", "--body", "warp", "--dds", "cyclonedds", "--domain", "43",
                                "--log-level", "off"});
  EXPECT_GT(WaitExit(bad_flag, 15s), 0);
  const pid_t bad_vendor = Spawn({ROBOT_AGENT_EXE, "--id", "x", "--body", "replay", "--dds", "opensplice"});
  EXPECT_GT(WaitExit(bad_vendor, 15s), 0);
}

// The Pi-puck body end to end: robot_agent --body pipuck against the fake
// e-puck2 I2C endpoint (real codec, real body, camera through the real V4L2
// code on the fake device) reaches RUNNING, publishes telemetry, and on STOP
// reports FINISHED with the wheels commanded to zero; SIGTERM exits 0.
TEST(AgentProcess, PipuckBodyAgainstTheFakeEndpointRunsAndStops) {
  TestStation station(dds::Vendor::kCycloneDds, 44);
  Observer& o = station.o;
  const pid_t agent = Spawn({ROBOT_AGENT_EXE, "--id", "pipuck-5", "--body", "pipuck", "--body-opt", "i2c=fake",
                             "--body-opt", "camera=fake", "--dds", "cyclonedds", "--domain", "44", "--telemetry-hz",
                             "20", "--log-level", "warn"});
  ASSERT_GT(agent, 0);
  Reaper reaper{agent};
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kIdle); }, 15s));
  ASSERT_TRUE(station.WaitMatched(10s));
  wire::TrialCommand start = TestStation::Command("pp", wire::TrialAction::kStart, 1, {"pipuck-5"});
  start.params.odometry = wire::OdometryMode::kEncoder;  // odometry from the fake's step counters
  ASSERT_TRUE(station.trial.Write(start));
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kRunning); }, 10s));
  // WaitFor holds o.mutex while it evaluates the predicate.
  ASSERT_TRUE(o.WaitFor([&] { return o.telemetry.size() >= 10; }, 10s));
  {
    std::lock_guard lock(o.mutex);
    EXPECT_EQ(o.telemetry.back().robot_id, "pipuck-5");
    EXPECT_EQ(o.telemetry.back().trial_id, "pp");
    EXPECT_GT(o.telemetry.back().odom_distance_m, 0.0);  // steps reached the encoder odometry
  }
  ASSERT_TRUE(station.trial.Write(TestStation::Command("pp", wire::TrialAction::kStop, 2, {"pipuck-5"})));
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kFinished); }, 10s));
  EXPECT_EQ(reaper.Terminate(10s), 0);
}

INSTANTIATE_TEST_SUITE_P(Vendors, AgentEndToEnd,
                         ::testing::Values(Pairing{"cyclonedds", "fastdds", 40}, Pairing{"fastdds", "cyclonedds", 41}),
                         PairingName);

}  // namespace
}  // namespace swarm::agent
