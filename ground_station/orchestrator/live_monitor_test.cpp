#include "ground_station/orchestrator/live_monitor.h"

#include <gtest/gtest.h>

namespace swarm::orchestrator {
namespace {

wire::MocapPose Pose(const std::string& subject, int64_t t_ns, double x, double y) {
  return {.subject = subject, .t_ns = t_ns, .x_m = x, .y_m = y};
}

TEST(LiveMonitor, SharedSimClockSweepsAStripAndIgnoresOthers) {
  analysis::CoverageOptions o;
  o.cell_m = 0.01;
  // 1 m x 0.07 m strip: a robot driving its length covers all of it.
  LiveMonitor mon(analysis::ArenaPolygon::Rectangle(0, 0, 1.0, 0.07), o, {{"s1", "r1"}}, true);
  mon.OnTruth(Pose("s1", 0, 0.0, 0.035), 5);  // before Start(): ignored
  EXPECT_EQ(mon.state().coverage, 0.0);
  mon.Start(10);
  // Recorder times are irrelevant with the shared sim clock (speed factor).
  for (int i = 0; i <= 100; ++i) mon.OnTruth(Pose("s1", i * 10'000'000LL, 0.01 * i, 0.035), 11 + i);
  mon.OnTruth(Pose("stranger", 0, 0.5, 0.035), 50);
  EXPECT_GT(mon.state().coverage, 0.95);
  EXPECT_NEAR(mon.state().trial_time_s, 1.0, 1e-9);
  ASSERT_TRUE(mon.state().t95_s.has_value());
  wire::MocapPose occluded = Pose("s1", 2'000'000'000, 0.0, 0.0);
  occluded.occluded = true;
  mon.OnTruth(occluded, 500);
  EXPECT_NEAR(mon.state().trial_time_s, 1.0, 1e-9);
}

TEST(LiveMonitor, RecorderClockForRealTruthAndRobotClockForTrialTime) {
  analysis::CoverageOptions o;
  LiveMonitor mon(analysis::ArenaPolygon::Rectangle(0, 0, 1.0, 1.0), o, {{"s1", "r1"}}, false);
  mon.Start(1'000'000'000);
  mon.OnTruth(Pose("s1", 123456789, 0.5, 0.5), 1'500'000'000);  // mocap clock ignored
  EXPECT_GT(mon.state().coverage, 0.0);
  EXPECT_EQ(mon.state().trial_time_s, 0.0);  // truth does not advance the trial clock
  wire::Telemetry t;
  t.robot_id = "r1";
  t.t_ns = 2'500'000'000;
  t.fsm_state = wire::FsmState::kMoving;
  mon.OnTelemetry(t, 3'600'000'000);
  EXPECT_NEAR(mon.state().trial_time_s, 2.5, 1e-9);
  EXPECT_EQ(mon.state().telemetry_counts.at("r1"), 1u);
}

}  // namespace
}  // namespace swarm::orchestrator
