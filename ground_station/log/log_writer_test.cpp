#include "ground_station/log/log_writer.h"

#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ground_station/log/log_reader.h"
#include "common/child_process.h"
#include "ground_station/log/log_test_util.h"
#include "ground_station/log/sqlite_db.h"
#include "spec/spec_loader.h"

namespace swarm::log {
namespace {

using testing::MakeMocap;
using testing::MakeTelemetry;
using testing::TempLog;

TEST(LogWriter, CreatesTheSchemaInWalModeWithItsVersion) {
  TempLog tmp("schema");
  { LogWriter writer({tmp.path()}); }
  Database db(tmp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(db.UserVersion(), kSchemaVersion);
  Statement q = db.Prepare("PRAGMA journal_mode");
  ASSERT_TRUE(q.Step());
  EXPECT_EQ(q.ColumnText(0), "wal");
  // The fixed tables and columns of docs/design.md section 8 ("The log") exist.
  for (const char* sql : {"SELECT robot_id, seq, t_ns, recv_ns, x_m, y_m, yaw_rad, fsm_state FROM telemetry",
                          "SELECT subject, frame, t_ns, recv_ns, x_m, y_m, z_m, yaw_rad, occluded FROM mocap",
                          "SELECT robot_id, seq, t_ns, recv_ns, kind FROM events",
                          "SELECT robot_id, kind, dds_vendor, mocap_subject FROM agents",
                          "SELECT trial_id, spec_text, params_json, start_ns, stop_ns FROM trial",
                          "SELECT name, value FROM trial_params", "SELECT action FROM commands",
                          "SELECT t_s, coverage FROM coverage", "SELECT scale, ate_rmse_m FROM alignment",
                          "SELECT name, value FROM metrics", "SELECT topic, malformed FROM recorder_stats"}) {
    EXPECT_NO_THROW(db.Prepare(sql)) << sql;
  }
}

wire::AgentStatus StatusOf(const std::string& robot, uint64_t instance_id) {
  wire::AgentStatus s;
  s.robot_id = robot;
  s.dds_vendor = "fastdds";
  s.host = "h";
  s.instance_id = instance_id;
  return s;
}

// Trial t-1 with one real robot, r1, whose status carries `instance_id`.
void WriteOneRobotTrial(LogWriter& writer, uint64_t instance_id) {
  const spec::TrialSpec spec = spec::ParseTrialSpec(
      "trial: t\narena: {shape: rectangle, width_m: 1, height_m: 1}\nrobots: [{id: r1, mode: real}]\n"
      "stop: {duration_s: 10}\n");
  writer.WriteTrial(spec::TrialInfoFromSpec(spec, "t-1"), 1);
  writer.Append(StatusOf("r1", instance_id), {10, 5});
}

// Version 3: the agent's instance id in status and agents, the robots whose
// TRIAL_STOP never came in trial.
TEST(LogWriter, RecordsInstanceIdsAndMissingTrialStops) {
  TempLog tmp("v2");
  {
    LogWriter writer({tmp.path()});
    WriteOneRobotTrial(writer, 0x7000'0000'0000'00a1ULL);
    writer.MarkMissingTrialStops({"r2", "r3"});
  }
  LogReader reader(tmp.path());
  EXPECT_EQ(reader.schema_version(), kSchemaVersion);
  const auto agents = reader.Agents();
  ASSERT_EQ(agents.size(), 1u);
  EXPECT_EQ(agents[0].instance_id, 0x7000'0000'0000'00a1ULL);
  EXPECT_EQ(reader.Trial()->missing_trial_stop, "r2,r3");
}

// A version-1 log (made here from a current one by dropping the version-3
// columns and agent_kinds) is read as it is, and a recorder continuing it adds the columns.
TEST(LogWriter, AVersion1LogIsReadAndUpgradedWhenContinued) {
  TempLog tmp("v1");
  {
    LogWriter writer({tmp.path()});
    WriteOneRobotTrial(writer, 0);
  }
  {
    Database db(tmp.path(), Database::Mode::kReadWriteCreate);
    db.Exec("ALTER TABLE status DROP COLUMN instance_id; ALTER TABLE agents DROP COLUMN instance_id;"
            "ALTER TABLE trial DROP COLUMN missing_trial_stop; DROP TABLE agent_kinds; PRAGMA user_version=1");
  }
  {
    LogReader old_log(tmp.path());
    EXPECT_EQ(old_log.schema_version(), 1);
    ASSERT_EQ(old_log.Agents().size(), 1u);
    EXPECT_EQ(old_log.Agents()[0].instance_id, 0u);
    ASSERT_TRUE(old_log.Trial());
    EXPECT_EQ(old_log.Trial()->trial_id, "t-1");
    EXPECT_EQ(old_log.Trial()->missing_trial_stop, "");
  }
  {
    LogWriter writer({tmp.path()});
    writer.Append(StatusOf("r1", 0x42), {20, 6});
  }
  LogReader reader(tmp.path());
  EXPECT_EQ(reader.schema_version(), kSchemaVersion);
  EXPECT_EQ(reader.Count("status"), 2);
  EXPECT_EQ(reader.Agents()[0].instance_id, 0x42u);
}

TEST(LogWriter, ReopeningAnExistingLogKeepsItsRows) {
  TempLog tmp("reopen");
  {
    LogWriter writer({tmp.path()});
    writer.Append(MakeTelemetry("r1", 1), {10, 5});
  }
  {
    LogWriter writer({tmp.path()});
    writer.Append(MakeTelemetry("r1", 2), {20, 6});
  }
  LogReader reader(tmp.path());
  EXPECT_EQ(reader.Count("telemetry"), 2);
}

// Every table in one test, on purpose: the rows go into one log together, as a
// trial writes them, and each is read back beside the others (~100 lines).
TEST(LogWriter, RoundTripsEveryTopic) {
  TempLog tmp("roundtrip");
  const spec::TrialSpec spec = spec::LoadTrialSpec(std::string(SWARM_SOURCE_DIR) + "/experiments/demo.yaml");
  {
    LogWriter writer({tmp.path()});
    writer.WriteTrial(spec::TrialInfoFromSpec(spec, "demo-1"), 1000);
    writer.WriteSlot("epuck1", spec::SlotMode::kAuto, "epuck1");
    writer.MarkStart(2000);
    writer.Append(MakeTelemetry("epuck1", 7), {3000, 2999});
    writer.Append(MakeMocap("epuck1", 42), {3001, 2998});
    const wire::RobotEvent e{.robot_id = "epuck1", .seq = 3, .t_ns = 123, .kind = wire::EventKind::kPointStored,
                             .pose = {0.1, 0.2, 0.3}, .point_x_m = 0.15, .point_y_m = 0.25,
                             .obstacle_kind = wire::ObstacleKind::kRobot, .camera_class = wire::CameraClass::kNeither,
                             .sensor = 6, .angle_rad = -1.0, .detail = "it's \"quoted\""};
    writer.Append(e, {3002, 0});
    wire::AgentStatus st;
    st.robot_id = "epuck1";
    st.kind = wire::AgentKind::kSim;
    st.state = wire::AgentState::kRunning;
    st.dds_vendor = "cyclonedds";
    st.mocap_subject = "other";  // the spec's subject wins
    writer.Append(st, {3003, 0});
    wire::TrialCommand cmd;
    cmd.trial_id = "demo-1";
    cmd.action = wire::TrialAction::kStart;
    cmd.robot_ids = {"epuck1", "epuck2"};
    writer.Append(cmd, {3004, 0});
    writer.WriteCoverage("live", 1.5, 0.25, 3005);
    writer.WriteAlignment({"epuck1", "report", 1.5, 1.4, 1.6, 0.01, 0.02, 100}, 3006);
    writer.WriteMetric("t95_s", "", 400.0, 3007);
    writer.WriteAgentLost("epuck2", 5'000'000'000, 3008, "lease expired");
    writer.MarkStop(4000, "coverage");
  }
  LogReader reader(tmp.path());
  const auto trial = reader.Trial();
  ASSERT_TRUE(trial);
  EXPECT_EQ(trial->trial_id, "demo-1");
  EXPECT_EQ(trial->spec_text, spec.text);
  EXPECT_EQ(*trial->start_ns, 2000);
  EXPECT_EQ(*trial->stop_ns, 4000);
  EXPECT_EQ(trial->stop_reason, "coverage");
  EXPECT_DOUBLE_EQ(trial->x_max_m, 1.5);
  EXPECT_DOUBLE_EQ(*trial->stop_coverage, 0.95);
  EXPECT_NE(trial->params_json.find("\"memory_time_s\":120"), std::string::npos);
  EXPECT_EQ(reader.Count("trial_params"), 35);  // one row per ControllerParams field

  const analysis::ArenaPolygon arena = reader.Arena();
  ASSERT_EQ(arena.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(arena.vertices[2].x_m, 1.5);

  const auto odom = reader.OdomSince(0).rows;
  ASSERT_EQ(odom.size(), 1u);
  EXPECT_EQ(odom[0].robot_id, "epuck1");
  EXPECT_EQ(odom[0].seq, 7u);
  EXPECT_EQ(odom[0].t_ns, 70'000'000);
  EXPECT_EQ(odom[0].recv_ns, 3000);
  EXPECT_DOUBLE_EQ(odom[0].x_m, 0.007);
  EXPECT_EQ(odom[0].fsm_state, wire::FsmState::kMoving);

  const auto truth = reader.TruthSince(0).rows;
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_EQ(truth[0].frame, 42u);
  EXPECT_NEAR(truth[0].yaw_rad, 0.5, 1e-12);
  EXPECT_FALSE(truth[0].occluded);

  const auto events = reader.EventsSince(0).rows;
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, wire::EventKind::kPointStored);
  EXPECT_EQ(events[0].obstacle_kind, wire::ObstacleKind::kRobot);
  EXPECT_EQ(events[0].camera_class, wire::CameraClass::kNeither);
  EXPECT_EQ(events[0].sensor, 6);
  EXPECT_DOUBLE_EQ(events[0].point_y_m, 0.25);
  EXPECT_EQ(events[0].detail, "it's \"quoted\"");
  EXPECT_EQ(events[1].kind, wire::EventKind::kAgentLost);
  EXPECT_EQ(events[1].robot_id, "epuck2");
  EXPECT_EQ(events[1].detail, "lease expired");

  const auto agents = reader.Agents();
  ASSERT_EQ(agents.size(), 2u);
  EXPECT_EQ(agents[0].info.robot_id, "epuck1");
  EXPECT_EQ(agents[0].info.kind, wire::AgentKind::kSim);
  EXPECT_EQ(agents[0].info.dds_vendor, "cyclonedds");
  EXPECT_EQ(agents[0].info.mocap_subject, "epuck1");
  EXPECT_EQ(agents[0].slot, "auto");
  EXPECT_EQ(agents[0].state, "RUNNING");
  EXPECT_EQ(agents[1].state, "LOST");

  EXPECT_EQ(reader.Count("commands"), 1);
  EXPECT_EQ(reader.Count("status"), 1);
  const auto coverage = reader.Coverage("live");
  ASSERT_EQ(coverage.size(), 1u);
  EXPECT_DOUBLE_EQ(coverage[0].coverage, 0.25);
  EXPECT_EQ(reader.Count("alignment"), 1);
  EXPECT_EQ(reader.Count("metrics"), 1);

  const analysis::TrialData data = reader.ReadTrialData();
  EXPECT_EQ(data.start_recv_ns, 2000);
  EXPECT_EQ(data.odom.size(), 1u);
  EXPECT_EQ(data.truth.size(), 1u);
  EXPECT_EQ(data.agents.size(), 2u);
}

// One topic's recorder_stats counters.
void ExpectCounts(const TopicStats& t, int64_t received, int64_t written, int64_t malformed) {
  EXPECT_EQ(t.received, received);
  EXPECT_EQ(t.written, written);
  EXPECT_EQ(t.malformed, malformed);
}

TEST(LogWriter, MalformedSamplesAreCountedNotWritten) {
  TempLog tmp("malformed");
  WriterStats stats;
  {
    LogWriter writer({tmp.path()});
    writer.Append(MakeTelemetry("r1", 1), {1, 0});
    wire::Telemetry no_id = MakeTelemetry("", 2);
    writer.Append(no_id, {2, 0});
    wire::Telemetry nan_pose = MakeTelemetry("r1", 3);
    nan_pose.pose.x_m = std::numeric_limits<double>::quiet_NaN();
    writer.Append(nan_pose, {3, 0});
    wire::Telemetry bad_enum = MakeTelemetry("r1", 4);
    bad_enum.fsm_state = static_cast<wire::FsmState>(77);
    writer.Append(bad_enum, {4, 0});
    wire::MocapPose zero_quat = MakeMocap("r1", 1);
    zero_quat.qz = zero_quat.qw = 0.0;
    writer.Append(zero_quat, {5, 0});
    wire::MocapPose occluded = MakeMocap("r1", 2);
    occluded.occluded = true;
    occluded.x_m = std::numeric_limits<double>::infinity();
    writer.Append(occluded, {6, 0});  // occluded frames may carry garbage: kept, pose zeroed
    wire::RobotEvent bad_event;
    bad_event.robot_id = "r1";
    bad_event.kind = static_cast<wire::EventKind>(-1);
    writer.Append(bad_event, {7, 0});
    writer.Flush();
    stats = writer.stats();
  }
  ExpectCounts(stats.telemetry, 4, 1, 3);
  ExpectCounts(stats.mocap, 2, 1, 1);
  ExpectCounts(stats.events, 1, 0, 1);
  LogReader reader(tmp.path());
  EXPECT_EQ(reader.Count("telemetry"), 1);
  const auto truth = reader.TruthSince(0).rows;
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_TRUE(truth[0].occluded);
  EXPECT_EQ(truth[0].x_m, 0.0);
  EXPECT_EQ(reader.Count("events"), 0);
  Database db(tmp.path(), Database::Mode::kReadOnly);
  Statement q = db.Prepare("SELECT received, written, malformed FROM recorder_stats WHERE topic='swarm/telemetry'");
  ASSERT_TRUE(q.Step());
  EXPECT_EQ(q.ColumnInt(0), 4);
  EXPECT_EQ(q.ColumnInt(1), 1);
  EXPECT_EQ(q.ColumnInt(2), 3);
}

TEST(LogWriter, BatchesManyRowsIntoFewTransactions) {
  TempLog tmp("batching");
  LogWriterOptions options{tmp.path()};
  options.max_commit_interval_ns = 50'000'000;
  WriterStats stats;
  {
    LogWriter writer(options);
    for (uint32_t i = 0; i < 20000; ++i) writer.Append(MakeTelemetry(testing::Id("r", i % 5), i), {i, 0});
    writer.Flush();
    stats = writer.stats();
  }
  EXPECT_EQ(stats.telemetry.written, 20000);
  // One transaction per row would be 20000 commits; batching makes it a handful.
  EXPECT_LT(stats.commits, 200);
  EXPECT_GE(stats.commits, 1);
  LogReader reader(tmp.path());
  EXPECT_EQ(reader.Count("telemetry"), 20000);
}

// A backlog (rows queued while a commit ran) is written in several
// transactions, each ending once it has run (70 % of) max_commit_interval_ns:
// with a 1 ns interval a transaction ends at its first clock check (every
// 256 rows).
// Without the split the whole backlog would be one transaction (2 commits).
TEST(LogWriter, SplitsABacklogIntoTransactionsOfAtMostTheInterval) {
  TempLog tmp("backlog");
  LogWriterOptions options{tmp.path()};
  options.max_commit_interval_ns = 1;
  std::mutex mutex;
  std::condition_variable cv;
  bool in_first_commit = false, release = false;
  options.on_commit = [&](int64_t) {
    std::unique_lock<std::mutex> lock(mutex);
    if (in_first_commit) return;
    in_first_commit = true;  // hold the writer thread while the backlog builds
    cv.notify_all();
    cv.wait(lock, [&] { return release; });
  };
  constexpr uint32_t kBacklog = 10000;
  WriterStats stats;
  {
    LogWriter writer(options);
    writer.Append(MakeTelemetry("r1", 0), {1, 0});
    {
      std::unique_lock<std::mutex> lock(mutex);
      cv.wait(lock, [&] { return in_first_commit; });
    }
    for (uint32_t i = 1; i <= kBacklog; ++i) writer.Append(MakeTelemetry("r1", i), {i, 0});
    {
      std::lock_guard<std::mutex> lock(mutex);
      release = true;
    }
    cv.notify_all();
    writer.Flush();
    stats = writer.stats();
  }
  EXPECT_EQ(stats.telemetry.written, kBacklog + 1);
  EXPECT_GE(stats.commits, 1 + static_cast<int64_t>(kBacklog / 256));
  LogReader reader(tmp.path());
  EXPECT_EQ(reader.Count("telemetry"), kBacklog + 1);
}

// Telemetry and mocap go 32 rows to one INSERT; a row SQLite refuses (here a
// trigger stands in for any constraint) must cost only that row, inside a
// full 32-row statement as well as in the single-row remainder.
TEST(LogWriter, ARowSqliteRefusesInAMultiRowInsertCostsOnlyThatRow) {
  TempLog tmp("multirow");
  { LogWriter writer({tmp.path()}); }
  {
    Database db(tmp.path(), Database::Mode::kReadWriteCreate);
    db.Exec("CREATE TRIGGER refuse_t BEFORE INSERT ON telemetry WHEN NEW.seq IN (40, 97) "
            "BEGIN SELECT RAISE(ABORT, 'refused'); END");
    db.Exec("CREATE TRIGGER refuse_m BEFORE INSERT ON mocap WHEN NEW.frame = 5 "
            "BEGIN SELECT RAISE(ABORT, 'refused'); END");
  }
  WriterStats stats;
  {
    LogWriter writer({tmp.path()});
    for (uint32_t i = 0; i < 100; ++i) {
      writer.Append(MakeTelemetry("r1", i), {i, 0});
      writer.Append(MakeMocap("s1", i), {i, 0});
    }
    writer.Flush();
    stats = writer.stats();
  }
  ExpectCounts(stats.telemetry, 100, 98, 2);
  ExpectCounts(stats.mocap, 100, 99, 1);
  Database db(tmp.path(), Database::Mode::kReadOnly);
  std::vector<int64_t> seqs;
  Statement q = db.Prepare("SELECT seq FROM telemetry ORDER BY id");
  while (q.Step()) seqs.push_back(q.ColumnInt(0));
  std::vector<int64_t> expected;
  for (int64_t i = 0; i < 100; ++i) {
    if (i != 40 && i != 97) expected.push_back(i);
  }
  EXPECT_EQ(seqs, expected);  // arrival order kept, nothing duplicated
  Statement m = db.Prepare("SELECT COUNT(*), SUM(frame = 5) FROM mocap");
  ASSERT_TRUE(m.Step());
  EXPECT_EQ(m.ColumnInt(0), 99);
  EXPECT_EQ(m.ColumnInt(1), 0);
}

TEST(LogWriter, RowsBecomeVisibleToAReaderWithoutFlushOrClose) {
  TempLog tmp("visible");
  LogWriter writer({tmp.path()});
  writer.Append(MakeTelemetry("r1", 1), {1, 0});
  LogReader reader(tmp.path());
  // The writer commits on its own within its interval (100 ms); allow a
  // generous bound so a loaded machine does not fail the test.
  int64_t count = 0;
  for (int i = 0; i < 500 && count == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    count = reader.Count("telemetry");
  }
  EXPECT_EQ(count, 1);
  // The reader keeps reading while the writer writes more.
  writer.Append(MakeTelemetry("r1", 2), {2, 0});
  writer.Flush();
  const auto page = reader.OdomSince(0);
  EXPECT_EQ(page.rows.size(), 2u);
}

TEST(LogWriter, ConcurrentProducersLoseNothing) {
  TempLog tmp("producers");
  {
    LogWriter writer({tmp.path()});
    std::vector<std::thread> producers;
    for (int p = 0; p < 4; ++p) {
      producers.emplace_back([&writer, p] {
        for (uint32_t i = 0; i < 5000; ++i) {
          if (p % 2) {
            writer.Append(MakeTelemetry(testing::Id("r", p), i), {i, 0});
          } else {
            writer.Append(MakeMocap(testing::Id("s", p), i), {i, 0});
          }
        }
      });
    }
    for (auto& t : producers) t.join();
  }
  LogReader reader(tmp.path());
  EXPECT_EQ(reader.Count("telemetry"), 10000);
  EXPECT_EQ(reader.Count("mocap"), 10000);
}

TEST(LogWriter, UnwritablePathFailsWithThePath) {
  try {
    LogWriter writer({"/proc/swarm_no_such_dir/log.db"});
    FAIL();
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/swarm_no_such_dir"), std::string::npos) << e.what();
  }
}

// A real child process writes a log and is killed with SIGKILL mid-write: the
// log must open and hold every row the child reported committed.
TEST(LogWriter, SigkilledWriterLeavesAReadableLogWithEveryCommittedRow) {
  TempLog tmp("sigkill");
  int pipe_fd[2];
  ASSERT_EQ(::pipe(pipe_fd), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fd[0]);
    const int out = pipe_fd[1];
    LogWriterOptions options{tmp.path()};
    options.max_commit_interval_ns = 20'000'000;
    options.on_commit = [out](int64_t rows) {
      // Reported only after COMMIT returned.
      const std::string line = std::to_string(rows) + "\n";
      if (::write(out, line.data(), line.size()) < 0) ::_exit(3);
    };
    LogWriter writer(options);
    spec::TrialSpec spec = spec::LoadTrialSpec(std::string(SWARM_SOURCE_DIR) + "/experiments/demo.yaml");
    writer.WriteTrial(spec::TrialInfoFromSpec(spec, "killed"), 1);
    writer.MarkStart(2);
    for (uint32_t i = 0;; ++i) {
      writer.Append(MakeTelemetry("r1", i), {i, 0});
      writer.Append(MakeMocap("r1", i), {i, 0});
      if (i % 100 == 0) ::usleep(1000);
    }
  }
  ::close(pipe_fd[1]);
  FILE* in = ::fdopen(pipe_fd[0], "r");
  ASSERT_NE(in, nullptr);
  int64_t committed = 0;
  int commits = 0;
  char line[64];
  while (commits < 8 && std::fgets(line, sizeof line, in)) {
    committed = std::atoll(line);
    ++commits;
  }
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  const common::ChildExit exit = common::WaitChild(child, std::chrono::seconds(5));
  ASSERT_TRUE(exit.reaped);
  // Commits that finished between our last read and the kill also count.
  while (std::fgets(line, sizeof line, in)) committed = std::atoll(line);
  std::fclose(in);
  EXPECT_EQ(exit.signal, SIGKILL) << exit.Describe();
  ASSERT_EQ(commits, 8);
  ASSERT_GT(committed, 100);

  // The WAL holds the last commits: the log opens (read-only, as the report
  // and dashboard open it) and is intact.
  EXPECT_TRUE(std::filesystem::exists(tmp.path() + "-wal"));
  LogReader reader(tmp.path());
  const int64_t rows = reader.Count("telemetry") + reader.Count("mocap") + reader.Count("trial") +
                       reader.Count("trial_params") + reader.Count("arena") + reader.Count("agents");
  EXPECT_GE(rows, committed);
  const auto trial = reader.Trial();
  ASSERT_TRUE(trial);
  EXPECT_EQ(trial->trial_id, "killed");
  EXPECT_FALSE(trial->stop_ns);  // never closed
  Database db(tmp.path(), Database::Mode::kReadOnly);
  Statement check = db.Prepare("PRAGMA integrity_check");
  ASSERT_TRUE(check.Step());
  EXPECT_EQ(check.ColumnText(0), "ok");
  // Telemetry rows are whole: no NULL in required columns.
  Statement nulls = db.Prepare("SELECT COUNT(*) FROM telemetry WHERE x_m IS NULL OR fsm_state IS NULL");
  ASSERT_TRUE(nulls.Step());
  EXPECT_EQ(nulls.ColumnInt(0), 0);
}

}  // namespace
}  // namespace swarm::log
