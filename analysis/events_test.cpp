#include "analysis/events.h"

#include <gtest/gtest.h>

namespace swarm::analysis {
namespace {

constexpr int64_t kMs = 1'000'000;
constexpr int64_t kS = 1'000'000'000;

PoseTrack Still(double x, double y, int64_t until_ns) {
  PoseTrack t;
  for (int64_t ns = 0; ns <= until_ns; ns += 10 * kMs) t.Add({ns, x, y, 0.0});
  t.Sort();
  return t;
}

EventSample Camera(int64_t t_ns, wire::ObstacleKind kind) {
  EventSample e;
  e.robot_id = "a";
  e.t_ns = t_ns;
  e.kind = wire::EventKind::kCameraResult;
  e.obstacle_kind = kind;
  return e;
}

EventSample Confirmed(int64_t t_ns) {
  EventSample e;
  e.robot_id = "a";
  e.t_ns = t_ns;
  e.kind = wire::EventKind::kObstacleConfirmed;
  return e;
}

TEST(EventsTest, MisrecognitionJudgedAgainstTruth) {
  // Robot a at (0.5, 0.5) all along; robot b next to it (8 cm) for t < 5 s,
  // far away afterwards.
  const PoseTrack a = Still(0.5, 0.5, 10 * kS);
  PoseTrack b;
  for (int64_t ns = 0; ns <= 10 * kS; ns += 10 * kMs) b.Add({ns, ns < 5 * kS ? 0.58 : 1.4, 0.5, 0.0});
  b.Sort();
  const std::vector<EventSample> events = {
      Camera(1 * kS, wire::ObstacleKind::kRobot),     // right: robot near
      Camera(2 * kS, wire::ObstacleKind::kBoundary),  // wrong: robot near, said boundary
      Camera(6 * kS, wire::ObstacleKind::kBoundary),  // right
      Camera(7 * kS, wire::ObstacleKind::kRobot),     // wrong: nobody near, said robot
      Camera(8 * kS, wire::ObstacleKind::kRobot),     // wrong
      Camera(20 * kS, wire::ObstacleKind::kBoundary), // no truth then: unjudged
  };
  const RobotEventStats s = AnalyzeRobotEvents("a", events, a, {&b}, EventOptions{});
  EXPECT_EQ(s.collisions_robot, 3u);
  EXPECT_EQ(s.collisions_boundary, 3u);
  EXPECT_EQ(s.judged, 5u);
  EXPECT_EQ(s.unjudged, 1u);
  EXPECT_EQ(s.truth_robot, 2u);
  EXPECT_EQ(s.truth_boundary, 3u);
  EXPECT_EQ(s.robot_as_boundary, 1u);
  EXPECT_EQ(s.boundary_as_robot, 2u);
  ASSERT_TRUE(s.misrecognition_rate.has_value());
  EXPECT_DOUBLE_EQ(*s.misrecognition_rate, 3.0 / 5.0);
  EXPECT_EQ(s.counts.at("CAMERA_RESULT"), 6u);
  ASSERT_TRUE(s.collisions[0].nearest_robot_m.has_value());
  EXPECT_NEAR(*s.collisions[0].nearest_robot_m, 0.08, 1e-9);
  EXPECT_TRUE(s.collisions[3].misrecognised());
  EXPECT_FALSE(s.collisions[2].misrecognised());
}

TEST(EventsTest, NearIsAParameter) {
  const PoseTrack a = Still(0.5, 0.5, 10 * kS);
  const PoseTrack b = Still(0.7, 0.5, 10 * kS);  // 20 cm away
  const std::vector<EventSample> events = {Camera(1 * kS, wire::ObstacleKind::kRobot)};
  EventOptions o;
  o.near_robot_m = 0.15;
  EXPECT_EQ(AnalyzeRobotEvents("a", events, a, {&b}, o).boundary_as_robot, 1u);
  o.near_robot_m = 0.25;
  EXPECT_EQ(AnalyzeRobotEvents("a", events, a, {&b}, o).boundary_as_robot, 0u);
}

TEST(EventsTest, EscapeTimeIsTimeToLeaveTheContactArea) {
  // Contact at t = 1 s; the robot dithers for 3 s (two more contacts), then
  // moves away along +x at 0.1 m/s: 0.15 m takes 1.5 s, escape = 4.5 s.
  PoseTrack a;
  for (int64_t ns = 0; ns <= 20 * kS; ns += 10 * kMs) {
    const double t = 1e-9 * static_cast<double>(ns);
    a.Add({ns, t < 4.0 ? 0.5 : 0.5 + 0.1 * (t - 4.0), 0.5, 0.0});
  }
  a.Sort();
  const std::vector<EventSample> events = {Confirmed(1 * kS), Confirmed(2 * kS), Confirmed(3 * kS),
                                           Confirmed(10 * kS)};
  const RobotEventStats s = AnalyzeRobotEvents("a", events, a, {}, EventOptions{});
  ASSERT_EQ(s.escapes.size(), 2u);
  ASSERT_TRUE(s.escapes[0].escape_s.has_value());
  EXPECT_NEAR(*s.escapes[0].escape_s, 4.5, 0.011);
  EXPECT_EQ(s.escapes[0].contacts, 3);
  ASSERT_TRUE(s.escapes[1].escape_s.has_value());  // at 10 s moving at 0.1 m/s
  EXPECT_NEAR(*s.escapes[1].escape_s, 1.5, 0.011);
  EXPECT_EQ(s.escapes_never, 0u);
  EXPECT_NEAR(*s.escape_max_s, 4.5, 0.011);
}

TEST(EventsTest, NeverEscapingIsNA) {
  const PoseTrack a = Still(0.5, 0.5, 10 * kS);  // stuck in the dead end
  const std::vector<EventSample> events = {Confirmed(1 * kS), Confirmed(5 * kS)};
  const RobotEventStats s = AnalyzeRobotEvents("a", events, a, {}, EventOptions{});
  ASSERT_EQ(s.escapes.size(), 1u);
  EXPECT_FALSE(s.escapes[0].escape_s.has_value());
  EXPECT_EQ(s.escapes[0].contacts, 2);
  EXPECT_EQ(s.escapes_never, 1u);
  EXPECT_FALSE(s.escape_mean_s.has_value());
}

// (No robot id: the count does not look at it.)
EventSample Of(wire::EventKind kind, wire::ObstacleKind obstacle = wire::ObstacleKind::kUnknown) {
  EventSample e;
  e.kind = kind;
  e.obstacle_kind = obstacle;
  return e;
}

TEST(EventsTest, MemoryActivityCountsStoredPointsAndRepelsByKind) {
  using K = wire::EventKind;
  using O = wire::ObstacleKind;
  const std::vector<EventSample> events = {
      Of(K::kPointStored, O::kRobot),    Of(K::kPointStored, O::kRobot),   Of(K::kPointStored, O::kBoundary),
      Of(K::kPointDuplicate, O::kRobot), Of(K::kPointForgotten, O::kRobot), Of(K::kRepelObstacle, O::kBoundary),
      Of(K::kRepelObstacle, O::kRobot),  Of(K::kRepelObstacle, O::kRobot), Of(K::kRepelBanned, O::kRobot),
      Of(K::kRepelBanned, O::kBoundary), Of(K::kPointEscaped, O::kRobot),  Of(K::kCameraResult, O::kRobot)};
  // Escapes and camera results are not the memory's activity: not counted.
  const MemoryActivity want{.points_robot = 2, .points_boundary = 1, .points_duplicate = 1, .points_forgotten = 1,
                            .repels_obstacle = 3, .repels_banned = 2, .repels_banned_boundary = 1};
  EXPECT_TRUE(CountMemoryActivity(events) == want);
  EXPECT_TRUE(CountMemoryActivity({}) == MemoryActivity{});
}

TEST(EventsTest, BadOptionsNameTheField) {
  EventOptions o;
  o.near_robot_m = 0;
  try {
    AnalyzeRobotEvents("a", {}, PoseTrack{}, {}, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("events.near_robot_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarm::analysis
