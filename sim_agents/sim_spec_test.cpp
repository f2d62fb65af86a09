#include "sim_agents/sim_spec.h"

// GCC 12 reports a false -Wrestrict in std::string assignments at -O2 (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include "common/angles.h"
#include "common/test_util.h"
#include "sim_agents/test_util.h"

namespace swarm::sim {
namespace {

std::string ErrorOf(const SimSpec& s) {
  return common::testing::WhatOf<std::invalid_argument>([&] { Validate(s); });
}

SimSpec Good() {
  SimSpec s;
  s.robots.push_back(testing::Robot("a", 0.5, 0.5, 0));
  s.robots.push_back(testing::Robot("b", 1.0, 0.5, 0));
  return s;
}

TEST(SimSpec, DefaultsWithRobotsAreValid) { EXPECT_EQ(ErrorOf(Good()), ""); }

TEST(SimSpec, ErrorsNameTheField) {
  auto expect = [](SimSpec s, const std::string& field) {
    const std::string e = ErrorOf(s);
    EXPECT_EQ(e.rfind(field, 0), 0u) << "want '" << field << "', got '" << e << "'";
  };
  SimSpec s = Good();
  s.camera.lux = -3;
  expect(s, "camera.lux = -3: must be >= 0");
  s = Good();
  s.mocap.rate_hz = 30;
  expect(s, "mocap.rate_hz = 30: must divide");
  s = Good();
  s.odometry_error.distance_scale.sd = -1;
  expect(s, "odometry_error.distance_scale.sd");
  s = Good();
  s.arena.width_m = 0;
  expect(s, "arena.width_m");
  s = Good();
  s.robots[1].start_pose_W.x_m = 0.52;
  expect(s, "robots[1].start: overlaps robots[0]");
  s = Good();
  s.robots[1].start_pose_W.x_m = 1.49;
  expect(s, "robots[1].start: (1.49, 0.5) is closer than robot_radius_m");
  s = Good();
  s.robots[1].start_pose_W.x_m = 3;
  expect(s, "robots[1].start: (3, 0.5) is outside");
  s = Good();
  s.robots[1].id = "a";
  expect(s, "robots[1].id: duplicate id 'a'");
  s = Good();
  s.robots[0].mocap_subject = "b";
  expect(s, "robots[1].mocap_subject: duplicate subject 'b'");
  s = Good();
  s.controller.rho = 1.5;
  expect(s, "ControllerParams.rho");
  s = Good();
  s.arena.kind = ArenaShape::Kind::kDeadEnd;
  s.arena.theta_rad = DegToRad(200.0);
  expect(s, "arena.theta_deg = 200");
  s = Good();
  s.robots.clear();
  expect(s, "robots: at least one robot");
}

TEST(SimSpec, StartInsideAnObstacleIsRejected) {
  SimSpec s = Good();
  s.arena.obstacles.push_back({{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}});
  EXPECT_NE(ErrorOf(s).find("robots[0].start"), std::string::npos) << ErrorOf(s);
}

TEST(SimSpec, TicksPerSample) {
  EXPECT_EQ(TicksPerSample(100, "x"), 1u);
  EXPECT_EQ(TicksPerSample(20, "x"), 5u);
  EXPECT_THROW(TicksPerSample(0, "x"), std::invalid_argument);
  EXPECT_THROW(TicksPerSample(200, "x"), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::sim
