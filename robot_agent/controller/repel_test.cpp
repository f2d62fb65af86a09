#include "robot_agent/controller/repel.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/angles.h"

namespace swarm::controller {
namespace {

TEST(FaceTurn, Table3_1) {
  EXPECT_EQ(FaceTurnRad(0), 0.0);
  EXPECT_NEAR(FaceTurnRad(1), DegToRad(-60.0), 1e-15);  // turn right 60
  EXPECT_NEAR(FaceTurnRad(2), DegToRad(-90.0), 1e-15);  // turn right 90
  EXPECT_NEAR(FaceTurnRad(5), DegToRad(90.0), 1e-15);   // turn left 90
  EXPECT_NEAR(FaceTurnRad(6), DegToRad(60.0), 1e-15);   // turn left 60
  EXPECT_EQ(FaceTurnRad(7), 0.0);
}

TEST(HeadingConcerning, BetaIsPiMinusTwoAlphaAwayFromTheObstacle) {
  for (double alpha_deg = -89.0; alpha_deg <= 89.0; alpha_deg += 1.0) {
    const double alpha = DegToRad(alpha_deg);
    const double beta = HeadingConcerningTurnRad(alpha);
    EXPECT_NEAR(std::abs(beta), kPi - 2.0 * std::abs(alpha), 1e-12) << alpha_deg;
    if (alpha_deg > 0) {
      EXPECT_LT(beta, 0.0) << "obstacle on the left: turn right";
    }
    if (alpha_deg < 0) {
      EXPECT_GT(beta, 0.0) << "obstacle on the right: turn left";
    }
    // After the turn the obstacle is behind (at least 90 deg off the heading).
    EXPECT_GE(std::abs(WrapToPi(alpha - beta)), kPi / 2.0 - 1e-12) << alpha_deg;
  }
  EXPECT_NEAR(HeadingConcerningTurnRad(0.0), kPi, 1e-15);
}

// §3.2: "the smaller the included angle, the larger the repel angle will be"
// (Figure 2-2's beta = pi - 2 alpha) is the default; §3.3 5.a's "the larger the
// included angle between the robot heading and the obstacle direction, the
// more the robot will turn" is kTangent, and the appendix's arithmetic kAppendix.
TEST(BannedRepelTurn, ReflectTangentAndAppendix) {
  for (double alpha_deg = -85.0; alpha_deg <= 85.0; alpha_deg += 5.0) {
    const double alpha = DegToRad(alpha_deg);
    EXPECT_EQ(BannedRepelTurnRad(wire::BannedTurn::kReflect, alpha), HeadingConcerningTurnRad(alpha));
    const double tangent = BannedRepelTurnRad(wire::BannedTurn::kTangent, alpha);
    EXPECT_NEAR(std::abs(tangent), 2.0 * std::abs(alpha), 1e-12) << alpha_deg;
    if (alpha_deg != 0.0) {
      EXPECT_LT(tangent * alpha, 0.0) << "away from the point";
    }
  }
  // if (A > 0) ang2repel = 180 - 2A; else ang2repel = -180 - 2A; wraptoPI
  EXPECT_NEAR(BannedRepelTurnRad(wire::BannedTurn::kAppendix, DegToRad(30.0)), DegToRad(120.0), 1e-12);
  EXPECT_NEAR(BannedRepelTurnRad(wire::BannedTurn::kAppendix, DegToRad(-30.0)), DegToRad(-120.0), 1e-12);
  EXPECT_NEAR(BannedRepelTurnRad(wire::BannedTurn::kAppendix, 0.0), DegToRad(-180.0), 1e-12);
  EXPECT_NEAR(BannedRepelTurnRad(wire::BannedTurn::kAppendix, DegToRad(-60.0)), DegToRad(-60.0), 1e-12);
}

TEST(HeadingConcerningRepel, OnlyWithinNinetyDegreesOfTheHeading) {
  wire::ControllerParams p;
  p.repel_method = wire::RepelMethod::kHeading;
  for (const int s : {0, 1, 6, 7}) EXPECT_TRUE(RepelsObstacleAt(p, s)) << s;
  for (const int s : {2, 5}) EXPECT_FALSE(RepelsObstacleAt(p, s)) << s;
  p.repel_method = wire::RepelMethod::kTurnBack;
  for (const int s : {0, 1, 2, 5, 6, 7}) EXPECT_TRUE(RepelsObstacleAt(p, s)) << s;
}

// heading_side_repel: the rule before Figure 2-2 was followed, kept to
// measure what the rule changes (experiments/fig4_2_side.yaml).
TEST(HeadingConcerningRepel, SideRepelSelectsEveryDetection) {
  wire::ControllerParams p;
  p.repel_method = wire::RepelMethod::kHeading;
  p.heading_side_repel = true;
  for (const int s : {0, 1, 2, 5, 6, 7}) EXPECT_TRUE(RepelsObstacleAt(p, s)) << s;
}

TEST(SensorTable, Appendix8_1RepelGeneral) {
  EXPECT_NEAR(SensorTableTurnRad(0), DegToRad(-90.0), 1e-15);
  EXPECT_NEAR(SensorTableTurnRad(1), DegToRad(-120.0), 1e-15);
  EXPECT_NEAR(SensorTableTurnRad(2), DegToRad(-90.0), 1e-15);
  EXPECT_NEAR(SensorTableTurnRad(5), DegToRad(90.0), 1e-15);
  EXPECT_NEAR(SensorTableTurnRad(6), DegToRad(120.0), 1e-15);
  EXPECT_NEAR(SensorTableTurnRad(7), DegToRad(90.0), 1e-15);
}

// Angle of the new heading relative to the "opposite of the obstacle"
// direction, which after facing it is a turn of pi.
double FromOpposite(double turn_rad) { return WrapToPi(turn_rad - kPi); }

TEST(TurnBack, UniformWithinThirtyDegreesOfOpposite) {
  wire::ControllerParams p;
  p.repel_method = wire::RepelMethod::kTurnBack;
  Rng rng(5);
  constexpr int kN = 100000;
  double sum = 0.0, sum_sq = 0.0;
  int left_half = 0;
  for (int i = 0; i < kN; ++i) {
    const double d = FromOpposite(ObstacleRepelTurnRad(p, 2, rng));
    ASSERT_LE(std::abs(d), DegToRad(30.0) + 1e-12);
    sum += d;
    sum_sq += d * d;
    left_half += d > 0.0;
  }
  // U(-a, a): mean 0, variance a^2/3. sd of the mean a/sqrt(3N) ~ 0.001 rad.
  const double a = DegToRad(30.0);
  EXPECT_NEAR(sum / kN, 0.0, 0.006);
  EXPECT_NEAR(sum_sq / kN, a * a / 3.0, 0.004);
  EXPECT_NEAR(static_cast<double>(left_half) / kN, 0.5, 0.01);
}

TEST(RandomRange, UniformOverTheWidthAroundOpposite) {
  wire::ControllerParams p;
  p.repel_method = wire::RepelMethod::kRandomRange;
  p.random_range_width_rad = DegToRad(180.0);  // the appendix's repelcollision 90..270 deg
  Rng rng(6);
  constexpr int kN = 100000;
  int bins[4] = {0, 0, 0, 0};
  for (int i = 0; i < kN; ++i) {
    const double d = FromOpposite(ObstacleRepelTurnRad(p, 5, rng));
    ASSERT_LE(std::abs(d), DegToRad(90.0) + 1e-12);
    ++bins[std::min(3, static_cast<int>((d + kPi / 2.0) / (kPi / 4.0)))];
  }
  // Four equal bins of 45 deg: each 0.25, binomial sd 0.0014.
  for (int b : bins) EXPECT_NEAR(static_cast<double>(b) / kN, 0.25, 0.008);
}

TEST(HeadingConcerningRepel, ObstacleRepelTurnsFromTheFacingHeading) {
  wire::ControllerParams p;
  p.repel_method = wire::RepelMethod::kHeading;
  Rng rng(1);
  // Sensor 6 (left 60): travel-frame target -(180 - 120) = -60, from facing +60: -120.
  EXPECT_NEAR(ObstacleRepelTurnRad(p, 6, rng), DegToRad(-120.0), 1e-12);
  EXPECT_NEAR(ObstacleRepelTurnRad(p, 1, rng), DegToRad(120.0), 1e-12);
  EXPECT_NEAR(ObstacleRepelTurnRad(p, 2, rng), DegToRad(90.0), 1e-12);
  EXPECT_NEAR(ObstacleRepelTurnRad(p, 5, rng), DegToRad(-90.0), 1e-12);
  EXPECT_NEAR(std::abs(ObstacleRepelTurnRad(p, 0, rng)), kPi, 1e-12);  // head-on: turn back
}

TEST(SensorTableRepel, IsDeterministic) {
  wire::ControllerParams p;
  p.repel_method = wire::RepelMethod::kSensorTable;
  Rng rng(1);
  for (int s : {0, 1, 2, 5, 6, 7}) EXPECT_EQ(ObstacleRepelTurnRad(p, s, rng), SensorTableTurnRad(s));
}

TEST(Braitenberg, TurnsAwayFromTheStrongerSide) {
  std::array<uint16_t, 8> right_obstacle{};
  right_obstacle[1] = 1000;  // front-right
  WheelSpeeds w = BraitenbergWheels(right_obstacle, 1e-6, 0.05);
  EXPECT_LT(w.left_m_s, 0.0);
  EXPECT_GT(w.right_m_s, 0.0);  // turns left, away
  EXPECT_NEAR(w.right_m_s, 10 * 1000 * 1e-6, 1e-12);
  std::array<uint16_t, 8> left_obstacle{};
  left_obstacle[6] = 1000;
  w = BraitenbergWheels(left_obstacle, 1e-6, 0.05);
  EXPECT_GT(w.left_m_s, 0.0);
  EXPECT_LT(w.right_m_s, 0.0);  // turns right
}

TEST(Braitenberg, ClampsAndBreaksSymmetry) {
  std::array<uint16_t, 8> strong{};
  strong[0] = 4095;
  const WheelSpeeds w = BraitenbergWheels(strong, 1e-3, 0.03);
  EXPECT_EQ(w.left_m_s, -0.03);
  EXPECT_EQ(w.right_m_s, 0.03);
  std::array<uint16_t, 8> ahead{};
  ahead[0] = 800;
  ahead[7] = 800;  // cancels: turn left in place at the clamp speed
  const WheelSpeeds s = BraitenbergWheels(ahead, 1e-4, 0.03);
  EXPECT_EQ(s.left_m_s, -0.03);
  EXPECT_EQ(s.right_m_s, 0.03);
}

}  // namespace
}  // namespace swarm::controller
