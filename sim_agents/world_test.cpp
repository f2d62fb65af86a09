#include "sim_agents/world.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim_agents/test_util.h"

namespace swarm::sim {
namespace {

using controller::WheelCommand;
constexpr double kPi = 3.14159265358979323846;

std::vector<WheelCommand> Commands(size_t n, double left, double right) {
  std::vector<WheelCommand> c(n);
  for (auto& w : c) {
    w.left_m_s = left;
    w.right_m_s = right;
  }
  return c;
}

TEST(World, StraightLineSpeed) {
  SimSpec spec = testing::PerfectSpec();
  spec.robots.push_back(testing::Robot("a", 0.5, 0.5, kPi / 6));
  World w(spec);
  for (int t = 0; t < 100; ++t) w.Step(Commands(1, 0.1, 0.1));
  EXPECT_NEAR(w.pose(0).x_m, 0.5 + 0.1 * std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(w.pose(0).y_m, 0.5 + 0.1 * std::sin(kPi / 6), 1e-12);
  EXPECT_NEAR(w.pose(0).yaw_rad, kPi / 6, 1e-12);
  EXPECT_EQ(w.t_ns(), 100 * kTickNs);

  // A distance scale of 0.8 moves 80 % of the commanded distance.
  spec.odometry_error.distance_scale = {0.8, 0.0};
  World w2(spec);
  for (int t = 0; t < 100; ++t) w2.Step(Commands(1, 0.1, 0.1));
  EXPECT_NEAR(std::hypot(w2.pose(0).x_m - 0.5, w2.pose(0).y_m - 0.5), 0.08, 1e-12);
}

TEST(World, TurnRateFromWheelSpeeds) {
  SimSpec spec = testing::PerfectSpec();
  spec.robots.push_back(testing::Robot("a", 1.0, 1.0, 0.0));
  const double omega = 100.0 * kPi / 180.0;  // the thesis: 1 deg per tick
  const double v = omega * spec.axle_m / 2;
  {
    World w(spec);
    for (int t = 0; t < 90; ++t) w.Step(Commands(1, -v, v));
    EXPECT_NEAR(w.pose(0).yaw_rad, kPi / 2, 1e-9);
    EXPECT_NEAR(w.pose(0).x_m, 1.0, 1e-12);  // in place
  }
  {
    // Turn calibration and a 10 % wider true wheelbase.
    spec.odometry_error.turn_scale = {1.14, 0.0};
    spec.odometry_error.wheelbase_ratio = {1.1, 0.0};
    World w(spec);
    for (int t = 0; t < 90; ++t) w.Step(Commands(1, -v, v));
    EXPECT_NEAR(w.pose(0).yaw_rad, kPi / 2 * 1.14 / 1.1, 1e-9);
  }
  {
    // An arc: left 0.05, right 0.1 m/s gives v = 0.075, omega = 0.05 / axle.
    spec.odometry_error.turn_scale = {1.0, 0.0};
    spec.odometry_error.wheelbase_ratio = {1.0, 0.0};
    World w(spec);
    for (int t = 0; t < 100; ++t) w.Step(Commands(1, 0.05, 0.1));
    const double wz = 0.05 / spec.axle_m;
    const double radius = 0.075 / wz;
    EXPECT_NEAR(w.pose(0).yaw_rad, wz * 1.0, 1e-9);
    EXPECT_NEAR(w.pose(0).x_m, 1.0 + radius * std::sin(wz), 1e-6);
    EXPECT_NEAR(w.pose(0).y_m, 1.0 + radius * (1 - std::cos(wz)), 1e-6);
  }
}

// Each sensor facing the +x wall of a 2 m box reads the table's value at its
// distance from the wall.
TEST(World, IrValueAgainstWallAtEachBearing) {
  const IrModel ir(0.0);
  for (int k = 0; k < 8; ++k) {
    for (double d : {0.0, 0.004, 0.012, 0.02, 0.035, 0.05, 0.069, 0.08, 0.1}) {
      SimSpec spec = testing::PerfectSpec();
      // Sensor k points along +x when yaw = -bearing_k; its ray starts on the rim.
      const double yaw = -kIrBearingRad[k];
      const double x = 2.0 - d - spec.ir.ring_radius_m;
      if (2.0 - x < spec.robot_radius_m) continue;
      spec.robots.push_back(testing::Robot("a", x, 1.0, yaw));
      World w(spec);
      controller::SensorFrame f;
      w.Sense(0, f);
      EXPECT_NEAR(f.ir[k], ir.MeanValue(d), 1.5 + 0.02 * ir.MeanValue(d)) << "sensor " << k << " d " << d;
      // The opposite-ish sensors see nothing (the box is 2 m wide).
      int lit = 0;
      for (int j = 0; j < 8; ++j) lit += f.ir[j] > 0;
      if (d > 0.09) {
        EXPECT_EQ(lit, 0);
      }
    }
  }
}

TEST(World, IrValueAgainstAnotherRobot) {
  const IrModel ir(0.0);
  for (double gap : {0.005, 0.02, 0.04, 0.06}) {
    SimSpec spec = testing::PerfectSpec();
    const double r = spec.robot_radius_m;
    // b on a's left (IR5 at +90 deg): the ray meets b's disc after `gap`.
    spec.robots.push_back(testing::Robot("a", 1.0, 1.0, 0.0));
    spec.robots.push_back(testing::Robot("b", 1.0, 1.0 + 2 * r + gap, 0.0));
    World w(spec);
    controller::SensorFrame f;
    w.Sense(0, f);
    EXPECT_EQ(f.ir[5], ir.Exact(gap)) << gap;
    EXPECT_EQ(f.ir[2], 0);
    // IR6 at 45.8 deg: solve the ray-circle intersection independently.
    const double b = kIrBearingRad[6];
    const double ox = r * std::cos(b), oy = r * std::sin(b);  // relative to a
    const double dx = std::cos(b), dy = std::sin(b);
    const double cy = 2 * r + gap;
    // |o + t d - (0, cy)|^2 = r^2
    const double B = ox * dx + (oy - cy) * dy;
    const double C = ox * ox + (oy - cy) * (oy - cy) - r * r;
    const double disc = B * B - C;
    if (disc >= 0) {
      EXPECT_NEAR(f.ir[6], ir.Exact(-B - std::sqrt(disc)), 1.0) << gap;
    } else {
      EXPECT_EQ(f.ir[6], 0) << gap;
    }
    // And b sees a on its right (IR2).
    w.Sense(1, f);
    EXPECT_EQ(f.ir[2], ir.Exact(gap));
  }
}

// The `thesis` profile on a known geometry: a wall square to sensor 0's axis
// reads the weighted cone (the axis ray at d, the others at d / cos), and in
// a 60 deg corner IR0 and IR7 read more than one wall at the same distance.
TEST(World, ThesisIrConeAgainstAWallAndInACorner) {
  SimSpec spec = testing::PerfectSpec();
  spec.ir.profile = IrSpec::Profile::kThesis;
  const ThesisIrModel ir(spec.ir.thesis, spec.camera.lux, 0.0);
  for (const double d : {0.03, 0.04, 0.05}) {
    SimSpec s = spec;
    s.robots.push_back(testing::Robot("a", 2.0 - d - s.ir.ring_radius_m, 1.0, -kIrBearingRad[0]));
    World w(s);
    controller::SensorFrame f;
    w.Sense(0, f);
    double rays[15];
    for (size_t j = 0; j < ir.ray_offsets_rad().size(); ++j) rays[j] = d / std::cos(ir.ray_offsets_rad()[j]);
    EXPECT_NEAR(f.ir[0], ir.Mean(rays), 1.0) << d;
    EXPECT_LT(f.ir[0], ir.RayValue(d)) << "off-axis rays see the wall farther away";
  }
  // A 60 deg corner (theta = 60 deg: walls at +-30 deg from the axis), the
  // robot on the axis facing it with its body 3 cm from each wall.
  SimSpec corner = spec;
  corner.arena.kind = ArenaShape::Kind::kDeadEnd;
  corner.arena.theta_rad = 60.0 * kPi / 180.0;
  const double gap = 0.03, r = corner.robot_radius_m;
  const double D = (gap + r) / std::sin(30.0 * kPi / 180.0);  // centre to vertex
  corner.robots.push_back(testing::Robot("a", -D, 0.0, 0.0));
  World w(corner);
  controller::SensorFrame f;
  w.Sense(0, f);
  EXPECT_GE(f.ir[0], 200);  // both front sensors over the threshold
  EXPECT_GE(f.ir[7], 200);
  EXPECT_GE(f.ir[1], 200);  // and the 45.8 deg ones, nearly square to the walls
  EXPECT_GE(f.ir[6], 200);
  EXPECT_EQ(f.ir[3], 0);
}

// The `thesis` profile against a wall at a known angle: sensor 0's axis
// tilted phi from the wall's normal, its every ray meets the wall at
// d / cos(phi + offset), so the reading falls below the square-on one.
TEST(World, ThesisIrConeAgainstATiltedWall) {
  SimSpec spec = testing::PerfectSpec();
  spec.ir.profile = IrSpec::Profile::kThesis;
  const ThesisIrModel ir(spec.ir.thesis, spec.camera.lux, 0.0);
  const double d = 0.04;
  double square_on = 0.0;
  for (const double phi_deg : {0.0, 20.0, 40.0}) {
    const double phi = phi_deg * kPi / 180.0;
    SimSpec s = spec;
    s.robots.push_back(testing::Robot("a", 2.0 - d - s.ir.ring_radius_m * std::cos(phi), 1.0, phi - kIrBearingRad[0]));
    World w(s);
    controller::SensorFrame f;
    w.Sense(0, f);
    double rays[15];
    for (size_t j = 0; j < ir.ray_offsets_rad().size(); ++j) rays[j] = d / std::cos(phi + ir.ray_offsets_rad()[j]);
    EXPECT_NEAR(f.ir[0], ir.Mean(rays), 1.0) << phi_deg;
    if (phi_deg == 0.0) {
      square_on = f.ir[0];
    } else {
      EXPECT_LT(f.ir[0], square_on) << phi_deg;
    }
  }
}

TEST(World, PushingAWallStallsWhileStepsCount) {
  SimSpec spec = testing::PerfectSpec();
  spec.robots.push_back(testing::Robot("a", 1.9, 1.0, 0.0));  // 10 cm from the +x wall
  World w(spec);
  for (int t = 0; t < 300; ++t) w.Step(Commands(1, 0.1, 0.1));  // 30 cm commanded
  EXPECT_NEAR(w.pose(0).x_m, 2.0 - spec.robot_radius_m, 1e-3);
  EXPECT_GE(2.0 - w.pose(0).x_m, spec.robot_radius_m);
  EXPECT_NEAR(w.true_distance_m(0), 0.1 - spec.robot_radius_m, 1e-3);
  EXPECT_GT(w.blocked_ticks(0), 200u);
  controller::SensorFrame f;
  w.Sense(0, f);
  EXPECT_NEAR((*f.steps)[0], 0.3 / (2 * kPi * 0.0205 / 1000), 1.0);  // the motors kept stepping
  EXPECT_GT(f.ir[0], 1000);
}

TEST(World, SlidesAlongAWallHitObliquely) {
  SimSpec spec = testing::PerfectSpec();
  spec.robots.push_back(testing::Robot("a", 1.9, 1.0, kPi / 4));
  World w(spec);
  for (int t = 0; t < 300; ++t) w.Step(Commands(1, 0.1, 0.1));
  EXPECT_GE(2.0 - w.pose(0).x_m, spec.robot_radius_m);
  EXPECT_GT(w.pose(0).y_m, 1.0 + 0.15);  // slid up along the wall
}

TEST(World, PushingARobotStallsAndDoesNotMoveIt) {
  SimSpec spec = testing::PerfectSpec();
  spec.robots.push_back(testing::Robot("a", 1.0, 1.0, 0.0));
  spec.robots.push_back(testing::Robot("b", 1.1, 1.0, kPi));
  World w(spec);
  auto cmd = Commands(2, 0.1, 0.1);
  for (int t = 0; t < 200; ++t) w.Step(cmd);
  const double d = std::hypot(w.pose(0).x_m - w.pose(1).x_m, w.pose(0).y_m - w.pose(1).y_m);
  EXPECT_GE(d, 2 * spec.robot_radius_m);
  EXPECT_NEAR(d, 2 * spec.robot_radius_m, 2e-3);
  EXPECT_NEAR(w.pose(0).y_m, 1.0, 1e-12);
}

// The capture latency (the thesis's blocking capture over SPI): the answer
// arrives camera.latency_s after the request, in whole ticks.
TEST(World, CameraAnswersAfterItsLatency) {
  auto ticks_to_answer = [](double latency_s) {
    SimSpec spec = testing::PerfectSpec();
    spec.camera.latency_s = latency_s;
    spec.robots.push_back(testing::Robot("a", 1.95, 0.3, 0.0));  // faces the wall 1.5 cm away
    World w(spec);
    std::vector<WheelCommand> cmd(1);
    cmd[0].camera_request = true;
    w.Step(cmd);
    cmd[0].camera_request = false;
    controller::SensorFrame f;
    for (int t = 1; t <= 200; ++t) {
      w.Sense(0, f);
      if (f.camera != wire::CameraClass::kNone) return t;
      w.Step(cmd);
    }
    return -1;
  };
  const int at_100ms = ticks_to_answer(0.1);
  ASSERT_GT(at_100ms, 0);
  EXPECT_EQ(ticks_to_answer(0.4), at_100ms + 30);
  EXPECT_EQ(ticks_to_answer(0.0), ticks_to_answer(0.01)) << "at least one tick";
}

TEST(World, CameraSeesRobotBoundaryOrNeither) {
  SimSpec spec = testing::PerfectSpec();
  spec.camera.lux = 1e9;  // no misrecognition
  spec.robots.push_back(testing::Robot("a", 1.0, 1.0, 0.0));     // faces b
  spec.robots.push_back(testing::Robot("b", 1.1, 1.0, 0.0));     // faces the wall 0.865 m away
  spec.robots.push_back(testing::Robot("c", 1.95, 0.3, 0.0));    // faces the wall 1.5 cm away
  World w(spec);
  std::vector<WheelCommand> cmd(3);
  for (auto& c : cmd) c.camera_request = true;
  w.Step(cmd);
  for (auto& c : cmd) c.camera_request = false;
  controller::SensorFrame f;
  std::vector<wire::CameraClass> got(3, wire::CameraClass::kNone);
  for (int t = 0; t < 20; ++t) {
    for (size_t i = 0; i < 3; ++i) {
      w.Sense(i, f);
      if (f.camera != wire::CameraClass::kNone) got[i] = f.camera;
    }
    w.Step(cmd);
  }
  EXPECT_EQ(got[0], wire::CameraClass::kRobot);
  EXPECT_EQ(got[1], wire::CameraClass::kNeither);
  EXPECT_EQ(got[2], wire::CameraClass::kBoundary);
  EXPECT_NEAR(w.last_camera(2).distance_m, 0.015, 1e-9);
}

TEST(World, RealRobotsAreObstaclesAndGetVirtualIr) {
  SimSpec spec = testing::PerfectSpec();
  spec.robots.push_back(testing::Robot("sim", 1.0, 1.0, 0.0));
  RobotSpec real = testing::Robot("real", 0, 0, 0);
  real.body = BodyKind::kReal;
  spec.robots.push_back(real);
  World w(spec);
  EXPECT_FALSE(w.simulated(1));
  w.SetExternalPose(1, {1.0, 1.0 + 0.07 + 0.02, -kPi / 2});  // 2 cm gap, facing the sim robot
  controller::SensorFrame f;
  w.Sense(0, f);
  EXPECT_EQ(f.ir[5], IrModel(0).Exact(0.02));
  const auto vir = w.VirtualIr(1);
  EXPECT_GT(vir[0], 200);  // front sensors see the sim robot 2 cm ahead
  EXPECT_GT(vir[7], 200);
  // Walls are real for the real robot: near a wall but far from sim robots, nothing.
  w.SetExternalPose(1, {0.04, 1.8, kPi});
  EXPECT_EQ(w.VirtualIr(1), (std::array<uint16_t, 8>{}));
}

// A stand-in starts on top of the dead body it replaces (a real disc seen in
// mocap): it neither senses nor collides with it until the two are apart,
// then they are ordinary obstacles to each other.
TEST(World, StandInPassesThroughTheBodyItReplacesUntilApart) {
  SimSpec spec = testing::PerfectSpec();
  RobotSpec standin = testing::Robot("a", 1.0, 1.0, 0.0);
  standin.resumed = true;
  standin.passes_through = "a.body";
  spec.robots.push_back(standin);
  spec.robots.push_back(testing::RealBody("a.body"));
  World w(spec);
  w.SetExternalPose(1, {1.0, 1.0, 0.0});  // the dead body, exactly under the stand-in
  controller::SensorFrame f;
  w.Sense(0, f);
  for (uint16_t v : f.ir) EXPECT_EQ(v, 0) << "the stand-in senses the body it replaces";
  EXPECT_TRUE(w.passing_through(0));
  // Moving forward 10 cm: through the body, not blocked by it.
  for (int t = 0; t < 100; ++t) w.Step(Commands(2, 0.1, 0.1));
  EXPECT_NEAR(w.pose(0).x_m, 1.1, 1e-9);
  EXPECT_FALSE(w.passing_through(0));  // 10 cm > 2 radii: apart
  // Now the body is an obstacle: backing into it stops at contact.
  for (int t = 0; t < 100; ++t) w.Step(Commands(2, -0.1, -0.1));
  EXPECT_GE(w.pose(0).x_m - 1.0, 2.0 * spec.robot_radius_m - 1e-9);
  EXPECT_LT(w.pose(0).x_m, 1.09);  // it did back up to the body
}

// Without the pass-through a body cannot move into an overlapping one, but
// may move out of it: a stand-in spawned there could only back away.
TEST(World, OverlappingBodiesMayOnlySeparate) {
  SimSpec spec = testing::PerfectSpec();
  RobotSpec a = testing::Robot("a", 1.0, 1.0, 0.0);
  a.resumed = true;
  spec.robots.push_back(a);
  spec.robots.push_back(testing::RealBody("b"));
  World w(spec);
  w.SetExternalPose(1, {1.05, 1.0, 0.0});  // overlapping, ahead
  for (int t = 0; t < 50; ++t) w.Step(Commands(2, 0.1, 0.1));
  EXPECT_NEAR(w.pose(0).x_m, 1.0, 1e-12);  // blocked
}

// Real robots sense a stand-in of another process (a virtual body seen in
// mocap) through VirtualIr, but not each other.
TEST(World, VirtualIrIncludesStandInsOfOtherProcesses) {
  SimSpec spec = testing::PerfectSpec();
  spec.robots.push_back(testing::Robot("sim", 0.3, 0.3, 0.0));
  spec.robots.push_back(testing::RealBody("real"));
  spec.robots.push_back(testing::RealBody("other"));
  RobotSpec standin = testing::RealBody("other.standin");
  standin.virtual_body = true;
  standin.wants_virtual_ir = false;
  spec.robots.push_back(standin);
  World w(spec);
  w.SetExternalPose(1, {1.0, 1.0, 0.0});
  w.SetExternalPose(2, {1.09, 1.0, kPi});  // a real robot ahead: sensed physically, not virtually
  auto sum = [](const std::array<uint16_t, 8>& ir) {
    int s = 0;
    for (uint16_t v : ir) s += v;
    return s;
  };
  EXPECT_EQ(sum(w.VirtualIr(1)), 0);
  w.SetExternalPose(2, {1.5, 1.5, 0.0});
  w.SetExternalPose(3, {1.09, 1.0, kPi});  // the stand-in there instead
  EXPECT_GT(sum(w.VirtualIr(1)), 0);
}

}  // namespace
}  // namespace swarm::sim
