// A remote body: a real robot_agent process (--body sim) drives a body in a
// sim_agents world over DDS (sim/body_sensors, sim/body_command). Domain 70.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.h"
#include <gtest/gtest.h>

#include "swarm_dds/dds_test_util.h"
#include "swarm_dds/participant.h"

namespace swarm::sim {
namespace {

using namespace std::chrono_literals;

// Exit code, -1 if killed by a signal, -2 if still running after 5 s.
int StopProcess(pid_t pid) {
  const common::ChildExit exit = common::StopChild(pid, SIGTERM, 5s);
  if (exit.timed_out) return -2;
  return exit.exit_code;
}

// Kills the child processes a failed assertion leaves behind.
struct Children {
  std::vector<pid_t> pids;
  ~Children() {
    for (pid_t p : pids) common::KillChild(p);
  }
};

// A world with one in-process robot and one remote body (a robot_agent
// --body sim process); `realtime`: both in the real-time remote mode (the
// world at speed 1, newest command wins) instead of lock step.
void ExpectRemoteBodyMoves(int domain, bool realtime) {
  const std::string path = ::testing::TempDir() + "sim_agents_remote_test" + std::to_string(domain) + ".yaml";
  {
    std::ofstream f(path);
    f << "trial: remote_test\n"
         "arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}\n"
         "robots:\n"
         "  - {id: local1, mode: sim, start: {x_m: 0.3, y_m: 0.3, yaw_deg: 0}}\n"
         "  - {id: remote1, mode: sim, start: {x_m: 1.0, y_m: 0.5, yaw_deg: 90}}\n"
         "stop: {duration_s: 60}\n"
         "sim: {speed: 5, seed: 4}\n";
  }
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "remote_body_test";
  auto gs = dds::Participant::Create(o);
  std::mutex mu;
  std::map<std::string, std::vector<wire::MocapPose>> mocap;
  std::map<std::string, wire::AgentStatus> status;
  std::map<std::string, size_t> telemetry;
  using dds::testing::ReadUnderLock;
  const auto mocap_reader =
      ReadUnderLock<wire::MocapPose>(*gs, mu, [&](const wire::MocapPose& m) { mocap[m.subject].push_back(m); });
  const auto status_reader =
      ReadUnderLock<wire::AgentStatus>(*gs, mu, [&](const wire::AgentStatus& s) { status[s.robot_id] = s; });
  const auto telemetry_reader =
      ReadUnderLock<wire::Telemetry>(*gs, mu, [&](const wire::Telemetry& t) { ++telemetry[t.robot_id]; });
  dds::Writer<wire::TrialCommand> trial(*gs);

  std::vector<std::string> world_args = {SIM_AGENTS_EXE, "--spec", path, "--robots", "local1", "--remote", "remote1",
                                         "--domain", std::to_string(domain), "--log-level", "warn"};
  std::vector<std::string> agent_args = {ROBOT_AGENT_EXE, "--id", "remote1", "--body", "sim",
                                         "--domain", std::to_string(domain), "--log-level", "warn"};
  if (realtime) {
    world_args.insert(world_args.end(), {"--remote-mode", "realtime", "--time-factor", "1"});
    agent_args.insert(agent_args.end(), {"--body-opt", "mode=realtime"});
  }
  const pid_t world = common::SpawnChild(world_args);
  const pid_t agent = common::SpawnChild(agent_args);
  Children children{{world, agent}};
  auto wait_for = [&](auto pred) {
    for (int k = 0; k < 2000; ++k) {
      {
        std::lock_guard l(mu);
        if (pred()) return true;
      }
      std::this_thread::sleep_for(10ms);
    }
    return false;
  };
  ASSERT_TRUE(wait_for([&] { return status.count("local1") && status.count("remote1"); }));
  wire::TrialCommand start{.trial_id = "remote_test", .action = wire::TrialAction::kStart, .seq = 1,
      .robot_ids = {"local1", "remote1"}, .seed = 4};
  trial.Write(start);
  // 3 s of trial time (0.6 s at speed 5, 3 s in real time): the remote robot's body moves.
  const bool moved = wait_for([&] {
    const auto& m = mocap["remote1"];
    if (m.size() < 300) return false;
    return std::hypot(m.back().x_m - 1.0, m.back().y_m - 0.5) > 0.05;
  });
  EXPECT_TRUE(moved);
  {
    std::lock_guard l(mu);
    EXPECT_EQ(status["remote1"].kind, wire::AgentKind::kSim);  // robot_agent with a simulated body
    EXPECT_EQ(status["remote1"].state, wire::AgentState::kRunning);
    EXPECT_GT(telemetry["remote1"], 10u);  // the agent's own telemetry
    EXPECT_GT(telemetry["local1"], 10u);
  }
  start.action = wire::TrialAction::kStop;
  start.seq = 2;
  trial.Write(start);
  EXPECT_TRUE(wait_for([&] { return status["remote1"].state == wire::AgentState::kFinished; }));
  EXPECT_EQ(StopProcess(agent), 0);
  EXPECT_EQ(StopProcess(world), 0);
}

TEST(RemoteBody, RobotAgentProcessMovesInTheWorld) { ExpectRemoteBodyMoves(70, false); }

TEST(RemoteBody, RobotAgentProcessMovesInARealTimeWorld) { ExpectRemoteBodyMoves(71, true); }

}  // namespace
}  // namespace swarm::sim
