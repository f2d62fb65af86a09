#include "sim_agents/arena.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/test_util.h"

namespace swarm::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(Arena, RectangleWallsAndArea) {
  const Arena a = Arena::Rectangle(1.5, 1.0);
  EXPECT_EQ(a.walls().size(), 4u);
  EXPECT_NEAR(a.free_area_m2(), 1.5, 1e-12);
  EXPECT_TRUE(a.Contains({0.75, 0.5}));
  EXPECT_FALSE(a.Contains({1.6, 0.5}));
  EXPECT_NEAR(a.WallDistance({0.1, 0.5}), 0.1, 1e-12);
}

TEST(Arena, ObstacleIsNotFreeSpace) {
  const Arena a({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{{0.8, 0.8}, {1.2, 0.8}, {1.2, 1.2}, {0.8, 1.2}}});
  EXPECT_EQ(a.walls().size(), 8u);
  EXPECT_NEAR(a.free_area_m2(), 4.0 - 0.16, 1e-12);
  EXPECT_FALSE(a.Contains({1.0, 1.0}));
  EXPECT_TRUE(a.Contains({0.5, 0.5}));
  EXPECT_NEAR(a.WallDistance({0.7, 1.0}), 0.1, 1e-12);
}

TEST(Arena, RejectsBadPolygons) {
  EXPECT_THROW(Arena({{0, 0}, {1, 0}}, {}), std::invalid_argument);
  // A bow tie crosses itself (edges 0 and 2 cross).
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { Arena({{0, 0}, {3, 0}, {3, 2}, {1, -1}}, {}, "arena"); }, "arena.outer: polygon crosses itself"));
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { Arena({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{{0.5, 0.5}, {1.5, 0.5}, {1.5, 0.6}}}, "arena"); },
      "arena.obstacles[0]"));
}

// Angle between the two converging walls of a dead end.
double WallAngle(const Arena& a) {
  // Walls 1 and the one mirrored about y = 0 (the polygon is symmetric).
  const Segment lower = a.walls()[1];
  const Segment upper = a.walls()[a.walls().size() - 3];
  const Vec2 dl = lower.b - lower.a;
  const Vec2 du = upper.a - upper.b;  // same direction of travel (+x)
  return std::fabs(std::atan2(Cross(dl, du), Dot(dl, du)));
}

TEST(Arena, DeadEndWedgeGeometry) {
  for (double theta_deg : {0.0, 10.0, 20.0, 40.0, 60.0}) {
    const double w = 0.25;
    const double depth = 0.30;
    const Arena a = Arena::DeadEnd(theta_deg * kDeg, w, depth, 0.5);
    EXPECT_NEAR(WallAngle(a), theta_deg * kDeg, 1e-9) << theta_deg;
    // The mouth is w wide at x = 0; the corridor axis is y = 0.
    EXPECT_TRUE(a.Contains({0.0 + 1e-6, 0.5 * w - 1e-3}));
    EXPECT_FALSE(a.Contains({0.0 + 1e-6, 0.5 * w + 1e-3}));
    const double vertex = theta_deg > 0 ? 0.5 * w / std::tan(0.5 * theta_deg * kDeg) : 1e9;
    if (vertex <= depth) {
      EXPECT_EQ(a.outer().size(), 5u) << theta_deg;  // walls meet in a vertex
      EXPECT_NEAR(a.max().x, vertex, 1e-12);
    } else {
      EXPECT_EQ(a.outer().size(), 6u) << theta_deg;  // flat end wall
      EXPECT_NEAR(a.max().x, depth, 1e-12);
      const double end_half = 0.5 * w - depth * std::tan(0.5 * theta_deg * kDeg);
      EXPECT_TRUE(a.Contains({depth - 1e-6, end_half - 1e-4}));
      EXPECT_FALSE(a.Contains({depth - 1e-6, end_half + 1e-4}));
    }
  }
  // theta = 60: the walls meet at depth 0.125 / tan(30 deg) = 0.2165 m.
  EXPECT_NEAR(Arena::DeadEnd(60 * kDeg, 0.25, 0.3, 0.5).max().x, 0.2165, 1e-4);
}

// Thesis §4.2.3 / Figure 4-3: at theta = 0 the robot meets "an obstacle
// ahead" (a flat wall); each wall is tilted theta from it, opening 180 - 2 theta.
TEST(Arena, DeadEndCornerGeometry) {
  for (double theta_deg : {0.0, 10.0, 20.0, 40.0, 60.0}) {
    const double theta = theta_deg * kDeg;
    const Arena a = Arena::DeadEndCorner(theta, 1.0, 0.5);
    EXPECT_NEAR(a.max().x, 0.0, 1e-12) << theta_deg;  // the corner (or the flat wall) at x = 0
    EXPECT_NEAR(a.max().y, std::cos(theta), 1e-12);
    EXPECT_NEAR(a.min().x, -std::sin(theta) - 0.5, 1e-12);
    // On the axis just before the corner: inside; beyond it: outside.
    EXPECT_TRUE(a.Contains({-1e-3, 0.0}));
    EXPECT_FALSE(a.Contains({1e-3, 0.0}));
    // A point at distance D from the corner along the axis is D sin(90 - theta)
    // ... i.e. D cos(theta) from each wall.
    const double D = 0.2;
    EXPECT_NEAR(a.WallDistance({-D, 0.0}), D * std::cos(theta), 1e-9) << theta_deg;
    // The opening between the walls is 180 - 2 theta.
    if (theta_deg > 0) {
      const Vec2 up{-std::sin(theta), std::cos(theta)}, down{-std::sin(theta), -std::cos(theta)};
      EXPECT_NEAR(std::acos(up.x * down.x + up.y * down.y), 180 * kDeg - 2 * theta, 1e-9);
    }
  }
  EXPECT_THROW(Arena::DeadEndCorner(90 * kDeg, 1.0, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::sim
