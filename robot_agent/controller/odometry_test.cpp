#include "robot_agent/controller/odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/angles.h"

namespace swarm::controller {
namespace {

constexpr double kAxle = 0.053, kWheelRadius = 0.0205;
constexpr double kDt = 0.01;
const double kTurnRate = DegToRad(100.0);           // 1 deg per tick
const double kTurnWheel = kTurnRate * kAxle / 2.0;  // wheel speed of a turn in place

TEST(TimeOdometry, ForwardIsExactlyOneMillimetrePerTick) {
  Odometry odom(kAxle, kWheelRadius, 1000);
  for (int t = 1; t <= 100; ++t) {
    odom.IntegrateCommand(0.1, 0.1, kDt);
    ASSERT_NEAR(odom.pose().x_m, 0.001 * t, 1e-12);
    ASSERT_EQ(odom.pose().y_m, 0.0);
    ASSERT_EQ(odom.pose().yaw_rad, 0.0);
  }
  EXPECT_NEAR(odom.distance_m(), 0.1, 1e-12);
}

TEST(TimeOdometry, TurnIsExactlyOneDegreePerTickInPlace) {
  Odometry odom(kAxle, kWheelRadius, 1000);
  for (int t = 1; t <= 90; ++t) {
    odom.IntegrateCommand(-kTurnWheel, kTurnWheel, kDt);  // left
    ASSERT_NEAR(odom.pose().yaw_rad, DegToRad(t), 1e-12);
    ASSERT_NEAR(odom.pose().x_m, 0.0, 1e-15);
    ASSERT_NEAR(odom.pose().y_m, 0.0, 1e-15);
  }
  for (int t = 1; t <= 180; ++t) odom.IntegrateCommand(kTurnWheel, -kTurnWheel, kDt);  // right
  EXPECT_NEAR(odom.pose().yaw_rad, DegToRad(-90.0), 1e-12);
  EXPECT_EQ(odom.distance_m(), 0.0);
}

TEST(TimeOdometry, YawWrapsAndHeadingDrivesPosition) {
  Odometry odom(kAxle, kWheelRadius, 1000);
  for (int t = 0; t < 270; ++t) odom.IntegrateCommand(-kTurnWheel, kTurnWheel, kDt);
  EXPECT_NEAR(odom.pose().yaw_rad, DegToRad(-90.0), 1e-9);  // 270 deg left == -90
  for (int t = 0; t < 50; ++t) odom.IntegrateCommand(0.1, 0.1, kDt);
  EXPECT_NEAR(odom.pose().x_m, 0.0, 1e-9);
  EXPECT_NEAR(odom.pose().y_m, -0.05, 1e-9);
}

TEST(EncoderOdometry, StraightFromStepCounts) {
  Odometry odom(kAxle, kWheelRadius, 1000);
  odom.IntegrateSteps({500, -300});  // reference only, whatever the counters hold
  EXPECT_EQ(odom.pose(), wire::Pose2D{});
  odom.IntegrateSteps({1500, 700});  // one revolution each
  const double circumference = 2.0 * kPi * kWheelRadius;
  EXPECT_NEAR(odom.pose().x_m, circumference, 1e-12);
  EXPECT_NEAR(odom.pose().y_m, 0.0, 1e-12);
  EXPECT_NEAR(odom.pose().yaw_rad, 0.0, 1e-12);
}

TEST(EncoderOdometry, TurnInPlaceFromStepCounts) {
  Odometry odom(kAxle, kWheelRadius, 1000);
  odom.IntegrateSteps({0, 0});
  // Turn left 90 deg: each wheel travels axle/2 * pi/2.
  const double wheel_m = kAxle / 2.0 * kPi / 2.0;
  const double steps = wheel_m / (2.0 * kPi * kWheelRadius) * 1000.0;  // 323.17
  odom.IntegrateSteps({-static_cast<int32_t>(std::lround(steps)), static_cast<int32_t>(std::lround(steps))});
  const double quantised = std::lround(steps) * 2.0 * kPi * kWheelRadius / 1000.0;
  EXPECT_NEAR(odom.pose().yaw_rad, 2.0 * quantised / kAxle, 1e-12);
  EXPECT_NEAR(odom.pose().yaw_rad, kPi / 2.0, 0.003);  // within half a step
  EXPECT_NEAR(odom.pose().x_m, 0.0, 1e-12);
}

TEST(EncoderOdometry, ArcAndCounterWrapAround) {
  Odometry odom(kAxle, kWheelRadius, 1000);
  odom.IntegrateSteps({INT32_MAX - 10, 0});
  odom.IntegrateSteps({INT32_MIN + 89, 0});  // left +100 steps across the wrap
  const double left_m = 100 * 2.0 * kPi * kWheelRadius / 1000.0;
  const double dyaw = -left_m / kAxle;
  EXPECT_NEAR(odom.pose().yaw_rad, dyaw, 1e-12);
  const double radius = (left_m / 2.0) / dyaw;
  EXPECT_NEAR(odom.pose().x_m, radius * std::sin(dyaw), 1e-12);
  EXPECT_NEAR(odom.pose().y_m, -radius * (std::cos(dyaw) - 1.0), 1e-12);
  EXPECT_NEAR(odom.distance_m(), left_m / 2.0, 1e-12);
}

// Calibration (`swarm-gs calibrate`): a known straight run gives the
// corrected distance, and the asymmetry curves it.
TEST(CalibratedOdometry, StraightRunGivesTheCorrectedDistanceAndCurvature) {
  wire::OdometryCalibration cal;
  cal.distance_scale = 0.8;
  cal.curvature_rad_per_m = 0.1;
  Odometry odom(kAxle, kWheelRadius, 1000, cal);
  for (int t = 0; t < 500; ++t) odom.IntegrateCommand(0.1, 0.1, kDt);  // 0.5 m commanded
  EXPECT_NEAR(odom.distance_m(), 0.4, 1e-9);
  EXPECT_NEAR(odom.pose().yaw_rad, 0.04, 1e-9);  // 0.1 rad/m over 0.4 m
  // On the arc of radius 10 m: chord 2 R sin(theta / 2) along theta / 2.
  EXPECT_NEAR(std::hypot(odom.pose().x_m, odom.pose().y_m), 2.0 * 10.0 * std::sin(0.02), 1e-9);
}

TEST(CalibratedOdometry, TurnScaleCorrectsATurnInPlaceInBothModes) {
  wire::OdometryCalibration cal;
  cal.turn_scale = 1.1;
  Odometry time_odom(kAxle, kWheelRadius, 1000, cal);
  for (int t = 0; t < 45; ++t) time_odom.IntegrateCommand(-kTurnWheel, kTurnWheel, kDt);
  EXPECT_NEAR(time_odom.pose().yaw_rad, 1.1 * DegToRad(45), 1e-9);
  Odometry enc_odom(kAxle, kWheelRadius, 1000, cal);
  enc_odom.IntegrateSteps({0, 0});
  enc_odom.IntegrateSteps({-100, 100});  // nominal: 2 * 100 steps * 2 pi r / 1000 / axle
  const double nominal = 2.0 * 100.0 * 2.0 * kPi * kWheelRadius / 1000.0 / kAxle;
  EXPECT_NEAR(enc_odom.pose().yaw_rad, 1.1 * nominal, 1e-9);
}

TEST(CalibratedOdometry, NeutralCalibrationIsTheNominalModelBitForBit) {
  Odometry plain(kAxle, kWheelRadius, 1000);
  Odometry neutral(kAxle, kWheelRadius, 1000, wire::OdometryCalibration{});
  for (int t = 0; t < 300; ++t) {
    const double l = t % 3 == 0 ? -kTurnWheel : 0.1, r = t % 3 == 0 ? kTurnWheel : 0.1;
    plain.IntegrateCommand(l, r, kDt);
    neutral.IntegrateCommand(l, r, kDt);
  }
  EXPECT_EQ(plain.pose().x_m, neutral.pose().x_m);
  EXPECT_EQ(plain.pose().yaw_rad, neutral.pose().yaw_rad);
}

TEST(CalibratedOdometry, RefusesABadCalibrationNamingTheField) {
  wire::OdometryCalibration cal;
  cal.turn_scale = -1.0;
  EXPECT_THROW(
      {
        try {
          ValidatedCalibration(cal);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "OdometryCalibration.turn_scale = -1: must be in (0, 10)");
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace swarm::controller
