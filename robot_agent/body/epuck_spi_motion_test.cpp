#include "robot_agent/body/epuck_spi_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace swarm::body {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(WheelSpeedsToSteps, ThesisForwardSpeedIs600) {
  // The controller moves 1 mm per 10 ms tick: 0.1 m/s on both wheels.
  EXPECT_EQ(WheelSpeedsToSteps(0.1, 0.1, {}), (StepCommand{600, 600, false}));
  EXPECT_EQ(WheelSpeedsToSteps(-0.05, -0.05, {}), (StepCommand{-300, -300, false}));
}

TEST(WheelSpeedsToSteps, ThesisTurnSpeedIs410) {
  // Turning 1 deg per tick (100 deg/s) in place with the controller's 53 mm axle.
  const double wheel = 100.0 * kDeg * 0.053 / 2.0;
  EXPECT_EQ(WheelSpeedsToSteps(-wheel, wheel, {}), (StepCommand{-410, 410, false}));  // counter-clockwise
  EXPECT_EQ(WheelSpeedsToSteps(wheel, -wheel, {}), (StepCommand{410, -410, false}));
}

TEST(WheelSpeedsToSteps, UsesTheRobotsOwnCalibration) {
  MotionCalibration c;
  c.forward_command_steps_s = 700;  // this robot is slower: needs 700 for 10 cm/s
  c.turn_command_steps_s = 380;
  EXPECT_EQ(WheelSpeedsToSteps(0.1, 0.1, c).left_steps_s, 700);
  const double wheel = 100.0 * kDeg * 0.053 / 2.0;
  EXPECT_EQ(WheelSpeedsToSteps(-wheel, wheel, c).right_steps_s, 380);
}

TEST(WheelSpeedsToSteps, ScalesBothWheelsToKeepTheCurvature) {
  // 0.2 m/s straight plus a turn: 1200 forward +/- 410 would exceed 800.
  const double wheel = 100.0 * kDeg * 0.053 / 2.0;
  const StepCommand s = WheelSpeedsToSteps(0.2 - wheel, 0.2 + wheel, {});
  EXPECT_TRUE(s.scaled);
  EXPECT_EQ(s.right_steps_s, 800);
  EXPECT_NEAR(static_cast<double>(s.left_steps_s) / s.right_steps_s, (1200.0 - 410.0) / (1200.0 + 410.0), 0.002);
  MotionCalibration c;
  c.max_command_steps_s = 500;
  EXPECT_EQ(WheelSpeedsToSteps(1.0, 1.0, c), (StepCommand{500, 500, true}));
}

TEST(WheelSpeedsToSteps, NonFiniteSpeedsStopTheWheels) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(WheelSpeedsToSteps(nan, 0.1, {}), (StepCommand{0, 0, false}));
  EXPECT_EQ(WheelSpeedsToSteps(0.1, std::numeric_limits<double>::infinity(), {}), (StepCommand{0, 0, false}));
}

TEST(StepCounterUnwrapper, CountsFromTheFirstReadingAcrossTheWrap) {
  StepCounterUnwrapper u;
  EXPECT_EQ(u.Update(32000, -32000), (std::array<int32_t, 2>{0, 0}));
  EXPECT_EQ(u.Update(32767, -32768), (std::array<int32_t, 2>{767, -768}));
  EXPECT_EQ(u.Update(-32768, 32767), (std::array<int32_t, 2>{768, -769}));   // both wrapped
  EXPECT_EQ(u.Update(-32000, 32000), (std::array<int32_t, 2>{1536, -1536}));
  u.Reset();
  EXPECT_EQ(u.Update(5, 5), (std::array<int32_t, 2>{0, 0}));
}

TEST(StepCounterUnwrapper, LongRunsExceedSixteenBits) {
  StepCounterUnwrapper u;
  int16_t raw = 0;
  u.Update(raw, raw);
  std::array<int32_t, 2> total{};
  for (int i = 0; i < 10000; ++i) {  // 10000 ticks of 8 steps = 80000 steps
    raw = static_cast<int16_t>(static_cast<uint16_t>(raw) + 8);
    total = u.Update(raw, static_cast<int16_t>(-raw));
  }
  EXPECT_EQ(total[0], 80000);
  EXPECT_EQ(total[1], -80000);
}

}  // namespace
}  // namespace swarm::body
