// DDS mode: SimNode on loopback (domains 60-69), the sim_agents executable.
#include "sim_agents/dds_node.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "common/child_process.h"
#include <gtest/gtest.h>

#include "sim_agents/batch.h"
#include "swarm_dds/dds_test_util.h"
#include "sim_agents/test_util.h"

namespace swarm::sim {
namespace {

using namespace std::chrono_literals;

std::unique_ptr<dds::Participant> Join(int domain, dds::Vendor vendor = dds::Vendor::kFastDds,
                                       bool write_batching = false) {
  dds::ParticipantOptions o;
  o.vendor = vendor;
  o.domain_id = domain;
  o.name = "sim_agents_test";
  o.write_batching = write_batching;
  return dds::Participant::Create(o);
}

// What a ground station sees: every topic the sim writes.
struct Observer {
  explicit Observer(dds::Participant& p) : trial(p) {
    using dds::testing::ReadUnderLock;
    mocap_reader =
        ReadUnderLock<wire::MocapPose>(p, mu, [this](const wire::MocapPose& m) { mocap[{m.subject, m.frame}] = m; });
    event_reader =
        ReadUnderLock<wire::RobotEvent>(p, mu, [this](const wire::RobotEvent& e) { events[e.robot_id].push_back(e); });
    status_reader =
        ReadUnderLock<wire::AgentStatus>(p, mu, [this](const wire::AgentStatus& s) { status[s.robot_id] = s; });
    telemetry_reader =
        ReadUnderLock<wire::Telemetry>(p, mu, [this](const wire::Telemetry& t) { telemetry[t.robot_id].push_back(t); });
    virtual_ir_reader = ReadUnderLock<wire::VirtualProximity>(
        p, mu, [this](const wire::VirtualProximity& v) { virtual_ir.push_back(v); });
  }
  // Waits until `pred()` (under the lock) or the timeout.
  template <typename F>
  bool WaitFor(F pred, std::chrono::milliseconds timeout = 20000ms) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard l(mu);
        if (pred()) return true;
      }
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }
  bool AllInState(const std::vector<std::string>& ids, wire::AgentState state) {
    for (const auto& id : ids) {
      auto it = status.find(id);
      if (it == status.end() || it->second.state != state) return false;
    }
    return true;
  }

  std::mutex mu;
  std::map<std::pair<std::string, uint64_t>, wire::MocapPose> mocap;
  std::map<std::string, std::vector<wire::RobotEvent>> events;
  std::map<std::string, wire::AgentStatus> status;
  std::map<std::string, std::vector<wire::Telemetry>> telemetry;
  std::vector<wire::VirtualProximity> virtual_ir;
  dds::Writer<wire::TrialCommand> trial;
  std::unique_ptr<dds::Reader<wire::MocapPose>> mocap_reader;
  std::unique_ptr<dds::Reader<wire::RobotEvent>> event_reader;
  std::unique_ptr<dds::Reader<wire::AgentStatus>> status_reader;
  std::unique_ptr<dds::Reader<wire::Telemetry>> telemetry_reader;
  std::unique_ptr<dds::Reader<wire::VirtualProximity>> virtual_ir_reader;
};

wire::TrialCommand Command(const SimSpec& spec, wire::TrialAction action, uint32_t seq, double duration_s) {
  wire::TrialCommand c = BatchCommand(spec, action);
  c.seq = seq;
  c.duration_s = duration_s;
  return c;
}

SimSpec ThreeRobots() {
  SimSpec spec;
  spec.trial_id = "equal";
  spec.seed = 7;
  testing::PlaceGrid(spec, 3, 0.4);
  return spec;
}

std::vector<std::string> Ids(const SimSpec& spec) {
  std::vector<std::string> ids;
  for (const auto& r : spec.robots) ids.push_back(r.id);
  return ids;
}

// One code path: the trajectories a DDS-mode trial publishes are, bit for
// bit, those of the same spec and seed in batch mode.
// The trial run through a SimNode on `sim_vendor` (with or without write
// batching), observed by a Fast DDS participant, equals batch mode.
void ExpectDdsModeEqualsBatchMode(int domain, dds::Vendor sim_vendor, bool write_batching) {
  SimSpec spec = ThreeRobots();
  spec.duration_s = 5.0;
  std::map<std::pair<std::string, uint64_t>, wire::MocapPose> batch_mocap;
  std::map<std::string, std::vector<wire::RobotEvent>> batch_events;
  BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) { batch_mocap[{m.subject, m.frame}] = m; };
  cb.on_event = [&](const wire::RobotEvent& e) { batch_events[e.robot_id].push_back(e); };
  RunBatch(spec, cb);
  ASSERT_EQ(batch_mocap.size(), 3u * 500u);

  auto gs = Join(domain);
  auto simp = Join(domain, sim_vendor, write_batching);
  Observer obs(*gs);
  SimNodeOptions options;
  options.time_factor = 4.0;  // paced, so little best-effort mocap is dropped on a loaded machine
  SimNode node(*simp, spec, options);
  std::atomic<bool> stop{false};
  std::thread runner([&] { node.Run([&] { return stop.load(); }); });
  const auto ids = Ids(spec);
  ASSERT_TRUE(obs.WaitFor([&] { return obs.AllInState(ids, wire::AgentState::kIdle); }));
  obs.trial.Write(Command(spec, wire::TrialAction::kStart, 1, 5.0));
  ASSERT_TRUE(obs.WaitFor([&] { return obs.AllInState(ids, wire::AgentState::kFinished); }));
  std::this_thread::sleep_for(200ms);
  stop = true;
  runner.join();

  std::lock_guard l(obs.mu);
  size_t matched = 0;
  for (const auto& [key, m] : obs.mocap) {
    const auto it = batch_mocap.find(key);
    if (it == batch_mocap.end()) {
      EXPECT_EQ(key.second, 500u) << key.first;  // DDS runs the tick at t = duration too
      continue;
    }
    ++matched;
    EXPECT_EQ(m.x_m, it->second.x_m) << key.first << " frame " << key.second;
    EXPECT_EQ(m.y_m, it->second.y_m);
    EXPECT_EQ(m.qz, it->second.qz);
    EXPECT_EQ(m.t_ns, it->second.t_ns);
  }
  // Best effort: a starved reader thread may lose some; every frame received is bit-equal.
  EXPECT_GT(matched, batch_mocap.size() / 2);
  // Events are reliable: every controller event of batch mode, identical.
  for (const auto& id : ids) {
    const auto& d = obs.events[id];
    const auto& b = batch_events[id];
    size_t k = 0;
    for (; k < b.size() && b[k].kind != wire::EventKind::kTrialStop; ++k) {
      ASSERT_LT(k, d.size());
      EXPECT_EQ(d[k].kind, b[k].kind) << id << " #" << k;
      EXPECT_EQ(d[k].t_ns, b[k].t_ns);
      EXPECT_EQ(d[k].point_x_m, b[k].point_x_m);
      EXPECT_EQ(d[k].pose, b[k].pose);
    }
    EXPECT_GT(k, 0u);
    ASSERT_FALSE(d.empty());
    EXPECT_EQ(d.back().kind, wire::EventKind::kTrialStop);
    EXPECT_EQ(obs.status[id].kind, wire::AgentKind::kSim);
    EXPECT_EQ(obs.status[id].dds_vendor, dds::VendorName(sim_vendor));
  }
}

TEST(DdsNode, BatchAndDdsModesGiveEqualTrajectories) { ExpectDdsModeEqualsBatchMode(60, dds::Vendor::kFastDds, false); }

// As the sim_agents executable runs: a tick's samples batched, one flush per
// tick; nothing reordered or changed, every reliable event there.
TEST(DdsNode, WriteBatchingCycloneNodeGivesTheSameTrial) {
  ExpectDdsModeEqualsBatchMode(64, dds::Vendor::kCycloneDds, true);
}
TEST(DdsNode, WriteBatchingFastDdsNodeGivesTheSameTrial) {
  ExpectDdsModeEqualsBatchMode(65, dds::Vendor::kFastDds, true);
}

// A second START restarts the world: the same trial again, same trajectory.
TEST(DdsNode, StopThenStartReplaysTheTrial) {
  SimSpec spec = ThreeRobots();
  auto gs = Join(61);
  auto simp = Join(61, dds::Vendor::kCycloneDds);  // and across vendors
  Observer obs(*gs);
  SimNodeOptions options;
  options.time_factor = 0.0;  // as fast as possible
  SimNode node(*simp, spec, options);
  std::atomic<bool> stop{false};
  std::thread runner([&] { node.Run([&] { return stop.load(); }); });
  const auto ids = Ids(spec);
  ASSERT_TRUE(obs.WaitFor([&] { return obs.AllInState(ids, wire::AgentState::kIdle); }));
  std::vector<std::vector<wire::RobotEvent>> runs;
  for (int run = 0; run < 2; ++run) {
    wire::TrialCommand start = Command(spec, wire::TrialAction::kStart, 1, 2.0);
    start.trial_id = "replay" + std::to_string(run);
    {
      std::lock_guard l(obs.mu);
      obs.events.clear();
    }
    obs.trial.Write(start);
    ASSERT_TRUE(obs.WaitFor([&] {
      const auto it = obs.events.find(ids[0]);
      return it != obs.events.end() && !it->second.empty() && it->second.back().kind == wire::EventKind::kTrialStop;
    }));
    std::lock_guard l(obs.mu);
    runs.push_back(obs.events[ids[0]]);
  }
  stop = true;
  runner.join();
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (size_t k = 0; k < runs[0].size(); ++k) {
    EXPECT_EQ(runs[0][k].kind, runs[1][k].kind);
    EXPECT_EQ(runs[0][k].t_ns, runs[1][k].t_ns);
    EXPECT_EQ(runs[0][k].pose, runs[1][k].pose);
  }
  EXPECT_EQ(node.trials_started(), 2u);
}

// Mixed trial: a real robot, seen through mocap, is an obstacle for the sim
// robot and gets the IR the sim robot causes on its sensors.
TEST(DdsNode, MixedTrialRealRobotGetsVirtualIr) {
  SimSpec spec;
  spec.robots.push_back(testing::Robot("sim1", 0.5, 0.5, 0.0));
  RobotSpec real = testing::Robot("real1", 0, 0, 0);
  real.body = BodyKind::kReal;
  real.mocap_subject = "real1_markers";
  spec.robots.push_back(real);
  spec.trial_id = "mixed";
  auto gs = Join(62);
  auto simp = Join(62);
  Observer obs(*gs);
  dds::Writer<wire::MocapPose> vicon(*gs);
  SimNodeOptions options;
  options.time_factor = 1.0;
  SimNode node(*simp, spec, options);
  std::atomic<bool> stop{false};
  std::thread runner([&] { node.Run([&] { return stop.load(); }); });
  ASSERT_TRUE(obs.WaitFor([&] { return obs.AllInState({"sim1"}, wire::AgentState::kIdle); }));
  obs.trial.Write(Command(spec, wire::TrialAction::kStart, 1, 0.0));
  // The real robot stands 2 cm in front of the sim robot, facing it.
  wire::MocapPose m;
  m.subject = "real1_markers";
  m.x_m = 0.5 + 0.07 + 0.02;
  m.y_m = 0.5;
  m.z_m = 0.05;  // marks the samples of this "Vicon" (the sim writes z = 0)
  m.qz = 1.0;    // yaw = pi
  m.qw = 0.0;
  bool seen = false;
  for (int k = 0; k < 400 && !seen; ++k) {
    m.frame = k;
    vicon.Write(m);
    std::this_thread::sleep_for(5ms);
    std::lock_guard l(obs.mu);
    for (const auto& v : obs.virtual_ir) {
      if (v.robot_id == "real1" && v.ir[0] > 200 && v.ir[7] > 200) seen = true;
    }
  }
  EXPECT_TRUE(seen);
  {
    // No truth is published for the real robot (that is the Vicon's job).
    std::lock_guard l(obs.mu);
    for (const auto& [key, pose] : obs.mocap) {
      if (key.first == "real1_markers") {
        EXPECT_EQ(pose.z_m, 0.05) << "frame " << key.second;
      }
    }
  }
  obs.trial.Write(Command(spec, wire::TrialAction::kStop, 2, 0.0));
  EXPECT_TRUE(obs.WaitFor([&] { return obs.AllInState({"sim1"}, wire::AgentState::kFinished); }));
  stop = true;
  runner.join();
}

#ifdef SIM_AGENTS_EXE
// `text` written to the test's temporary folder as `name`; returns the path.
std::string WriteTestFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The executable: a trial spec file, START / STOP from a ground station,
// SIGTERM ends it cleanly.
TEST(DdsNode, ExecutableServesATrialFromASpecFile) {
  const std::string path = WriteTestFile("sim_agents_exe_test.yaml",
                                           "trial: exe_test\n"
                                           "arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}\n"
                                           "robots:\n"
                                           "  - {id: s1, mode: sim, start: {x_m: 0.3, y_m: 0.3, yaw_deg: 0}}\n"
                                           "  - {id: s2, mode: sim, start: {x_m: 1.0, y_m: 0.6, yaw_deg: 90}}\n"
                                           "mocap: {source: sim, rate_hz: 50}\n"
                                           "stop: {duration_s: 60}\n"
                                           "sim: {time_factor: 20, seed: 3}\n");
  auto gs = Join(63);
  Observer obs(*gs);
  const pid_t pid = fork();
  if (pid == 0) {
    execl(SIM_AGENTS_EXE, SIM_AGENTS_EXE, "--spec", path.c_str(), "--domain", "63", "--time-factor", "max",
          "--log-level", "warn", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(obs.WaitFor([&] { return obs.AllInState({"s1", "s2"}, wire::AgentState::kIdle); }));
  wire::TrialCommand start{.trial_id = "exe_test", .action = wire::TrialAction::kStart, .seq = 1,
      .robot_ids = {"s1", "s2"}, .seed = 3};
  obs.trial.Write(start);
  // Mocap is best effort: at --time-factor max a loaded machine drops some frames,
  // so the test asks for ten of s1's, not particular ones.
  auto s1_mocap_frames = [&] {
    size_t n = 0;
    for (auto it = obs.mocap.lower_bound({"s1", 0}); it != obs.mocap.end() && it->first.first == "s1"; ++it) ++n;
    return n;
  };
  EXPECT_TRUE(obs.WaitFor([&] {
    return obs.telemetry["s1"].size() > 20 && obs.telemetry["s2"].size() > 20 && s1_mocap_frames() >= 10;
  }));
  start.action = wire::TrialAction::kStop;
  start.seq = 2;
  obs.trial.Write(start);
  EXPECT_TRUE(obs.WaitFor([&] { return obs.AllInState({"s1", "s2"}, wire::AgentState::kFinished); }));
  const common::ChildExit exit = common::StopChild(pid, SIGTERM, 5s);
  EXPECT_EQ(exit.ShellCode(), 0) << exit.Describe();
  {
    // s1's first frame received is where the spec put it, give or take what
    // it can have driven since (0.1 m/s, 50 Hz frames of trial time).
    std::lock_guard l(obs.mu);
    const auto first = obs.mocap.lower_bound({"s1", 0});
    ASSERT_TRUE(first != obs.mocap.end() && first->first.first == "s1");
    const double t_s = static_cast<double>(first->first.second) / 50.0;
    EXPECT_NEAR(first->second.x_m, 0.3, 0.1 * t_s + 1e-9) << "frame " << first->first.second;
    EXPECT_NEAR(first->second.y_m, 0.3, 0.1 * t_s + 1e-9) << "frame " << first->first.second;
  }
}

// SIGTERM in the middle of a trial at full speed (every writer busy, the
// events writer's history full of samples the reader has not acknowledged
// yet): the process ends within 5 s.
TEST(DdsNode, ExecutableEndsWithin5sOfSigtermMidTrial) {
  const std::string path = WriteTestFile("sim_agents_sigterm_test.yaml",
                                           "trial: sigterm_test\n"
                                           "arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}\n"
                                           "robots:\n"
                                           "  - {id: t1, mode: sim}\n  - {id: t2, mode: sim}\n  - {id: t3, mode: sim}\n"
                                           "mocap: {source: sim, rate_hz: 100}\n"
                                           "stop: {duration_s: 100000}\n"
                                           "sim: {time_factor: 20, seed: 4}\n");
  auto gs = Join(66);
  Observer obs(*gs);
  const std::string out = ::testing::TempDir() + "sim_agents_sigterm_test.out";
  const pid_t pid = common::SpawnChild(
      {SIM_AGENTS_EXE, "--spec", path, "--domain", "66", "--time-factor", "max", "--log-level", "info"}, out);
  ASSERT_TRUE(obs.WaitFor([&] { return obs.AllInState({"t1", "t2", "t3"}, wire::AgentState::kIdle); }))
      << common::ReadWholeFile(out);
  wire::TrialCommand start{.trial_id = "sigterm_test", .action = wire::TrialAction::kStart, .seq = 1,
      .robot_ids = {"t1", "t2", "t3"}, .seed = 4};
  obs.trial.Write(start);
  EXPECT_TRUE(obs.WaitFor([&] { return obs.telemetry["t1"].size() > 200; })) << common::ReadWholeFile(out);
  const auto t0 = std::chrono::steady_clock::now();
  const common::ChildExit exit = common::StopChild(pid, SIGTERM, 5s);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_FALSE(exit.timed_out) << common::ReadWholeFile(out);
  EXPECT_EQ(exit.ShellCode(), 0) << exit.Describe() << "\n" << common::ReadWholeFile(out);
}

TEST(DdsNode, ExecutableRejectsABadSpecNamingTheKey) {
  const std::string path = WriteTestFile(
      "sim_agents_bad.yaml", "trial: bad\narena: {shape: rectangle, width_m: -1, height_m: 1.0}\nrobots: [{id: a, mode: sim}]\n");
  const std::string cmd = std::string(SIM_AGENTS_EXE) + " --spec " + path + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  const int rc = pclose(p);
  EXPECT_EQ(WEXITSTATUS(rc), 2) << out;
  EXPECT_NE(out.find("width_m"), std::string::npos) << out;
}
#endif

}  // namespace
}  // namespace swarm::sim
