// The swarm-gs executable as a user runs it: --help per subcommand, exit
// codes, a `swarm-gs record` killed with SIGKILL mid-trial (domain 86),
// SIGTERM ending every long-running subcommand within 5 s (domains 211-212:
// 80-99 are taken by the other ground station tests), a recording that takes
// over a trial whose ground station is gone (122) and one that resumes a
// killed recording (123).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "common/child_process.h"
#include "common/signals.h"
#include "ground_station/log/log_reader.h"
#include "ground_station/log/log_test_util.h"
#include "ground_station/log/sqlite_db.h"
#include "ground_station/orchestrator/sim_process.h"
#include "ground_station/orchestrator/trial_runner.h"
#include "swarm_dds/participant.h"

namespace swarm {
namespace {

namespace fs = std::filesystem;

// Runs swarm-gs with `args`; returns the exit code, output in *out.
int RunGs(const std::string& args, std::string* out) {
  const std::string cmd = std::string(SWARM_GS_EXE) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  out->clear();
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out->append(buf, n);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SwarmGs, EverySubcommandHasHelp) {
  std::string out;
  EXPECT_EQ(RunGs("--help", &out), 0);
  EXPECT_NE(out.find("Exit codes"), std::string::npos) << out;
  for (const char* sub : {"run", "agents", "echo", "record", "report", "sweep", "sweep merge", "sweep submit",
                          "sweep status", "sweep single-trials", "dashboard", "export", "calibrate", "keys init",
                          "keys add", "keys list", "keys revoke"}) {
    EXPECT_EQ(RunGs(std::string(sub) + " --help", &out), 0) << sub;
    EXPECT_NE(out.find("--"), std::string::npos) << sub << ": " << out;
  }
  EXPECT_EQ(RunGs("run --help", &out), 0);
  EXPECT_NE(out.find("--dds"), std::string::npos) << out;
}

TEST(SwarmGs, UsageErrorsExit2) {
  std::string out;
  EXPECT_EQ(RunGs("", &out), 2);
  EXPECT_EQ(RunGs("frobnicate", &out), 2);
  EXPECT_EQ(RunGs("run", &out), 2);
  EXPECT_EQ(RunGs("echo swarm/telemetry --dds nodds", &out), 2);
}

TEST(SwarmGs, BadSpecExits3WithFileLineKey) {
  log::testing::TempLog tmp("badspec");
  const std::string spec = (tmp.dir() / "bad.yaml").string();
  std::ofstream(spec) << "trial: t\narena: {shape: rectangle, width_m: 1, height_m: 1}\n"
                         "robots: [{id: r1, mode: auto}]\nstop: {duration_s: 10}\ncontroller: {rho: 2}\n";
  std::string out;
  EXPECT_EQ(RunGs("run " + spec, &out), 3);
  EXPECT_NE(out.find(spec + ":5:"), std::string::npos) << out;
  EXPECT_NE(out.find("controller.rho"), std::string::npos) << out;
  EXPECT_EQ(RunGs("run --check " + std::string(SWARM_SOURCE_DIR) + "/experiments/demo.yaml", &out), 0) << out;
}

TEST(SwarmGs, ReportOfAMissingOrForeignFileFails) {
  log::testing::TempLog tmp("foreign");
  const std::string f = (tmp.dir() / "x.db").string();
  std::ofstream(f) << "not a log";
  std::string out;
  EXPECT_EQ(RunGs("report " + f, &out), 1);
  EXPECT_NE(out.find("x.db"), std::string::npos) << out;
}

// A trial started elsewhere (here: this test publishing START and a fake
// agent streaming), recorded by `swarm-gs record`, which is then killed with
// SIGKILL: the log opens and holds the rows committed before the kill.
TEST(SwarmGs, SigkilledRecorderLeavesAReadableLog) {
  log::testing::TempLog tmp("gs_sigkill");
  const std::string spec = (tmp.dir() / "spec.yaml").string();
  std::ofstream(spec) << "trial: k\narena: {shape: rectangle, width_m: 1.0, height_m: 0.5}\n"
                         "robots: [{id: k1, mode: sim}]\nstop: {duration_s: 100000}\nsim: {speed: 1}\n";
  const std::string log_path = (tmp.dir() / "rec" / "log.db").string();
  orchestrator::SimProcess recorder(
      {SWARM_GS_EXE, {"record", "--domain", "86", "--out", log_path, "--log-level", "warn"}, ""});
  orchestrator::SimProcess agent({SWARM_FAKE_AGENTS_EXE,
                                  {"--spec", spec, "--robots", "k1", "--domain", "86", "--log-level", "warn"},
                                  ""});
  auto p = dds::Participant::Create({dds::Vendor::kFastDds, 86, "test-gs", ""});
  dds::Writer<wire::TrialCommand> trial(*p);
  wire::TrialCommand start;
  start.trial_id = "k-1";
  start.action = wire::TrialAction::kStart;
  start.seq = 1;
  start.robot_ids = {"k1"};
  // Transient-local: the late-joining agent still gets it.
  ASSERT_TRUE(trial.Write(start));
  // Wait until the log holds a good number of committed telemetry rows and
  // the trial row (the recorder may match the agent's telemetry before the
  // START command reaches it: under load telemetry can come first).
  int64_t seen = 0;
  bool has_trial = false;
  for (int i = 0; i < 300 && (seen < 40 || !has_trial); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!fs::exists(log_path)) continue;
    try {
      log::LogReader reader(log_path);
      seen = reader.Count("telemetry");
      has_trial = reader.Trial().has_value();
    } catch (const log::LogError&) {
    }
  }
  ASSERT_GE(seen, 40) << "the recorder never wrote telemetry";
  ASSERT_TRUE(has_trial) << "the recorder never wrote the trial row";
  ASSERT_TRUE(recorder.Running());
  ASSERT_EQ(::kill(recorder.pid(), SIGKILL), 0);
  for (int i = 0; i < 100 && recorder.Running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(recorder.exit_description(), "killed by signal 9");
  agent.Stop();

  log::LogReader reader(log_path);
  EXPECT_GE(reader.Count("telemetry"), seen);  // everything seen committed is still there
  EXPECT_GT(reader.Count("mocap"), 0);
  const auto t = reader.Trial();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->trial_id, "k-1");
  EXPECT_FALSE(t->stop_ns);
  log::Database db(log_path, log::Database::Mode::kReadOnly);
  log::Statement check = db.Prepare("PRAGMA integrity_check");
  ASSERT_TRUE(check.Step());
  EXPECT_EQ(check.ColumnText(0), "ok");
}

// --- SIGTERM while busy -----------------------------------------------------------

// Rows of `table` in the log at `path`, 0 while it cannot be read.
int64_t CountRows(const std::string& path, const std::string& table) {
  if (!fs::exists(path)) return 0;
  try {
    return log::LogReader(path).Count(table);
  } catch (const log::LogError&) {
    return 0;
  }
}

bool WaitForRows(const std::string& path, const std::string& table, int64_t rows) {
  for (int i = 0; i < 300; ++i) {
    if (CountRows(path, table) >= rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// SIGTERM, then the process must be gone within 5 s: by its orderly stop or
// by the shutdown deadline (exit 124).
common::ChildExit ExpectEndsWithin5s(pid_t pid, const std::string& output_file) {
  const auto t0 = std::chrono::steady_clock::now();
  const common::ChildExit e = common::StopChild(pid, SIGTERM, std::chrono::milliseconds(5000));
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(e.timed_out) << "still running 5 s after SIGTERM\n" << common::ReadWholeFile(output_file);
  EXPECT_LT(took_s, 5.0);
  return e;
}

void ExpectLogIntact(const std::string& path) {
  log::Database db(path, log::Database::Mode::kReadOnly);
  log::Statement check = db.Prepare("PRAGMA integrity_check");
  ASSERT_TRUE(check.Step());
  EXPECT_EQ(check.ColumnText(0), "ok");
}

// `swarm-gs run` of a sim trial as fast as it goes, for as long as it is let
// run; its log is `dir`/log.db, its output `dir`/run.out.
pid_t StartBusyRun(const fs::path& dir, int domain) {
  const std::string spec = (dir / "spec.yaml").string();
  std::ofstream(spec) << "trial: busy\narena: {shape: rectangle, width_m: 1.5, height_m: 1.0}\n"
                         "robots: [{id: b1, mode: sim}, {id: b2, mode: sim}]\nstop: {duration_s: 100000}\n"
                         "sim: {speed: max}\ndds: {vendor: fastdds, domain: "
                      << domain << "}\nlog_path: " << (dir / "log.db").string() << "\n";
  return common::SpawnChild({SWARM_GS_EXE, "run", spec, "--runs-dir", (dir / "runs").string(), "--no-figures"},
                            (dir / "run.out").string());
}

TEST(SwarmGsSigterm, RunMidTrialEndsWithin5s) {
  log::testing::TempLog tmp("gs_sigterm_run");
  const std::string out = (tmp.dir() / "run.out").string();
  const pid_t gs = StartBusyRun(tmp.dir(), 211);
  ASSERT_TRUE(WaitForRows((tmp.dir() / "log.db").string(), "telemetry", 200)) << common::ReadWholeFile(out);
  const common::ChildExit e = ExpectEndsWithin5s(gs, out);
  EXPECT_TRUE(e.exit_code == orchestrator::kExitInterrupted || e.exit_code == common::kShutdownDeadlineExitCode)
      << e.Describe() << "\n" << common::ReadWholeFile(out);
  ExpectLogIntact((tmp.dir() / "log.db").string());
}

// A recorder beside a running trial (another `swarm-gs run` on its domain).
TEST(SwarmGsSigterm, RecordWhileRecordingEndsWithin5s) {
  log::testing::TempLog tmp("gs_sigterm_record");
  const std::string log_path = (tmp.dir() / "rec" / "log.db").string();
  const std::string out = (tmp.dir() / "record.out").string();
  const pid_t rec = common::SpawnChild({SWARM_GS_EXE, "record", "--domain", "212", "--out", log_path}, out);
  const pid_t run = StartBusyRun(tmp.dir(), 212);
  const bool busy = WaitForRows(log_path, "telemetry", 200);
  const common::ChildExit e = ExpectEndsWithin5s(rec, out);
  common::StopChild(run, SIGTERM, std::chrono::milliseconds(5000));
  ASSERT_TRUE(busy) << common::ReadWholeFile(out);
  EXPECT_TRUE(e.exit_code == 0 || e.exit_code == common::kShutdownDeadlineExitCode)
      << e.Describe() << "\n" << common::ReadWholeFile(out);
  ExpectLogIntact(log_path);
}

TEST(SwarmGsSigterm, SweepWhileRunningTrialsEndsWithin5s) {
  log::testing::TempLog tmp("gs_sigterm_sweep");
  const std::string spec = (tmp.dir() / "sweep.yaml").string();
  std::ofstream(spec) << "trial: s\narena: {shape: rectangle, width_m: 1.5, height_m: 1.0}\n"
                         "robots: [{id: s1, mode: sim}, {id: s2, mode: sim}]\nmocap: {source: sim, rate_hz: 20}\n"
                         "stop: {duration_s: 3000}\nsim: {speed: max, seed: 1}\n"
                         "sweep:\n  metric: coverage\n  reps: 50\n  grid:\n    controller.rho: [0.9, 0.97]\n";
  const std::string out = (tmp.dir() / "out.txt").string();
  const pid_t sweep = common::SpawnChild(
      {SWARM_GS_EXE, "sweep", spec, "--jobs", "2", "--out", (tmp.dir() / "results").string()}, out);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_FALSE(common::PollChild(sweep)) << "the sweep ended before it could be interrupted\n"
                                         << common::ReadWholeFile(out);
  const common::ChildExit e = ExpectEndsWithin5s(sweep, out);
  EXPECT_EQ(e.signal, 0) << e.Describe() << "\n" << common::ReadWholeFile(out);
}

// A spec of one fake robot, k1, whose trial lasts `duration_s` at speed 1.
std::string WriteSpec(const fs::path& dir, double duration_s) {
  const std::string spec = (dir / "spec.yaml").string();
  std::ofstream(spec) << "trial: k\narena: {shape: rectangle, width_m: 1.0, height_m: 0.5}\n"
                         "robots: [{id: k1, mode: real}]\nstop: {duration_s: " << duration_s << "}\nsim: {speed: 1}\n";
  return spec;
}

// Polls `done` every 100 ms for up to `timeout_s`.
template <typename F>
bool Within(double timeout_s, F done) {
  for (int i = 0; i < static_cast<int>(timeout_s * 10); ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return done();
}

// How many rows of the log's events repeat a (robot_id, trial_id, seq).
int64_t RepeatedEvents(const std::string& path) {
  log::Database db(path, log::Database::Mode::kReadOnly);
  log::Statement q = db.Prepare(
      "SELECT COUNT(*) - COUNT(DISTINCT robot_id || '/' || trial_id || '/' || seq) FROM events WHERE kind <> 'AGENT_LOST'");
  return q.Step() ? q.ColumnInt(0) : -1;
}

int64_t EventsOfKind(const std::string& path, const std::string& kind) {
  log::Database db(path, log::Database::Mode::kReadOnly);
  log::Statement q = db.Prepare("SELECT COUNT(*) FROM events WHERE kind = ?");
  q.BindText(1, kind);
  return q.Step() ? q.ColumnInt(0) : -1;
}

// A fake real agent k1 on `domain` (it waits for a START).
orchestrator::SimProcessOptions RealAgentK1(const std::string& spec, const std::string& domain) {
  return {SWARM_FAKE_AGENTS_EXE,
          {"--spec", spec, "--robots", "k1", "--kind", "real", "--domain", domain, "--log-level", "warn"},
          ""};
}

// START of `trial_id` for k1, ending by itself after `duration_s`.
wire::TrialCommand StartK1(const std::string& trial_id, double duration_s) {
  wire::TrialCommand start;
  start.trial_id = trial_id;
  start.action = wire::TrialAction::kStart;
  start.seq = 1;
  start.robot_ids = {"k1"};
  start.duration_s = duration_s;
  return start;
}

// The ground station that started the trial is gone (its START with it):
// `record --spec` started afterwards learns the trial from the running
// agent, writes the trial row itself, gets the agent's earlier events
// (TRIAL_START included) once, ends when the agent's TRIAL_STOP is in, and
// the log reports.
TEST(SwarmGs, RecordWithSpecTakesOverATrialWhoseGroundStationIsGone) {
  log::testing::TempLog tmp("gs_takeover");
  const std::string spec = WriteSpec(tmp.dir(), 8.0);
  orchestrator::SimProcess agent(RealAgentK1(spec, "122"));
  {
    auto gs = dds::Participant::Create({dds::Vendor::kFastDds, 122, "dead-gs", ""});
    dds::Writer<wire::TrialCommand> trial(*gs);
    ASSERT_TRUE(trial.Write(StartK1("k-2", 8.0)));
    ASSERT_TRUE(Within(20, [&] { return trial.MatchedReaders() > 0; }));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  }  // the ground station and its transient-local START are gone
  const std::string log_path = (tmp.dir() / "takeover.db").string();
  std::string out;
  ASSERT_EQ(RunGs("record --domain 122 -o " + log_path + " --spec " + spec + " --duration 30 --log-level warn", &out), 0)
      << out;
  agent.Stop();
  log::LogReader reader(log_path);
  const auto t = reader.Trial();
  ASSERT_TRUE(t) << "no trial row; record said: " << out;
  EXPECT_EQ(t->trial_id, "k-2");
  EXPECT_EQ(t->stop_reason, "finished");
  EXPECT_EQ(t->missing_trial_stop, "");
  EXPECT_EQ(EventsOfKind(log_path, "TRIAL_START"), 1);  // sent before the recorder existed
  EXPECT_EQ(EventsOfKind(log_path, "TRIAL_STOP"), 1);
  EXPECT_EQ(RepeatedEvents(log_path), 0);
  EXPECT_EQ(RunGs("report " + log_path + " --no-figures -o " + (tmp.dir() / "report").string(), &out), 0) << out;
}

// A recording killed mid-trial, continued with `record --resume`: one log,
// one trial row with its id, every event once, the stop marked, a report.
TEST(SwarmGs, RecordResumeContinuesTheKilledRecordingsTrial) {
  log::testing::TempLog tmp("gs_resume");
  const std::string spec = WriteSpec(tmp.dir(), 6.0);
  const std::string log_path = (tmp.dir() / "rec" / "log.db").string();
  orchestrator::SimProcess first(
      {SWARM_GS_EXE, {"record", "--domain", "123", "--out", log_path, "--spec", spec, "--log-level", "warn"}, ""});
  orchestrator::SimProcess agent(RealAgentK1(spec, "123"));
  auto gs = dds::Participant::Create({dds::Vendor::kFastDds, 123, "gs", ""});
  dds::Writer<wire::TrialCommand> trial(*gs);
  ASSERT_TRUE(trial.Write(StartK1("k-3", 6.0)));
  // Killed once the log holds the trial row and the first event.
  ASSERT_TRUE(Within(30, [&] {
    if (!fs::exists(log_path)) return false;
    try {
      log::LogReader r(log_path);
      return r.Trial().has_value() && r.Count("events") >= 1;  // its TRIAL_START
    } catch (const log::LogError&) {
      return false;
    }
  })) << "the first recording never logged the trial and its first events";
  ASSERT_EQ(::kill(first.pid(), SIGKILL), 0);
  ASSERT_TRUE(Within(5, [&] { return !first.Running(); }));
  std::string out;
  ASSERT_EQ(RunGs("record --resume --domain 123 -o " + log_path + " --spec " + spec + " --duration 30 --log-level warn",
                  &out),
            0)
      << out;
  agent.Stop();
  log::LogReader reader(log_path);
  EXPECT_EQ(reader.Count("trial"), 1);
  const auto t = reader.Trial();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->trial_id, "k-3");
  EXPECT_EQ(t->stop_reason, "finished") << out;
  EXPECT_TRUE(t->start_ns);
  EXPECT_EQ(RepeatedEvents(log_path), 0);
  EXPECT_EQ(EventsOfKind(log_path, "TRIAL_START"), 1);
  EXPECT_EQ(EventsOfKind(log_path, "TRIAL_STOP"), 1);
  EXPECT_EQ(RunGs("report " + log_path + " --no-figures", &out), 0) << out;
  // A log that is not there cannot be resumed; one that is there is not overwritten.
  EXPECT_EQ(RunGs("record --resume -o " + (tmp.dir() / "none.db").string(), &out), 1);
  EXPECT_NE(out.find("nothing to resume"), std::string::npos) << out;
  EXPECT_EQ(RunGs("record --domain 123 -o " + log_path, &out), 1);
  EXPECT_NE(out.find("--resume continues it"), std::string::npos) << out;
}

}  // namespace
}  // namespace swarm
