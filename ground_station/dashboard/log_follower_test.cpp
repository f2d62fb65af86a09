#include "ground_station/dashboard/log_follower.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/json_test_util.h"
#include "ground_station/dashboard/test_temp_log.h"
#include "ground_station/dashboard/sim_log.h"
#include "ground_station/dashboard/synthetic_log.h"
#include "ground_station/dashboard/trial_json.h"
#include "ground_station/log/log_writer.h"

namespace swarm::dashboard {
namespace {

using common::testing::Json;
using common::testing::JsonParser;

using testing::TempLog;
using testing::TempSyntheticLog;

void PollAll(LogFollower& f) {
  bool more = true;
  std::string error;
  for (int i = 0; i < 1000 && more; ++i) {
    f.Poll(&more, &error);
    ASSERT_EQ(error, "");
  }
}

// A finished log's model: not live, ending at end_s (within tol_s), with at
// least min_coverage covered.
void ExpectFinished(const TrialModel& m, double end_s, double tol_s, double min_coverage) {
  EXPECT_FALSE(m.live());
  EXPECT_NEAR(1e-9 * static_cast<double>(m.t_end_ns()), end_s, tol_s);
  EXPECT_GT(m.coverage_now(), min_coverage);
}

TEST(LogFollower, FinishedLogGivesTheWholeTrial) {
  SyntheticLogOptions o = TempSyntheticLog("finished", 3, 30.0);
  o.trial.odom_scale_x = o.trial.odom_scale_y = 1.2;
  SyntheticLog log(o);
  log.AdvanceTo(30.0);
  log.Stop();
  log.Close();

  FollowerOptions options;
  options.chunk_rows = 1000;  // several chunks and polls
  options.max_rows_per_poll = 5000;
  LogFollower f(o.path, options);
  PollAll(f);
  std::lock_guard<std::mutex> lock(f.mutex());
  const TrialModel& m = *f.model();
  ExpectFinished(m, 30.0, 0.05, 0.05);
  const Json robots = JsonParser::Parse(RobotsJson(m));
  ASSERT_EQ(robots["robots"].size(), 3u);
  for (const Json& r : robots["robots"].arr) {
    EXPECT_EQ(r["kind"].str, "SIM");
    EXPECT_EQ(r["dds_vendor"].str, "fastdds");
    ASSERT_EQ(r["alignment"]["status"].str, "ok") << r["alignment"]["detail"].str;
    EXPECT_NEAR(r["alignment"]["scale"].num, 1.2, 0.03);
    EXPECT_FALSE(r["memory_size"].is_null());
  }
  const Json trial = JsonParser::Parse(TrialJson(m));
  EXPECT_EQ(trial["trial_id"].str, "synthetic");
  EXPECT_EQ(trial["arena"]["outer"].size(), 4u);
  EXPECT_EQ(trial["clock"].str, "shared_source_clock");
}

TEST(LogFollower, GrowingLogIsFollowedWithoutRebuilding) {
  SyntheticLogOptions o = TempSyntheticLog("growing", 2, 20.0);
  SyntheticLog log(o);
  log.AdvanceTo(5.0);
  LogFollower f(o.path, FollowerOptions{});
  PollAll(f);
  uint64_t epoch = 0;
  ResourceStamps before;
  {
    std::lock_guard<std::mutex> lock(f.mutex());
    EXPECT_TRUE(f.model()->live());
    EXPECT_NEAR(1e-9 * static_cast<double>(f.model()->t_end_ns()), 5.0, 0.05);
    epoch = f.epoch();
    before = f.model()->stamps();
  }
  // Nothing new: the poll does nothing.
  bool more = false;
  std::string error;
  EXPECT_FALSE(f.Poll(&more, &error));
  log.AdvanceTo(12.0);
  log.AppendMarkerEvent("marker-1");
  PollAll(f);
  std::lock_guard<std::mutex> lock(f.mutex());
  EXPECT_EQ(f.epoch(), epoch);
  EXPECT_NEAR(1e-9 * static_cast<double>(f.model()->t_end_ns()), 12.0, 0.05);
  EXPECT_GT(f.model()->stamps().tracks, before.tracks);
  EXPECT_GT(f.model()->stamps().events, before.events);
  const Json events = JsonParser::Parse(EventsJson(*f.model(), 0, 5000, ""));
  EXPECT_EQ(events["events"].arr.back()["detail"].str, "marker-1");
}

TEST(LogFollower, ArenaCommittedAfterTheFirstPollIsPickedUp) {
  // The recorder has created the log but not yet committed the trial row.
  const std::string path = TempLog("late_arena");
  log::LogWriter writer(log::LogWriterOptions{.path = path});
  writer.Flush();
  LogFollower f(path, FollowerOptions{});
  PollAll(f);
  {
    std::lock_guard<std::mutex> lock(f.mutex());
    EXPECT_EQ(JsonParser::Parse(CoverageMapJson(*f.model()))["cols"].num, 0);
  }
  WriteTestTrialHeader(writer, "late", 1.0, 1.0, 10.0, 1, 1'000'000'000);
  PollAll(f);
  std::lock_guard<std::mutex> lock(f.mutex());
  EXPECT_EQ(JsonParser::Parse(CoverageMapJson(*f.model()))["cols"].num, 100);
  EXPECT_EQ(JsonParser::Parse(TrialJson(*f.model()))["trial_id"].str, "late");
}

TEST(LogFollower, RecorderAlignedClockPutsSourcesOnTheTrialAxis) {
  // Real robots: mocap stamps an arbitrary epoch, robots their own clocks.
  SyntheticLogOptions o = TempSyntheticLog("aligned", 2, 10.0);
  o.trial.shared_clock = false;
  SyntheticLog log(o);
  log.AdvanceTo(10.0);
  log.Stop();
  LogFollower f(o.path, FollowerOptions{});
  PollAll(f);
  std::lock_guard<std::mutex> lock(f.mutex());
  const Json trial = JsonParser::Parse(TrialJson(*f.model()));
  EXPECT_EQ(trial["clock"].str, "recorder_aligned");
  EXPECT_NEAR(trial["t_end_s"].num, 10.0, 0.1);
  const Json tracks = JsonParser::Parse(TracksJson(*f.model(), 0, ""));
  ASSERT_EQ(tracks["robots"].size(), 2u) << TracksJson(*f.model(), 0, "").substr(0, 400);
  for (const auto& [id, r] : tracks["robots"].obj) {
    ASSERT_GT(r["truth"].size(), 3u) << id << RobotsJson(*f.model()).substr(0, 1500);
    EXPECT_NEAR(r["truth"][0].num, 0.0, 0.1) << id;  // first truth at START, not at the mocap epoch
  }
}

TEST(LogFollower, ShortSimulatorTrialShowsEveryPanel) {
  const std::string path = TempLog("sim");
  {
    SimLog log({.path = path, .robots = 4, .duration_s = 20.0, .seed = 3});
    log.Run(nullptr);
    log.Stop();
  }
  LogFollower f(path, FollowerOptions{});
  PollAll(f);
  std::lock_guard<std::mutex> lock(f.mutex());
  const TrialModel& m = *f.model();
  ExpectFinished(m, 20.0, 0.1, 0.02);
  EXPECT_GT(m.coverage_points(), 30u);
  const Json robots = JsonParser::Parse(RobotsJson(m));
  ASSERT_EQ(robots["robots"].size(), 4u);
  for (const Json& r : robots["robots"].arr) {
    EXPECT_EQ(r["kind"].str, "SIM");
    EXPECT_EQ(r["dds_vendor"].str, "batch");
    EXPECT_GT(r["telemetry_rows"].num, 300);  // 20 Hz
    EXPECT_GT(r["truth_rows"].num, 1900);     // 100 Hz
    EXPECT_EQ(r["alignment"]["status"].str, "ok") << r["robot_id"].str << ": " << r["alignment"]["detail"].str;
  }
  const Json fsm = JsonParser::Parse(FsmJson(m, 100, std::nullopt, std::nullopt));
  EXPECT_GE(fsm["states"].size(), 3u);  // the controller walks through several states
  const Json trial = JsonParser::Parse(TrialJson(m));
  EXPECT_EQ(trial["clock"].str, "shared_source_clock");
}

TEST(LogFollower, MissingOrForeignFilesAreErrorsNamingThePath) {
  const std::string missing = TempLog("missing");
  EXPECT_THROW(
      {
        try {
          LogFollower f(missing, FollowerOptions{});
        } catch (const std::exception& e) {
          EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
          throw;
        }
      },
      std::exception);
  const std::string text = TempLog("not_sqlite");
  std::ofstream(text) << "this is not a database\n";
  EXPECT_THROW(LogFollower(text, FollowerOptions{}), std::exception);
}

}  // namespace
}  // namespace swarm::dashboard
