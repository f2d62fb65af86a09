// on_robot_lost end to end, with real processes over DDS on loopback: the
// ground station (RunTrial), sim_agents, and robot_agent --body sim processes
// standing in for real robots (their bodies in a sim_agents world the test
// runs: the "arena"). One robot agent is SIGKILLed mid-trial. Domains 92-99.
#include "ground_station/orchestrator/trial_runner.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "common/clock.h"
#include "ground_station/orchestrator/resume_state.h"
#include "ground_station/log/log_reader.h"
#include "ground_station/log/log_test_util.h"
#include "ground_station/log/sqlite_db.h"
#include "ground_station/orchestrator/sim_process.h"
#include "ground_station/recorder/recorder.h"
#include "spec/spec_loader.h"
#include "robot_agent/controller/controller.h"

#if defined(SWARM_SIM_AGENTS_EXE) && defined(ROBOT_AGENT_EXE)

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string Spec(const std::string& vendor, int domain, const std::string& policy, const std::string& robots,
                 double duration_s) {
  return "trial: lost\n"
         "arena: {shape: rectangle, width_m: 0.6, height_m: 0.5}\n"
         "robots:\n" + robots +
         "stop: {duration_s: " + std::to_string(duration_s) + "}\n"
         "sim: {speed: 1, seed: 7}\n"
         "on_robot_lost: " + policy + "\n"
         "dds: {vendor: " + vendor + ", domain: " + std::to_string(domain) + "}\n"
         "discovery_timeout_s: 20\n";
}

const char* const kTwoReal =
    "  - {id: a, mode: real, start: {x_m: 0.15, y_m: 0.25, yaw_deg: 0}}\n"
    "  - {id: b, mode: real, start: {x_m: 0.45, y_m: 0.25, yaw_deg: 180}}\n";

// A trial run on its own thread, the processes around it, and its log.
class LostRobotRun {
 public:
  LostRobotRun(const std::string& name, const std::string& spec_text) : tmp_(name) {
    spec_file_ = (tmp_.dir() / "spec.yaml").string();
    std::ofstream(spec_file_) << spec_text;
    options_.spec = spec::LoadTrialSpec(spec_file_);
    options_.runs_dir = (tmp_.dir() / "runs").string();
    options_.trial_id = name;
    options_.sim_agents_exe = SWARM_SIM_AGENTS_EXE;
    options_.figures = false;
    options_.log_level = "warn";
    log_path_ = (fs::path(options_.runs_dir) / name / "log.db").string();
  }
  ~LostRobotRun() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  std::vector<std::string> DdsArgs() const {
    return {"--dds", options_.spec.dds.vendor, "--domain", std::to_string(options_.spec.dds.domain), "--log-level",
            "warn"};
  }
  // The arena: the bodies of the robot agents, simulated, with their truth.
  void StartArena(const std::string& remote) {
    std::vector<std::string> args = {"--spec", spec_file_, "--remote", remote, "--speed", "1"};
    for (const auto& a : DdsArgs()) args.push_back(a);
    arena_ = std::make_unique<SimProcess>(SimProcessOptions{SWARM_SIM_AGENTS_EXE, args, ""});
  }
  void StartAgent(const std::string& id) {
    std::vector<std::string> args = {"--id", id, "--body", "sim"};
    for (const auto& a : DdsArgs()) args.push_back(a);
    agents_[id] = std::make_unique<SimProcess>(SimProcessOptions{ROBOT_AGENT_EXE, args, ""});
  }
  void Go() {
    thread_ = std::thread([this] { result_ = RunTrial(options_, [this] { return stop_.load(); }); done_ = true; });
  }
  // Waits (<= timeout_s) until `sql` (one integer) on the growing log is >= n.
  bool WaitForCount(const std::string& sql, int64_t n, double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline && !done_) {
      if (fs::exists(log_path_)) {
        try {
          log::Database db(log_path_, log::Database::Mode::kReadOnly);
          log::Statement q = db.Prepare(sql);
          if (q.Step() && q.ColumnInt(0) >= n) return true;
        } catch (const std::exception&) {
          // not created yet
        }
      }
      std::this_thread::sleep_for(100ms);
    }
    return false;
  }
  int64_t Kill(const std::string& id) {
    const int64_t now = common::RealtimeNowNs();
    ::kill(agents_.at(id)->pid(), SIGKILL);
    return now;
  }
  RunResult Finish(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!done_ && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(100ms);
    stop_ = true;  // a run past its deadline is interrupted (and the test fails on its stop reason)
    thread_.join();
    for (auto& [id, a] : agents_) a->Stop(2.0);
    if (arena_) arena_->Stop(2.0);
    return result_;
  }
  const std::string& log_path() const { return log_path_; }
  const RunOptions& options() const { return options_; }

 private:
  log::testing::TempLog tmp_;
  std::string spec_file_;
  std::string log_path_;
  RunOptions options_;
  std::unique_ptr<SimProcess> arena_;
  std::map<std::string, std::unique_ptr<SimProcess>> agents_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  RunResult result_;
};

// "memory=[[x,y,"ROBOT",1,c],...]" of a hand-over's TRIAL_START detail.
std::vector<controller::MemoryPoint> MemoryOfDetail(const std::string& detail) {
  const size_t at = detail.find("memory=");
  if (at == std::string::npos) return {};
  const size_t end = detail.find(' ', at);
  const YAML::Node list = YAML::Load(detail.substr(at + 7, end == std::string::npos ? end : end - at - 7));
  std::vector<controller::MemoryPoint> out;
  for (const auto& p : list) {
    controller::MemoryPoint m;
    m.x_m = p[0].as<double>();
    m.y_m = p[1].as<double>();
    m.kind = p[2].as<std::string>() == "ROBOT" ? wire::ObstacleKind::kRobot : wire::ObstacleKind::kBoundary;
    m.escaped = p[3].as<int>() != 0;
    m.countdown_ticks = p[4].as<int64_t>();
    out.push_back(m);
  }
  return out;
}

const char* const kRobotAHasMemory = "SELECT COALESCE(MAX(memory_size),0) FROM telemetry WHERE robot_id='a'";

// One scenario end to end (~85 lines): start, kill, hand-over and the checks
// on the log, each step on the state the one before left.
void ExpectReplaced(const std::string& vendor, int domain) {
  LostRobotRun run("replace_" + vendor, Spec(vendor, domain, "replace", kTwoReal, 25.0));
  run.StartArena("a,b");
  run.StartAgent("a");
  run.StartAgent("b");
  run.Go();
  // Kill a once it remembers something (if it does within 20 s) and has run a few seconds.
  run.WaitForCount(kRobotAHasMemory, 1, 20.0);
  ASSERT_TRUE(run.WaitForCount("SELECT COUNT(*) FROM telemetry WHERE robot_id='a'", 120, 30.0));
  const int64_t kill_ns = run.Kill("a");
  const RunResult r = run.Finish(90.0);
  ASSERT_EQ(r.exit_code, kExitOk) << r.message;
  EXPECT_EQ(r.stop_reason, "duration");

  log::LogReader reader(r.log_path);
  const log::RobotHistory h = reader.ReadRobotHistory("a", "a");
  const analysis::EventSample* handover = nullptr;
  const analysis::EventSample* resumed = nullptr;
  for (const auto& e : h.events) {
    if (e.kind == wire::EventKind::kHandover && !handover) handover = &e;
    if (e.kind == wire::EventKind::kTrialStart && e.detail.find("handover") != std::string::npos) resumed = &e;
  }
  ASSERT_NE(handover, nullptr) << "no HANDOVER event for a";
  ASSERT_NE(resumed, nullptr) << "the stand-in's TRIAL_START (hand-over) is not in the log";
  EXPECT_NE(handover->detail.find("\"subject_after\":\"a.standin\""), std::string::npos) << handover->detail;

  // What the robot remembered when it died, from its own events and telemetry.
  std::vector<analysis::EventSample> before;
  for (const auto& e : h.events) {
    if (e.recv_ns <= kill_ns + 50'000'000 && !wire::WrittenByGroundStation(e.kind)) before.push_back(e);
  }
  const auto odom = reader.OdomSince(0).rows;
  std::optional<analysis::OdomSample> last_before, first_after;
  for (const auto& o : odom) {
    if (o.robot_id != "a") continue;
    if (o.recv_ns <= kill_ns + 50'000'000) last_before = o;
    if (o.recv_ns > kill_ns + 50'000'000 && !first_after) first_after = o;  // only the stand-in publishes now
  }
  ASSERT_TRUE(last_before);
  ASSERT_TRUE(first_after) << "the robot id stopped publishing";
  const int64_t memory_ticks = controller::Controller(run.options().spec.controller, 0).collision_memory().memory_ticks();
  const auto expected = ResumeFromLog(before, last_before, memory_ticks);
  ASSERT_TRUE(expected);
  const std::vector<controller::MemoryPoint> memory = MemoryOfDetail(resumed->detail);
  ASSERT_EQ(memory.size(), expected->controller.memory.size()) << resumed->detail;
  for (size_t i = 0; i < memory.size(); ++i) {
    EXPECT_EQ(memory[i].x_m, expected->controller.memory[i].x_m) << i;  // bit for bit, its own frame
    EXPECT_EQ(memory[i].y_m, expected->controller.memory[i].y_m) << i;
    EXPECT_EQ(memory[i].kind, expected->controller.memory[i].kind) << i;
    EXPECT_EQ(memory[i].escaped, expected->controller.memory[i].escaped) << i;
  }
  // From its last pose, in its own frame.
  char pose[128];
  std::snprintf(pose, sizeof pose, "pose_odom=[%.17g,%.17g,%.17g]", last_before->x_m, last_before->y_m,
                last_before->yaw_rad);
  EXPECT_NE(resumed->detail.find(pose), std::string::npos) << resumed->detail << " vs " << pose;
  // The robot id publishes again, from the stand-in. How soon is measured by
  // `./swarm bench handover` (about 2 s); the bound here only says "after the
  // loss, not at the end of the trial", so that a loaded machine cannot fail it.
  const double gap_s = (first_after->recv_ns - kill_ns) * 1e-9;
  std::printf("[ handover ] %s: kill -> stand-in telemetry %.2f s, %zu points\n", vendor.c_str(), gap_s,
              memory.size());
  EXPECT_LE(gap_s, 10.0);
  EXPECT_GT(first_after->t_ns, last_before->t_ns);  // its clock goes on
  // The agents' kinds over time: a at START, then the stand-in.
  log::Database db(r.log_path, log::Database::Mode::kReadOnly);
  log::Statement k = db.Prepare("SELECT kind,mocap_subject,reason FROM agent_kinds WHERE robot_id='a' ORDER BY id");
  ASSERT_TRUE(k.Step());
  EXPECT_EQ(k.ColumnText(1), "a");
  EXPECT_EQ(k.ColumnText(2), "start");
  ASSERT_TRUE(k.Step());
  EXPECT_EQ(k.ColumnText(0), "SIM");
  EXPECT_EQ(k.ColumnText(1), "a.standin");
  EXPECT_EQ(k.ColumnText(2), "agent lost");
  // The stand-in's truth: it starts where the dead body is, and moves.
  log::Statement t = db.Prepare("SELECT COUNT(*), MIN(x_m), MAX(x_m) FROM mocap WHERE subject='a.standin'");
  ASSERT_TRUE(t.Step());
  EXPECT_GT(t.ColumnInt(0), 100);
  EXPECT_GT(t.ColumnDouble(2) - t.ColumnDouble(1), 0.01);
  // Coverage keeps rising after the hand-over.
  log::Statement c = db.Prepare(
      "SELECT MIN(coverage), MAX(coverage) FROM coverage WHERE source='live' AND recv_ns > " +
      std::to_string(handover->recv_ns));
  ASSERT_TRUE(c.Step());
  EXPECT_GT(c.ColumnDouble(1), c.ColumnDouble(0));
}

TEST(StandIn, LostAgentIsReplacedFastDds) { ExpectReplaced("fastdds", 92); }
TEST(StandIn, LostAgentIsReplacedCycloneDds) { ExpectReplaced("cyclonedds", 93); }

void ExpectPolicy(const std::string& vendor, int domain, const std::string& policy) {
  LostRobotRun run(policy + "_" + vendor, Spec(vendor, domain, policy, kTwoReal, 15.0));
  run.StartArena("a,b");
  run.StartAgent("a");
  run.StartAgent("b");
  run.Go();
  ASSERT_TRUE(run.WaitForCount("SELECT COUNT(*) FROM telemetry WHERE robot_id='a'", 60, 30.0));
  const int64_t kill_ns = run.Kill("a");
  const RunResult r = run.Finish(60.0);
  log::Database db(r.log_path, log::Database::Mode::kReadOnly);
  auto count = [&](const std::string& sql) {
    log::Statement q = db.Prepare(sql);
    return q.Step() ? q.ColumnInt(0) : -1;
  };
  EXPECT_EQ(count("SELECT COUNT(*) FROM events WHERE kind='HANDOVER'"), 0);
  EXPECT_GE(count("SELECT COUNT(*) FROM events WHERE kind='AGENT_LOST' AND robot_id='a'"), 1);
  // Nothing publishes for a once it is dead (50 ms of samples in flight).
  EXPECT_EQ(count("SELECT COUNT(*) FROM telemetry WHERE robot_id='a' AND recv_ns > " +
                  std::to_string(kill_ns + 200'000'000)),
            0);
  if (policy == "continue") {
    ASSERT_EQ(r.exit_code, kExitOk) << r.message;
    EXPECT_EQ(r.stop_reason, "duration");
    EXPECT_GT(count("SELECT COUNT(*) FROM telemetry WHERE robot_id='b' AND recv_ns > " +
                    std::to_string(kill_ns + 3'000'000'000)),
              0);  // b goes on
  } else {
    EXPECT_EQ(r.exit_code, kExitAborted) << r.message;
    EXPECT_EQ(r.stop_reason, "agent_lost");
    log::LogReader reader(r.log_path);
    EXPECT_LT((*reader.Trial()->stop_ns - kill_ns) * 1e-9, 5.0);  // ended at the loss, not the duration
  }
}

TEST(StandIn, ContinueGoesOnWithoutTheRobotFastDds) { ExpectPolicy("fastdds", 94, "continue"); }
TEST(StandIn, ContinueGoesOnWithoutTheRobotCycloneDds) { ExpectPolicy("cyclonedds", 95, "continue"); }
TEST(StandIn, AbortEndsTheTrialFastDds) { ExpectPolicy("fastdds", 96, "abort"); }
TEST(StandIn, AbortEndsTheTrialCycloneDds) { ExpectPolicy("cyclonedds", 97, "abort"); }

// The trial's own sim_agents killed: a new one takes its robots over.
void ExpectSimRestart(const std::string& vendor, int domain) {
  LostRobotRun run("restart_" + vendor,
                   Spec(vendor, domain, "replace",
                        "  - {id: s1, mode: sim, start: {x_m: 0.15, y_m: 0.25, yaw_deg: 0}}\n"
                        "  - {id: s2, mode: sim, start: {x_m: 0.45, y_m: 0.25, yaw_deg: 180}}\n",
                        20.0));
  run.Go();
  ASSERT_TRUE(run.WaitForCount("SELECT COUNT(*) FROM telemetry WHERE robot_id='s1'", 80, 30.0));
  // The ground station's sim_agents: the process whose command line has this run's spec and no --join.
  pid_t sim = -1;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::ifstream f(entry.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (cmd.find(SWARM_SIM_AGENTS_EXE) == 0 && cmd.find("restart_" + vendor) != std::string::npos &&
        cmd.find("--join") == std::string::npos) {
      sim = static_cast<pid_t>(std::stol(entry.path().filename().string()));
    }
  }
  ASSERT_GT(sim, 0) << "the trial's sim_agents was not found";
  const int64_t kill_ns = common::RealtimeNowNs();
  ::kill(sim, SIGKILL);
  const RunResult r = run.Finish(60.0);
  ASSERT_EQ(r.exit_code, kExitOk) << r.message;
  EXPECT_TRUE(r.stop_reason == "duration" || r.stop_reason == "finished") << r.stop_reason;
  log::Database db(r.log_path, log::Database::Mode::kReadOnly);
  auto count = [&](const std::string& sql) {
    log::Statement q = db.Prepare(sql);
    return q.Step() ? q.ColumnInt(0) : -1;
  };
  EXPECT_EQ(count("SELECT COUNT(*) FROM agent_kinds WHERE reason='sim_agents died'"), 2);
  for (const char* id : {"s1", "s2"}) {
    EXPECT_GT(count(std::string("SELECT COUNT(*) FROM telemetry WHERE robot_id='") + id + "' AND recv_ns > " +
                    std::to_string(kill_ns + 3'000'000'000)),
              10)
        << id << " does not go on after the restart";
  }
}

TEST(StandIn, KilledSimAgentsIsRestartedFastDds) { ExpectSimRestart("fastdds", 98); }
TEST(StandIn, KilledSimAgentsIsRestartedCycloneDds) { ExpectSimRestart("cyclonedds", 99); }

}  // namespace
}  // namespace swarm::orchestrator

#endif
