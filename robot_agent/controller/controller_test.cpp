// The thesis FSM end to end (chapter 3), driven with scripted sensor frames.
#include "robot_agent/controller/controller.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "common/angles.h"
#include "robot_agent/controller/random_walk.h"
#include "robot_agent/controller/repel.h"

namespace swarm::controller {
namespace {

using wire::CameraClass;
using wire::EventKind;
using wire::FsmState;
using wire::ObstacleKind;

// Straight-line robot: rho so close to 1 that every random turn falls in the
// dead band, and a fixed step length. Makes the geometry of a test exact.
Params StraightParams() {
  Params p;
  p.rho = 0.999999;
  p.step_min_m = 0.5;
  p.step_max_m = 0.5;
  return p;
}

std::array<uint16_t, 8> Ir(int sensor, uint16_t value) {
  std::array<uint16_t, 8> ir{};
  ir[sensor] = value;
  return ir;
}

const Event* Find(const StepOutput& out, EventKind kind) {
  for (const Event& e : out.events) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

TEST(RobotSeed, StableAndDistinct) {
  EXPECT_EQ(RobotSeed(1, "epuck-11"), RobotSeed(1, "epuck-11"));
  EXPECT_NE(RobotSeed(1, "epuck-11"), RobotSeed(1, "epuck-12"));
  EXPECT_NE(RobotSeed(1, "epuck-11"), RobotSeed(2, "epuck-11"));
  // Pinned: every agent, platform and vendor must derive this same value.
  EXPECT_EQ(RobotSeed(42, "epuck-11"), 0x5cf85a68fd23c0aaull);
}

TEST(Controller, DeterministicForASeed) {
  auto run = [](uint64_t seed) {
    Controller c(Params{}, seed);
    std::vector<std::string> trace;
    for (int t = 0; t < 20000; ++t) {
      SensorFrame f;
      if (t % 700 > 650) f.ir = Ir(t % 3 == 0 ? 1 : 6, 800);  // periodic obstacles
      if (c.state() == FsmState::kCameraWait && t % 2) f.camera = CameraClass::kRobot;
      const StepOutput out = c.Step(f);
      trace.push_back(std::to_string(out.command.left_m_s) + "," + std::to_string(out.command.right_m_s) + "," +
                      std::to_string(out.events.size()));
    }
    return trace;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

// The random walk consumes exactly: one wrapped-Cauchy angle, then one step
// length, and turns / moves for round(angle / 1 deg) and round(step / 1 mm) ticks.
TEST(Controller, RandomWalkTurnsThenMovesAsSampled) {
  const Params p;
  Controller c(p, 99);
  Rng replica(99);
  for (int leg = 0; leg < 30; ++leg) {
    const double angle = SampleWrappedCauchyRad(p.rho, p.dead_band_rad, replica);
    const double step = SampleStepLengthM(p.step_lambda_m, p.step_min_m, p.step_max_m, replica);
    const int64_t turn_ticks = std::llround(std::abs(RadToDeg(angle)));
    const int64_t move_ticks = std::llround(step / 0.001);
    const double yaw0 = c.pose_odom().yaw_rad;
    for (int64_t t = 0; t < turn_ticks; ++t) {
      const StepOutput out = c.Step({});
      ASSERT_EQ(out.state, FsmState::kTurning) << "leg " << leg << " tick " << t;
      ASSERT_NEAR(out.command.right_m_s, (angle > 0 ? 1 : -1) * p.turn_rate_rad_s * p.axle_m / 2, 1e-15);
      ASSERT_NEAR(out.command.left_m_s, -out.command.right_m_s, 1e-15);
    }
    EXPECT_NEAR(WrapToPi(c.pose_odom().yaw_rad - yaw0), (angle > 0 ? 1 : -1) * DegToRad(turn_ticks), 1e-9);
    const wire::Pose2D start = c.pose_odom();
    for (int64_t t = 0; t < move_ticks; ++t) {
      const StepOutput out = c.Step({});
      ASSERT_EQ(out.state, FsmState::kMoving) << "leg " << leg << " tick " << t;
      ASSERT_EQ(out.command.left_m_s, p.speed_m_s);
      ASSERT_EQ(out.command.right_m_s, p.speed_m_s);
    }
    EXPECT_NEAR(std::hypot(c.pose_odom().x_m - start.x_m, c.pose_odom().y_m - start.y_m), move_ticks * 0.001, 1e-9);
  }
}

TEST(Controller, DetectionOnlyWhileMovingForward) {
  Params p;
  p.rho = 0.1;  // big turns
  Controller c(p, 3);
  // IR high from the first tick: nothing happens while turning; the obstacle
  // is confirmed on the 5th tick of moving (the first reading + four more).
  int moving_ticks = 0;
  for (int t = 0; t < 2000; ++t) {
    const StepOutput out = c.Step({Ir(0, 1000)});
    if (Find(out, EventKind::kObstacleConfirmed)) {
      EXPECT_EQ(moving_ticks, 4);  // the first reading and 3 more moving, confirmed on the 5th
      return;
    }
    if (out.state == FsmState::kTurning) {
      ASSERT_EQ(moving_ticks, 0);
      ASSERT_TRUE(out.events.empty());
    } else {
      ASSERT_EQ(out.state, FsmState::kDebounce);
      ++moving_ticks;
    }
  }
  FAIL() << "never confirmed";
}

// §3.2 3.a: "letting robots take another four loops, meaning to move another
// 40ms ... If the ID of the sensor with largest value over 200 has changed or
// does not exist after 40ms, the program will return the new ID or force
// e-puck back to state 2.b."
TEST(Controller, DebounceFourMoreTicksThenTheIdWinningThenOrBackToMoving) {
  Controller c(StraightParams(), 1);
  for (int t = 0; t < 10; ++t) ASSERT_EQ(c.Step({}).state, FsmState::kMoving);
  for (int t = 0; t < 4; ++t) {  // the first reading and three more
    const StepOutput out = c.Step({Ir(7, 900)});
    ASSERT_EQ(out.state, FsmState::kDebounce);
    ASSERT_TRUE(out.events.empty());
    ASSERT_EQ(out.command.left_m_s, 0.1);  // keeps moving while confirming
  }
  const StepOutput gone = c.Step({});  // 40 ms on, nothing over 200: back to 2.b
  EXPECT_EQ(gone.state, FsmState::kMoving);
  EXPECT_TRUE(gone.events.empty());
  for (int t = 0; t < 4; ++t) ASSERT_TRUE(c.Step({Ir(7, 900)}).events.empty());
  const StepOutput out = c.Step({Ir(6, 950)});  // the id has changed: the new one
  const Event* e = Find(out, EventKind::kObstacleConfirmed);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->sensor, 6);
}

TEST(Controller, ConsecutiveDebounceStillSelectable) {
  Params p = StraightParams();
  p.debounce_mode = wire::DebounceMode::kConsecutive;
  Controller c(p, 1);
  for (int t = 0; t < 10; ++t) c.Step({});
  for (int t = 0; t < 3; ++t) ASSERT_TRUE(c.Step({Ir(7, 900)}).events.empty());
  const Event* e = Find(c.Step({Ir(7, 900)}), EventKind::kObstacleConfirmed);  // the 4th
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->sensor, 7);
}

TEST(Controller, MaxSensorWinsAndBackSensorsAreIgnored) {
  Controller c(StraightParams(), 1);
  c.Step({});
  std::array<uint16_t, 8> ir{};
  ir[3] = 4095;
  ir[4] = 4095;
  for (int t = 0; t < 20; ++t) ASSERT_EQ(c.Step({ir}).state, FsmState::kMoving);
  ir[1] = 300;
  ir[2] = 700;
  StepOutput out;
  for (int t = 0; t < 5; ++t) out = c.Step({ir});
  const Event* e = Find(out, EventKind::kObstacleConfirmed);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->sensor, 2);
}

// Confirms an obstacle on `sensor`, then returns the controller in camera wait.
struct Confirmed {
  Controller c;
  wire::Pose2D at_confirm;
  int face_ticks = 0;
  StepOutput last;
};

Confirmed ConfirmOn(int sensor, Params p = StraightParams()) {
  Confirmed r{Controller(p, 1), {}, 0, {}};
  for (int t = 0; t < 50; ++t) r.c.Step({});
  StepOutput out;
  for (int t = 0; t < 5; ++t) out = r.c.Step({Ir(sensor, 1000)});
  r.at_confirm = Find(out, EventKind::kObstacleConfirmed)->pose_odom;
  while (out.state == FsmState::kFaceObstacle) {
    ++r.face_ticks;
    out = r.c.Step({});
  }
  r.last = out;
  return r;
}

TEST(Controller, TurnsToFaceTheObstacleAsTable3_1) {
  const std::map<int, double> table{{0, 0.0}, {1, -60.0}, {2, -90.0}, {5, 90.0}, {6, 60.0}, {7, 0.0}};
  for (const auto& [sensor, deg] : table) {
    Confirmed r = ConfirmOn(sensor);
    EXPECT_EQ(r.face_ticks, std::abs(deg)) << sensor;  // 1 deg per tick
    EXPECT_EQ(r.last.state, FsmState::kCameraWait) << sensor;
    EXPECT_TRUE(r.last.command.camera_request) << sensor;
    EXPECT_EQ(r.last.command.left_m_s, 0.0);
    EXPECT_NEAR(WrapToPi(r.c.pose_odom().yaw_rad - r.at_confirm.yaw_rad), DegToRad(deg), 1e-9) << sensor;
  }
}

// §3.2 3.b: "if the condition is either "not boundary not robot" or "robot",
// the obstacle is a robot; if neither of the two conditions has been
// fulfilled, it is the boundary."
TEST(Controller, CameraClassificationMapping) {
  const std::map<CameraClass, ObstacleKind> mapping{{CameraClass::kRobot, ObstacleKind::kRobot},
                                                    {CameraClass::kNeither, ObstacleKind::kRobot},
                                                    {CameraClass::kBoundary, ObstacleKind::kBoundary}};
  for (const auto& [camera, kind] : mapping) {
    Confirmed r = ConfirmOn(0);
    ASSERT_EQ(r.c.Step({}).state, FsmState::kCameraWait);  // no answer yet: wait, stopped
    SensorFrame f;
    f.camera = camera;
    const StepOutput out = r.c.Step(f);
    const Event* e = Find(out, EventKind::kCameraResult);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->camera_class, camera);
    EXPECT_EQ(e->obstacle_kind, kind);
    const Event* stored = Find(out, EventKind::kPointStored);
    ASSERT_NE(stored, nullptr);
    EXPECT_EQ(stored->obstacle_kind, kind);
    EXPECT_EQ(r.c.memory().back().kind, kind);
    EXPECT_NE(Find(out, EventKind::kRepelObstacle), nullptr);
    EXPECT_EQ(out.state, FsmState::kRepelTurn);
  }
}

// The same sentence: no answer fulfils neither condition, so a camera timeout
// is the boundary; camera_none_robot selects the robot instead.
TEST(Controller, CameraTimeoutRepelsAnywayAsBoundary) {
  for (const bool none_robot : {false, true}) {
    Params p = StraightParams();
    p.camera_timeout_ticks = 7;
    p.camera_none_robot = none_robot;
    Confirmed r = ConfirmOn(0, p);  // the request tick
    for (int t = 1; t < 7; ++t) {
      const StepOutput out = r.c.Step({});
      ASSERT_EQ(out.state, FsmState::kCameraWait) << t;
      ASSERT_FALSE(out.command.camera_request);  // one request only
    }
    const StepOutput out = r.c.Step({});  // 7th tick without answer
    const Event* e = Find(out, EventKind::kCameraResult);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->camera_class, CameraClass::kNone);
    EXPECT_EQ(e->obstacle_kind, none_robot ? ObstacleKind::kRobot : ObstacleKind::kBoundary);
    EXPECT_EQ(out.state, FsmState::kRepelTurn);
  }
}

TEST(Controller, CollisionPointOffsetTextAndAppendix) {
  struct Case {
    wire::CollisionOffset offset;
    CameraClass camera;
    double offset_m;
  };
  const Params d;
  const Case cases[] = {
      {wire::CollisionOffset::kText, CameraClass::kRobot, d.detect_range_m + d.robot_radius_m},
      {wire::CollisionOffset::kText, CameraClass::kBoundary, d.detect_range_m + d.robot_radius_m},
      {wire::CollisionOffset::kAppendix, CameraClass::kRobot, 2 * d.robot_radius_m + d.detect_range_m},
      {wire::CollisionOffset::kAppendix, CameraClass::kBoundary, d.detect_range_m + d.impact_range_m},
  };
  for (const Case& k : cases) {
    Params p = StraightParams();
    p.collision_offset = k.offset;
    Confirmed r = ConfirmOn(6, p);  // faces +60 deg
    const wire::Pose2D facing = r.c.pose_odom();
    SensorFrame f;
    f.camera = k.camera;
    const Event* e = Find(r.c.Step(f), EventKind::kPointStored);
    ASSERT_NE(e, nullptr);
    EXPECT_NEAR(e->point_x_m, facing.x_m + k.offset_m * std::cos(facing.yaw_rad), 1e-12);
    EXPECT_NEAR(e->point_y_m, facing.y_m + k.offset_m * std::sin(facing.yaw_rad), 1e-12);
  }
}

TEST(Controller, RepelTurnThenMovesTheImpactRange) {
  Params p = StraightParams();
  p.repel_method = wire::RepelMethod::kSensorTable;
  Confirmed r = ConfirmOn(1, p);
  SensorFrame f;
  f.camera = CameraClass::kBoundary;
  StepOutput out = r.c.Step(f);
  const Event* e = Find(out, EventKind::kRepelObstacle);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->angle_rad, DegToRad(-120.0), 1e-12);
  int turn = 0, move = 0;
  while (out.state == FsmState::kRepelTurn) ++turn, out = r.c.Step({});
  while (out.state == FsmState::kRepelMove) ++move, out = r.c.Step({});
  EXPECT_EQ(turn, 120);
  EXPECT_EQ(move, 150);  // impact range 0.15 m at 1 mm per tick
  EXPECT_EQ(out.state, FsmState::kTurning == out.state ? FsmState::kTurning : FsmState::kMoving);
}

TEST(Controller, DuplicatePointIsNotStoredAgain) {
  Params p = StraightParams();
  p.repel_method = wire::RepelMethod::kSensorTable;
  Controller c(p, 1);
  for (int t = 0; t < 10; ++t) c.Step({});
  auto hit = [&](CameraClass camera) {
    StepOutput out;
    for (int t = 0; t < 5; ++t) out = c.Step({Ir(0, 1000)});  // sensor 0: no face turn
    SensorFrame f;
    f.camera = camera;
    return c.Step(f);
  };
  EXPECT_NE(Find(hit(CameraClass::kRobot), EventKind::kPointStored), nullptr);
  // Sensor 0 repel: right 90, so the next detection, during the repel move,
  // is ~0.1 m from the first point: within range of a robot point.
  for (int t = 0; t < 95; ++t) c.Step({});
  EXPECT_NE(Find(hit(CameraClass::kRobot), EventKind::kPointDuplicate), nullptr);
  // §3.3: "If the obstacle position is not within the impact range of any
  // existing record position" it is stored: a boundary there is not.
  for (int t = 0; t < 95; ++t) c.Step({});
  EXPECT_NE(Find(hit(CameraClass::kBoundary), EventKind::kPointDuplicate), nullptr);
  EXPECT_EQ(c.memory().size(), 1u);
}

// Figure 2-2 (§2.2.3): "When alpha is large than 90 degrees (absolute value),
// meaning the robot is not going towards the boundary, no repelling
// behaviour will be activated under this circumstance."
TEST(Controller, HeadingConcerningDoesNotRepelASideObstacle) {
  Params p = StraightParams();
  p.repel_method = wire::RepelMethod::kHeading;
  Controller c(p, 1);
  for (int t = 0; t < 10; ++t) c.Step({});
  for (const int side : {2, 5}) {  // at -90 and +90 deg
    for (int t = 0; t < 40; ++t) {
      const StepOutput out = c.Step({Ir(side, 1500)});
      ASSERT_TRUE(out.events.empty()) << side << " " << t;
      ASSERT_EQ(out.command.left_m_s, p.speed_m_s);  // moves on, no face turn
      ASSERT_EQ(out.command.right_m_s, p.speed_m_s);
    }
  }
  // Within 90 deg (IR1 at 60 deg): confirmed and faced.
  StepOutput out;
  for (int t = 0; t < 5; ++t) out = c.Step({Ir(1, 1500)});
  EXPECT_NE(Find(out, EventKind::kObstacleConfirmed), nullptr);
  EXPECT_EQ(out.state, FsmState::kFaceObstacle);
}

// Text 3.c / 5.b: "the distance is set to the value of impact range";
// appendix state 4: timer = BOUNDARYDISTANCE (100 mm) after every repel.
TEST(Controller, RepelDistanceIsTheImpactRangeOrTheAppendixs100mm) {
  for (const double repel_m : {0.0, 0.1}) {
    Params p = StraightParams();
    p.repel_method = wire::RepelMethod::kSensorTable;
    p.repel_distance_m = repel_m;
    Confirmed r = ConfirmOn(0, p);
    SensorFrame f;
    f.camera = CameraClass::kBoundary;
    StepOutput out = r.c.Step(f);
    while (out.state == FsmState::kRepelTurn) out = r.c.Step({});
    int move = 0;
    while (out.state == FsmState::kRepelMove) ++move, out = r.c.Step({});
    EXPECT_EQ(move, repel_m > 0.0 ? 100 : 150);
  }
}

TEST(Controller, BoundaryDistanceSetsTheBoundaryPointsRadius) {
  Params p = StraightParams();
  p.boundary_distance_m = 0.1;
  Controller c(p, 1);
  EXPECT_DOUBLE_EQ(c.collision_memory().boundary_range_m(), 0.1 + p.robot_radius_m);
  EXPECT_DOUBLE_EQ(c.collision_memory().range_m(), p.impact_range_m + p.robot_radius_m);
  Controller text(StraightParams(), 1);
  EXPECT_DOUBLE_EQ(text.collision_memory().boundary_range_m(), text.collision_memory().range_m());
}

// The dead-end escape (kRetreat): escape_repels obstacle repels close together
// in time and place turn the robot along the mean of their reversed facing
// headings and step escape_step_m.
TEST(Controller, RetreatLeavesAlongTheMeanOutwardDirection) {
  Params p = StraightParams();
  p.dead_end_escape = wire::DeadEndEscape::kRetreat;
  p.escape_repels = 3;
  p.escape_window_s = 30.0;
  p.escape_radius_m = 0.3;
  p.escape_step_m = 0.4;
  p.repel_method = wire::RepelMethod::kSensorTable;
  Controller c(p, 1);
  for (int t = 0; t < 10; ++t) c.Step({});
  std::vector<double> facing;
  const Event* repel = nullptr;
  StepOutput out;
  for (const int sensor : {1, 6, 1}) {  // walls at -60 and +60 deg, a V
    for (int t = 0; t < 5; ++t) out = c.Step({Ir(sensor, 1500)});
    while (out.state == FsmState::kFaceObstacle) out = c.Step({});
    facing.push_back(c.pose_odom().yaw_rad);
    SensorFrame f;
    f.camera = CameraClass::kBoundary;
    out = c.Step(f);
    repel = Find(out, EventKind::kRepelObstacle);
    ASSERT_NE(repel, nullptr);
    if (facing.size() < 3) {
      EXPECT_NEAR(repel->angle_rad, SensorTableTurnRad(sensor), 1e-12);  // the usual repel
      while (out.state == FsmState::kRepelTurn || out.state == FsmState::kRepelMove) out = c.Step({});
    }
  }
  double sx = 0.0, sy = 0.0;
  for (const double y : facing) sx -= std::cos(y), sy -= std::sin(y);
  const double out_yaw = std::atan2(sy, sx);
  EXPECT_NEAR(WrapToPi(repel->angle_rad - (out_yaw - facing.back())), 0.0, 1e-9);
  while (out.state == FsmState::kRepelTurn) out = c.Step({});
  EXPECT_NEAR(WrapToPi(c.pose_odom().yaw_rad - out_yaw), 0.0, DegToRad(0.6));
  int move = 0;
  while (out.state == FsmState::kRepelMove) ++move, out = c.Step({});
  EXPECT_EQ(move, 400);
}

TEST(Controller, RetreatOffIsTheThesis) {
  Params p = StraightParams();
  p.repel_method = wire::RepelMethod::kSensorTable;
  Controller c(p, 1);
  for (int t = 0; t < 10; ++t) c.Step({});
  for (int k = 0; k < 5; ++k) {
    StepOutput out;
    for (int t = 0; t < 5; ++t) out = c.Step({Ir(1, 1500)});
    while (out.state == FsmState::kFaceObstacle) out = c.Step({});
    SensorFrame f;
    f.camera = CameraClass::kBoundary;
    out = c.Step(f);
    EXPECT_NEAR(Find(out, EventKind::kRepelObstacle)->angle_rad, DegToRad(-120.0), 1e-12) << k;
    while (out.state == FsmState::kRepelTurn) out = c.Step({});
    for (int t = 0; t < 20 && out.state == FsmState::kRepelMove; ++t) out = c.Step({});
  }
}

TEST(Controller, TimeOdometryIntegratesExactlyTheCommands) {
  Controller c(Params{}, 11);
  wire::Pose2D expect;
  for (int t = 0; t < 5000; ++t) {
    SensorFrame f;
    if (t % 900 > 880) f.ir = Ir(2, 900);
    if (c.state() == FsmState::kCameraWait) f.camera = CameraClass::kBoundary;
    const StepOutput out = c.Step(f);
    const double v = (out.command.left_m_s + out.command.right_m_s) / 2.0;
    const double w = (out.command.right_m_s - out.command.left_m_s) / c.params().axle_m;
    ASSERT_TRUE(v == 0.0 || w == 0.0) << "thesis motions are pure moves or pure turns";
    expect.x_m += v * 0.01 * std::cos(expect.yaw_rad);
    expect.y_m += v * 0.01 * std::sin(expect.yaw_rad);
    expect.yaw_rad = WrapToPi(expect.yaw_rad + w * 0.01);
    ASSERT_NEAR(out.pose_odom.x_m, expect.x_m, 1e-9);
    ASSERT_NEAR(out.pose_odom.y_m, expect.y_m, 1e-9);
    ASSERT_NEAR(std::abs(WrapToPi(out.pose_odom.yaw_rad - expect.yaw_rad)), 0.0, 1e-9);
  }
}

TEST(Controller, EncoderOdometryFollowsTheStepCounters) {
  Params p;
  p.odometry = wire::OdometryMode::kEncoder;
  Controller c(p, 5);
  // A body whose wheels do exactly what they are told, reporting steps.
  const double m_per_step = 2 * kPi * p.wheel_radius_m / p.steps_per_rev;
  double left_m = 0.0, right_m = 0.0;
  WheelCommand cmd;
  for (int t = 0; t < 3000; ++t) {
    left_m += cmd.left_m_s * 0.01;
    right_m += cmd.right_m_s * 0.01;
    SensorFrame f;
    f.steps = std::array<int32_t, 2>{static_cast<int32_t>(std::lround(left_m / m_per_step)),
                                     static_cast<int32_t>(std::lround(right_m / m_per_step))};
    cmd = c.Step(f).command;
  }
  // Compare with a time-odometry controller of the same seed (same decisions:
  // no obstacles): the encoder pose lags one tick and is quantised to steps.
  Controller reference(Params{}, 5);
  for (int t = 0; t < 2999; ++t) reference.Step({});
  EXPECT_NEAR(c.pose_odom().x_m, reference.pose_odom().x_m, 0.002);
  EXPECT_NEAR(c.pose_odom().y_m, reference.pose_odom().y_m, 0.002);
  EXPECT_NEAR(std::abs(WrapToPi(c.pose_odom().yaw_rad - reference.pose_odom().yaw_rad)), 0.0, 0.02);
  EXPECT_GT(c.odom_distance_m(), 1.0);
}

TEST(Controller, EncoderOdometryWithoutStepsThrows) {
  Params p;
  p.odometry = wire::OdometryMode::kEncoder;
  Controller c(p, 5);
  EXPECT_THROW(c.Step({}), std::runtime_error);
}

TEST(Controller, BraitenbergRepelTurnsAwayUntilClear) {
  Params p = StraightParams();
  p.repel_method = wire::RepelMethod::kBraitenberg;
  p.braitenberg_gain = 1e-5;
  Confirmed r = ConfirmOn(0, p);
  SensorFrame f;
  f.camera = CameraClass::kRobot;
  f.ir = Ir(0, 1000);  // front-right still sees it
  StepOutput out = r.c.Step(f);
  ASSERT_EQ(out.state, FsmState::kRepelTurn);
  const double yaw0 = r.c.pose_odom().yaw_rad;
  int ticks = 0;
  while (out.state == FsmState::kRepelTurn && ticks < 1000) {
    out = r.c.Step({ticks < 30 ? Ir(0, 1000) : std::array<uint16_t, 8>{}});
    ++ticks;
  }
  EXPECT_EQ(out.state, FsmState::kRepelMove);
  const double turned = WrapToPi(r.c.pose_odom().yaw_rad - yaw0);
  EXPECT_GT(turned, kPi / 2.0 - 0.05);  // turned left (away from the right-side obstacle), >= 90 deg
}

// A small closed-loop world: the robot (its odometry is exact here) in a
// 0.8 m square box with a parked robot at (0.15, 0.15). IR reads 1000 on a
// sensor whose ray meets a wall or the parked robot within 2 cm of the rim;
// the camera answers 3 ticks after a request: robot when the parked robot is near.
struct BoxWorld {
  const std::array<double, 8> bearing_deg{-17.2, -45.8, -90, -151.5, 151.5, 90, 45.8, 17.2};
  const double lo = -0.4, hi = 0.4, parked_x = 0.15, parked_y = 0.15, r = 0.035;

  bool RayHits(const wire::Pose2D& pose, double bearing, double reach) const {
    const double a = pose.yaw_rad + bearing;
    const double cos_a = std::cos(a), sin_a = std::sin(a);  // once per ray, not per step
    for (double s = 0.0; s <= reach; s += 0.002) {
      const double x = pose.x_m + (r + s) * cos_a, y = pose.y_m + (r + s) * sin_a;
      if (std::hypot(x - parked_x, y - parked_y) < r) return true;
      if (x < lo || x > hi || y < lo || y > hi) return true;
    }
    return false;
  }

  // What the robot at `pose` senses; the camera's answer when `answer_due`.
  SensorFrame Sense(const wire::Pose2D& pose, bool answer_due) const {
    SensorFrame f;
    for (int i = 0; i < 8; ++i) {
      if (RayHits(pose, DegToRad(bearing_deg[i]), 0.02)) f.ir[i] = 1000;
    }
    if (answer_due) {
      // The parked robot when it is what the robot bumped into (a wrong
      // "boundary" there would, de-duplicated against any kind, keep every
      // later robot point at that spot out of the memory).
      const bool robot = std::hypot(pose.x_m - parked_x, pose.y_m - parked_y) < 2 * r + 0.04;
      f.camera = robot ? CameraClass::kRobot : CameraClass::kBoundary;
    }
    return f;
  }
};

// Checks the memory and banned-area rules on every event of a long run in the box world.
TEST(Controller, BoxWorldInvariants) {
#if defined(__SOFTFP__)
  // 200,000 ticks of ray casting: 0.2 s on x86-64, 65 s under qemu-aarch64,
  // over 600 s under qemu-arm soft-float (each floating-point operation a
  // call). The rules are architecture-independent; the golden trace checks the
  // arithmetic on armel.
  GTEST_SKIP() << "too slow under soft-float emulation (runs on the host and arm64)";
#endif
  Params p;
  p.memory_time_s = 20.0;
  Controller c(p, 2024);
  const BoxWorld world;
  int64_t request_tick = -1;
  std::map<std::pair<long, long>, uint64_t> escaped_at;  // robot points, by position in um
  int banned = 0, forgotten = 0, stored = 0;
  for (int t = 0; t < 200000; ++t) {
    const StepOutput out = c.Step(world.Sense(c.pose_odom(), request_tick >= 0 && t == request_tick + 3));
    if (out.command.camera_request) request_tick = t;
    for (const Event& e : out.events) {
      const auto key = std::make_pair(std::lround(e.point_x_m * 1e6), std::lround(e.point_y_m * 1e6));
      switch (e.kind) {
        case EventKind::kPointStored: ++stored; break;
        case EventKind::kPointEscaped:
          if (e.obstacle_kind == ObstacleKind::kRobot) escaped_at[key] = c.tick();
          break;
        case EventKind::kPointForgotten:
          ASSERT_EQ(e.obstacle_kind, ObstacleKind::kRobot) << "boundary points never expire";
          ASSERT_TRUE(escaped_at.count(key));
          ASSERT_EQ(c.tick() - escaped_at[key], 2000u) << "forgotten exactly memory_time after escape";
          ++forgotten;
          break;
        case EventKind::kRepelBanned: {
          ASSERT_EQ(e.obstacle_kind, ObstacleKind::kRobot);  // text rule
          const double dx = e.point_x_m - e.pose_odom.x_m, dy = e.point_y_m - e.pose_odom.y_m;
          ASSERT_LE(std::hypot(dx, dy), p.impact_range_m + p.robot_radius_m + 1e-12);
          const double alpha = WrapToPi(std::atan2(dy, dx) - e.pose_odom.yaw_rad);
          ASSERT_LT(std::abs(alpha), kPi / 2.0);
          ASSERT_NEAR(e.angle_rad, HeadingConcerningTurnRad(alpha), 1e-12);
          ASSERT_TRUE(alpha <= 0.0 || e.angle_rad < 0.0) << "point on the left: turn right";
          ASSERT_TRUE(alpha > 0.0 || e.angle_rad > 0.0) << "point on the right: turn left";
          ++banned;
          break;
        }
        default: break;
      }
    }
    for (const MemoryPoint& m : c.memory()) {
      ASSERT_TRUE(m.kind == ObstacleKind::kBoundary ? m.countdown_ticks == -1 : true);
      ASSERT_TRUE(m.escaped || m.countdown_ticks == -1) << "countdown only after escape";
    }
  }
  // The run must actually exercise the rules it checks.
  RecordProperty("stored", stored);
  RecordProperty("forgotten", forgotten);
  RecordProperty("banned", banned);
  EXPECT_GT(stored, 20);
  EXPECT_GT(forgotten, 3);
  EXPECT_GT(banned, 3);
}

}  // namespace
}  // namespace swarm::controller
