// End-to-end orchestration on loopback with real DDS participants. The sim
// stand-ins are gs_fake_agents (a scripted world with sim_agents' command
// line), so these tests check the ground station, not the simulator.
// Domains 80-91 and 121.
#include "ground_station/orchestrator/trial_runner.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>

#include "ground_station/log/log_reader.h"
#include "ground_station/log/log_test_util.h"
#include "ground_station/log/sqlite_db.h"
#include "ground_station/orchestrator/sim_process.h"
#include "spec/spec_loader.h"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

std::string SpecText(const std::string& vendor, int domain, const std::string& robots, const std::string& stop,
                     double discovery_s = 1.0) {
  return "trial: e2e\n"
         "arena: {shape: rectangle, width_m: 0.5, height_m: 0.4}\n"
         "robots:\n" +
         robots + "stop: " + stop +
         "\n"
         "sim: {speed: 50, seed: 3}\n"
         "dds: {vendor: " +
         vendor + ", domain: " + std::to_string(domain) +
         "}\n"
         "discovery_timeout_s: " +
         std::to_string(discovery_s) + "\n";
}

struct TrialFixture {
  log::testing::TempLog tmp;
  RunOptions options;
  explicit TrialFixture(const std::string& name, const std::string& spec_text) : tmp(name) {
    const std::string spec_file = (tmp.dir() / "spec.yaml").string();
    std::ofstream(spec_file) << spec_text;
    options.spec = spec::LoadTrialSpec(spec_file);
    options.runs_dir = (tmp.dir() / "runs").string();
    options.trial_id = name;
    options.sim_agents_exe = SWARM_FAKE_AGENTS_EXE;
    options.figures = false;  // the report's PNGs are the report tests' business
    options.log_level = "warn";
  }
  RunResult Go(std::function<bool()> stop = [] { return false; }) { return RunTrial(options, stop); }
  // A fake agent outside the ground station's control (a "real" robot).
  std::unique_ptr<SimProcess> Agent(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"--spec", (tmp.dir() / "spec.yaml").string(), "--dds", options.spec.dds.vendor,
                                     "--domain", std::to_string(options.spec.dds.domain), "--log-level", "warn"};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<SimProcess>(SimProcessOptions{SWARM_FAKE_AGENTS_EXE, args, ""});
  }
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void ExpectCompleteSimTrial(const std::string& vendor, int domain) {
  TrialFixture run("e2e_" + vendor,
          SpecText(vendor, domain, "  - {id: r1, mode: auto}\n  - {id: r2, mode: sim}\n",
                   "{coverage: 0.8, duration_s: 300}", 0.5));
  const RunResult r = run.Go();
  ASSERT_EQ(r.exit_code, kExitOk) << r.message;
  EXPECT_EQ(r.stop_reason, "coverage");
  // The log: every topic, the trial's commands, both robots simulated.
  log::LogReader reader(r.log_path);
  const auto trial = reader.Trial();
  ASSERT_TRUE(trial);
  EXPECT_EQ(trial->trial_id, r.trial_id);
  ASSERT_TRUE(trial->start_ns && trial->stop_ns);
  EXPECT_EQ(trial->stop_reason, "coverage");
  EXPECT_GT(reader.Count("telemetry"), 20);
  EXPECT_GT(reader.Count("mocap"), 100);
  EXPECT_GT(reader.Count("events"), 2);
  EXPECT_EQ(reader.Count("commands"), 3);  // PREPARE, START, STOP
  const auto agents = reader.Agents();
  ASSERT_EQ(agents.size(), 2u);
  for (const auto& a : agents) {
    EXPECT_EQ(a.info.kind, wire::AgentKind::kSim);
    EXPECT_EQ(a.info.dds_vendor, vendor);
  }
  EXPECT_FALSE(reader.Coverage("live").empty());
  EXPECT_FALSE(reader.Coverage("report").empty());
  // The report: summary.json with the fixed keys; alignment finds the fake's
  // 1.2 odometry scale.
  const std::string summary = Slurp(fs::path(r.run_dir) / "summary.json");
  for (const char* key : {"\"t95_s\"", "\"coverage_final\"", "\"arena\"", "\"robots\"", "\"scale\"",
                          "\"extent_ratio_x\"", "\"ate_rmse_m\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << " in " << summary;
  }
  EXPECT_TRUE(fs::exists(fs::path(r.run_dir) / "report.html"));
  log::Database db(r.log_path, log::Database::Mode::kReadOnly);
  log::Statement q = db.Prepare("SELECT robot_id, scale FROM alignment WHERE source='report' ORDER BY robot_id");
  int rows = 0;
  while (q.Step()) {
    ++rows;
    EXPECT_NEAR(q.ColumnDouble(1), 1.2, 0.05) << q.ColumnText(0);
  }
  EXPECT_EQ(rows, 2);
  log::Statement cov = db.Prepare("SELECT value FROM metrics WHERE name='coverage_final'");
  ASSERT_TRUE(cov.Step());
  EXPECT_GE(cov.ColumnDouble(0), 0.75);
}

TEST(TrialRunner, SimTrialEndToEndFastDds) { ExpectCompleteSimTrial("fastdds", 80); }
TEST(TrialRunner, SimTrialEndToEndCycloneDds) { ExpectCompleteSimTrial("cyclonedds", 81); }

#ifdef SWARM_SIM_AGENTS_EXE
// The real simulator standing in for two robots, both vendors: a short trial
// at 10x, recorded and reported. (At `max` the sim outruns a loaded machine:
// best-effort mocap is dropped until too few truth/odometry pairs are left to
// fit a robot's scale, as the demo test below found too.)
void ExpectRealSimAgentsTrial(const std::string& vendor, int domain) {
  const std::string spec_text =
      "trial: sim\n"
      "arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}\n"
      "robots:\n  - {id: e1, mode: auto}\n  - {id: e2, mode: sim}\n"
      "stop: {duration_s: 60}\n"
      "sim: {time_factor: 10, seed: 5}\n"
      "dds: {vendor: " + vendor + ", domain: " + std::to_string(domain) + "}\n"
      "discovery_timeout_s: 0.5\n";
  TrialFixture run("realsim_" + vendor, spec_text);
  run.options.sim_agents_exe = SWARM_SIM_AGENTS_EXE;
  const RunResult r = run.Go();
  ASSERT_EQ(r.exit_code, kExitOk) << r.message << "\n" << Slurp(fs::path(r.run_dir) / "sim_agents.log");
  EXPECT_TRUE(r.stop_reason == "duration" || r.stop_reason == "finished") << r.stop_reason;
  log::LogReader reader(r.log_path);
  EXPECT_GT(reader.Count("telemetry"), 100);
  EXPECT_GT(reader.Count("mocap"), 1000);
  EXPECT_EQ(reader.Count("commands"), 3);
  const auto agents = reader.Agents();
  ASSERT_EQ(agents.size(), 2u);
  for (const auto& a : agents) EXPECT_EQ(a.info.kind, wire::AgentKind::kSim);
  EXPECT_TRUE(fs::exists(fs::path(r.run_dir) / "summary.json"));
  log::Database db(r.log_path, log::Database::Mode::kReadOnly);
  log::Statement q = db.Prepare("SELECT COUNT(*) FROM alignment WHERE source='report' AND scale IS NOT NULL");
  ASSERT_TRUE(q.Step());
  EXPECT_EQ(q.ColumnInt(0), 2);
}

TEST(TrialRunner, RealSimAgentsFastDds) { ExpectRealSimAgentsTrial("fastdds", 88); }
TEST(TrialRunner, RealSimAgentsCycloneDds) { ExpectRealSimAgentsTrial("cyclonedds", 89); }

// experiments/demo.yaml as ./swarm demo runs it (sim at full speed here):
// it stops on coverage of the coverable area, and the report's T95 is before
// the stop and well within the 15-minute cap.
void ExpectDemoStopsAtT95(const std::string& vendor, int domain) {
  std::string text = Slurp(fs::path(SWARM_SOURCE_DIR) / "experiments/demo.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  // The demo as users run it (speed: 20): at `speed: max` the sim outruns a
  // loaded machine, best-effort mocap is dropped and the measured coverage
  // falls short of T95 (Fast DDS lost ~2/3 of the samples at load 14).
  replace("vendor: fastdds", "vendor: " + vendor);
  replace("domain: 0", "domain: " + std::to_string(domain));
  replace("discovery_timeout_s: 3", "discovery_timeout_s: 0.5");
  TrialFixture run("demo_" + vendor, text);
  run.options.sim_agents_exe = SWARM_SIM_AGENTS_EXE;
  run.options.figures = false;
  const RunResult r = run.Go();
  ASSERT_EQ(r.exit_code, kExitOk) << r.message << "\n" << Slurp(fs::path(r.run_dir) / "sim_agents.log");
  ASSERT_EQ(r.stop_reason, "coverage");
  log::Database db(r.log_path, log::Database::Mode::kReadOnly);
  log::Statement q = db.Prepare("SELECT value FROM metrics WHERE name='t95_s'");
  ASSERT_TRUE(q.Step());
  const double t95_s = q.ColumnDouble(0);
  log::Statement d = db.Prepare("SELECT value FROM metrics WHERE name='duration_s'");
  ASSERT_TRUE(d.Step());
  EXPECT_GT(t95_s, 60.0);
  EXPECT_LE(t95_s, d.ColumnDouble(0));
  EXPECT_LT(d.ColumnDouble(0), 900.0);
  const std::string summary = Slurp(fs::path(r.run_dir) / "summary.json");
  EXPECT_NE(summary.find("\"coverage_whole_final\""), std::string::npos);
  // Every surface gives the same T95: the log's metrics, summary.json, report.html.
  const size_t at = summary.find("\"t95_s\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(summary.substr(at + 8)), t95_s, 1e-9);
  char row[96];
  std::snprintf(row, sizeof row, "<td>T95 (s since START)</td><td>%.1f</td>", t95_s);
  EXPECT_NE(Slurp(fs::path(r.run_dir) / "report.html").find(row), std::string::npos) << row;
  // The live monitor stopped on the same definition: its last row reached the stop value.
  log::Statement live = db.Prepare("SELECT coverage FROM coverage WHERE source='live' ORDER BY id DESC LIMIT 1");
  ASSERT_TRUE(live.Step());
  EXPECT_GE(live.ColumnDouble(0), 0.95);
}

TEST(TrialRunner, DemoStopsAtT95FastDds) { ExpectDemoStopsAtT95("fastdds", 90); }
TEST(TrialRunner, DemoStopsAtT95CycloneDds) { ExpectDemoStopsAtT95("cyclonedds", 91); }
#endif

TEST(TrialRunner, MissingRealSlotIsRefused) {
  TrialFixture run("refuse_real", SpecText("fastdds", 82, "  - {id: r1, mode: real}\n", "{duration_s: 10}", 0.5));
  const RunResult r = run.Go();
  EXPECT_EQ(r.exit_code, kExitAgents);
  EXPECT_NE(r.message.find("'r1' is 'real' but no agent claimed it"), std::string::npos) << r.message;
  log::LogReader reader(r.log_path);
  EXPECT_EQ(reader.Trial()->stop_reason, "refused");
  EXPECT_EQ(reader.Count("commands"), 0);  // nothing was started
}

TEST(TrialRunner, AutoSlotTakesALiveAgentAndSimulatesTheRest) {
  TrialFixture run("auto_mix", SpecText("cyclonedds", 83, "  - {id: r1, mode: auto}\n  - {id: r2, mode: auto}\n",
                               "{duration_s: 20}", 5.0));
  auto real = run.Agent({"--robots", "r1", "--kind", "real", "--host", "epuck-r1"});
  const RunResult r = run.Go();
  ASSERT_EQ(r.exit_code, kExitOk) << r.message;
  EXPECT_TRUE(r.stop_reason == "duration" || r.stop_reason == "finished") << r.stop_reason;
  log::LogReader reader(r.log_path);
  const auto agents = reader.Agents();
  ASSERT_EQ(agents.size(), 2u);
  EXPECT_EQ(agents[0].info.kind, wire::AgentKind::kReal);
  EXPECT_EQ(agents[0].host, "epuck-r1");
  EXPECT_EQ(agents[1].info.kind, wire::AgentKind::kSim);
  // The sim stand-in was started for r2 only.
  EXPECT_NE(Slurp(fs::path(r.run_dir) / "spec.yaml").find("r2"), std::string::npos);
}

// Two agents claiming r1, from hosts host_a and host_b: the trial is refused
// naming the id; returns the refusal's message.
std::string RefusedDuplicateClaim(const std::string& name, int domain, const std::string& host_a,
                                  const std::string& host_b) {
  TrialFixture run(name, SpecText("fastdds", domain, "  - {id: r1, mode: auto}\n", "{duration_s: 10}", 10.0));
  auto a = run.Agent({"--robots", "r1", "--kind", "real", "--host", host_a});
  auto b = run.Agent({"--robots", "r1", "--kind", "real", "--host", host_b});
  // Both agents up before the ground station looks (process start-up is
  // slow on a loaded machine); the runner also listens 1 s past the claim.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const RunResult r = run.Go();
  EXPECT_EQ(r.exit_code, kExitAgents);
  EXPECT_NE(r.message.find("two agents claim robot id 'r1'"), std::string::npos) << r.message;
  return r.message;
}

TEST(TrialRunner, TwoAgentsClaimingOneIdAreRefused) { RefusedDuplicateClaim("duplicate", 84, "epuck-a", "epuck-b"); }

// Two processes that say the same about themselves (one host name, kind and
// vendor: two copies started by mistake, or two containers) differ in their
// instance id, and are refused too.
TEST(TrialRunner, TwoProcessesOnOneHostClaimingOneIdAreRefused) {
  const std::string message = RefusedDuplicateClaim("duplicate_host", 121, "epuck-a", "epuck-a");
  EXPECT_NE(message.find("instance"), std::string::npos) << message;
}

TEST(TrialRunner, LostAgentIsLoggedAndCtrlCStopsAndReports) {
  // continue: the fake world cannot take a robot over (on_robot_lost replace: stand_in_test.cpp).
  TrialFixture run("lost", SpecText("fastdds", 85, "  - {id: r1, mode: auto}\n  - {id: r2, mode: sim}\n",
                                    "{duration_s: 100000}", 5.0) +
                               "on_robot_lost: continue\n");
  // r1's agent dies (abort) 0.5 s after START: its liveliness lease expires.
  auto dying = run.Agent({"--robots", "r1", "--kind", "real", "--host", "epuck-r1", "--die-after", "0.5"});
  const auto begin = std::chrono::steady_clock::now();
  // "Ctrl-C" once the loss must have been seen (START + 0.5 s + 1 s lease).
  const RunResult r =
      run.Go([&] { return std::chrono::steady_clock::now() - begin > std::chrono::seconds(9); });
  EXPECT_EQ(r.exit_code, kExitInterrupted) << r.message;
  EXPECT_EQ(r.stop_reason, "interrupted");
  log::LogReader reader(r.log_path);
  bool lost = false;
  for (const auto& e : reader.EventsSince(0).rows) lost = lost || (e.kind == wire::EventKind::kAgentLost && e.robot_id == "r1");
  EXPECT_TRUE(lost);
  EXPECT_TRUE(fs::exists(fs::path(r.run_dir) / "summary.json"));
  EXPECT_EQ(reader.Trial()->stop_reason, "interrupted");
}

}  // namespace
}  // namespace swarm::orchestrator
