#include "ground_station/orchestrator/resume_state.h"

#include <gtest/gtest.h>

namespace swarm::orchestrator {
namespace {

using wire::EventKind;
using wire::ObstacleKind;

analysis::EventSample Point(uint32_t seq, int64_t t_ns, EventKind kind, double x, double y, ObstacleKind obstacle) {
  return {.robot_id = "r1", .seq = seq, .t_ns = t_ns, .kind = kind, .point_x_m = x, .point_y_m = y,
          .obstacle_kind = obstacle};
}

constexpr int64_t kS = 1'000'000'000;

TEST(ResumeFromLog, ReplaysTheMemoryWithFlagsAndCountdowns) {
  const analysis::OdomSample last{.robot_id = "r1", .seq = 199, .t_ns = 100 * kS, .recv_ns = 555, .x_m = 0.4,
                                  .y_m = -0.2, .yaw_rad = 1.5, .odom_distance_m = 7.5};
  analysis::EventSample start;
  start.kind = EventKind::kTrialStart;
  start.seq = 0;
  std::vector<analysis::EventSample> events = {
      // Out of order on purpose: replay goes by seq.
      Point(4, 20 * kS, EventKind::kPointEscaped, 0.1, 0.2, ObstacleKind::kRobot),
      Point(1, 10 * kS, EventKind::kPointStored, 0.1, 0.2, ObstacleKind::kRobot),
      Point(2, 12 * kS, EventKind::kPointStored, 1.0 / 3.0, 0.5, ObstacleKind::kBoundary),
      Point(3, 15 * kS, EventKind::kPointStored, 0.9, 0.9, ObstacleKind::kRobot),
      Point(5, 30 * kS, EventKind::kPointEscaped, 1.0 / 3.0, 0.5, ObstacleKind::kBoundary),
      Point(6, 40 * kS, EventKind::kPointStored, 0.0, 1.0, ObstacleKind::kRobot),
      Point(7, 45 * kS, EventKind::kPointEscaped, 0.0, 1.0, ObstacleKind::kRobot),
      Point(8, 60 * kS, EventKind::kPointForgotten, 0.0, 1.0, ObstacleKind::kRobot),
      Point(9, 70 * kS, EventKind::kPointDuplicate, 5.0, 5.0, ObstacleKind::kRobot),  // not stored
      start};
  analysis::EventSample lost;  // the ground station's row: not one of the robot's events
  lost.kind = EventKind::kAgentLost;
  lost.seq = 0;
  events.push_back(lost);
  const int64_t memory_ticks = 12000;  // 120 s
  const auto r = ResumeFromLog(events, last, memory_ticks);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->t_ns, 100 * kS);
  EXPECT_EQ(r->recv_ns, 555);
  EXPECT_EQ(r->next_event_seq, 10u);
  EXPECT_EQ(r->next_telemetry_seq, 200u);
  EXPECT_EQ(r->controller.pose_odom.x_m, 0.4);
  EXPECT_EQ(r->controller.pose_odom.yaw_rad, 1.5);
  EXPECT_EQ(r->controller.odom_distance_m, 7.5);
  EXPECT_EQ(r->controller.tick, 10001u);
  ASSERT_EQ(r->controller.memory.size(), 3u);
  const auto& m = r->controller.memory;
  // Robot point escaped at 20 s: 80 s of its 120 s gone.
  EXPECT_EQ(m[0].x_m, 0.1);
  EXPECT_TRUE(m[0].escaped);
  EXPECT_EQ(m[0].countdown_ticks, 4000);
  // Boundary point: escaped, never counts down.
  EXPECT_EQ(m[1].x_m, 1.0 / 3.0);
  EXPECT_EQ(m[1].kind, ObstacleKind::kBoundary);
  EXPECT_TRUE(m[1].escaped);
  EXPECT_EQ(m[1].countdown_ticks, -1);
  // Not escaped yet.
  EXPECT_EQ(m[2].x_m, 0.9);
  EXPECT_FALSE(m[2].escaped);
  EXPECT_EQ(m[2].countdown_ticks, -1);
}

TEST(ResumeFromLog, DropsAPointWhoseCountdownRanOutAndNeedsTelemetry) {
  analysis::OdomSample last;
  last.seq = 0;
  last.t_ns = 200 * kS;
  const std::vector<analysis::EventSample> events = {Point(0, 10 * kS, EventKind::kPointStored, 0.1, 0.2, ObstacleKind::kRobot),
                                           Point(1, 20 * kS, EventKind::kPointEscaped, 0.1, 0.2, ObstacleKind::kRobot)};
  const auto r = ResumeFromLog(events, last, 12000);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->controller.memory.empty());  // forgotten at 140 s, the event lost
  EXPECT_FALSE(ResumeFromLog(events, std::nullopt, 12000));
}

}  // namespace
}  // namespace swarm::orchestrator
