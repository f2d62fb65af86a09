#include "robot_agent/controller/collision_memory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

#include "common/angles.h"
#include "robot_agent/controller/rng.h"

namespace swarm::controller {
namespace {

using wire::ObstacleKind;
constexpr double kRange = 0.15 + 0.035;  // thesis impact range + robot radius

// §3.3: "the position of the obstacle is recoded and compared with the
// existing record in its memory. If the obstacle position is not within the
// impact range of any existing record position" it is new: any kind.
TEST(CollisionMemory, DeduplicatesWithinRangeOfAnyKind) {
  CollisionMemory memory(kRange, 100);
  EXPECT_TRUE(memory.Add(1.0, 0.0, ObstacleKind::kRobot));
  EXPECT_FALSE(memory.Add(1.0 + kRange - 1e-6, 0.0, ObstacleKind::kRobot));  // inside: duplicate
  EXPECT_TRUE(memory.Add(1.0 + kRange + 1e-6, 0.0, ObstacleKind::kRobot));   // just outside: new
  // A boundary point at the robot point's position is a duplicate of it.
  EXPECT_FALSE(memory.Add(1.0, 0.0, ObstacleKind::kBoundary));
  EXPECT_TRUE(memory.Add(1.0, 0.5, ObstacleKind::kBoundary));
  EXPECT_FALSE(memory.Add(1.0, 0.5 - kRange + 1e-6, ObstacleKind::kRobot));  // and the other way
  EXPECT_EQ(memory.points().size(), 3u);
  EXPECT_EQ(memory.Count(ObstacleKind::kRobot), 2);
  EXPECT_EQ(memory.Count(ObstacleKind::kBoundary), 1);
}

// Appendix: boundary points use BOUNDARYDISTANCE + ROBOTRADIUS for escape,
// de-duplication ("InMemoryRange(tempobstacle, BOUNDARYDISTANCE+ROBOTRADIUS)")
// and the banned area.
TEST(CollisionMemory, BoundaryRangeAppliesToBoundaryPoints) {
  const double boundary_range = 0.1 + 0.035;
  CollisionMemory memory(kRange, boundary_range, 100);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kBoundary));
  EXPECT_TRUE(memory.Add(boundary_range + 1e-6, 0.0, ObstacleKind::kBoundary));  // outside its range: new
  EXPECT_TRUE(memory.Update(0.0, boundary_range + 0.01).empty() == false);      // escaped at its range
  EXPECT_TRUE(memory.points()[0].escaped);
  EXPECT_TRUE(memory.FindBanned({0.0, -boundary_range + 1e-6, kPi / 2.0}, true));
  EXPECT_FALSE(memory.FindBanned({0.0, -boundary_range - 1e-3, kPi / 2.0}, true));
}

// avoidbannedarea(): A = atan(dy / dx) (whole degrees, absolute), banned while
// |currentheading - A| < 90 (boundary) / <= 90 (robot points).
TEST(CollisionMemory, AppendixBearingIsTheAbsoluteAtan) {
  CollisionMemory memory(kRange, 1000);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kRobot));
  memory.Update(1.0, 0.0);
  // Robot west of the point heading east: A = atan(0 / 0.1) = 0.
  auto hit = memory.FindBanned({-0.1, 0.0, 0.0}, false, BannedBearing::kAppendix);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->bearing_rad, 0.0);
  // Robot east of it heading west (towards it): A is still 0 (atan, not atan2),
  // |180 - 0| > 90: the appendix does not see a point dead ahead.
  EXPECT_FALSE(memory.FindBanned({0.1, 0.0, kPi - 1e-9}, false, BannedBearing::kAppendix));
  EXPECT_TRUE(memory.FindBanned({0.1, 0.0, kPi - 1e-9}, false, BannedBearing::kRelative));
  // From (-0.1, -0.05): A = atan(0.5) = 26.57 deg, truncated to 26 (int).
  hit = memory.FindBanned({-0.1, -0.05, DegToRad(20.0)}, false, BannedBearing::kAppendix);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->bearing_rad, DegToRad(26.0), 1e-12);
}

TEST(CollisionMemory, CountdownStartsOnlyAfterEscape) {
  CollisionMemory memory(kRange, 5);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kRobot));
  // Staying within range for a long time: no countdown, never forgotten.
  for (int t = 0; t < 1000; ++t) EXPECT_TRUE(memory.Update(0.0, 0.0).empty());
  EXPECT_FALSE(memory.points()[0].escaped);
  EXPECT_EQ(memory.points()[0].countdown_ticks, -1);
  // Exactly on the range is still inside (escape needs distance > range).
  EXPECT_TRUE(memory.Update(kRange, 0.0).empty());
  const auto changes = memory.Update(kRange + 1e-9, 0.0);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, MemoryChange::Kind::kEscaped);
  EXPECT_TRUE(memory.points()[0].escaped);
  EXPECT_EQ(memory.points()[0].countdown_ticks, 5);
}

TEST(CollisionMemory, PointDisappearsExactlyAfterTheMemoryTime) {
  constexpr int64_t kMemoryTicks = 12000;  // 120 s at 10 ms
  CollisionMemory memory(kRange, kMemoryTicks);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kRobot));
  ASSERT_EQ(memory.Update(1.0, 0.0).size(), 1u);  // escape tick E
  // Coming back into range does not stop the countdown.
  for (int64_t t = 1; t < kMemoryTicks; ++t) {
    ASSERT_TRUE(memory.Update(0.0, 0.0).empty()) << t;
    ASSERT_EQ(memory.points().size(), 1u) << t;
  }
  const auto changes = memory.Update(0.0, 0.0);  // tick E + memory_ticks
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, MemoryChange::Kind::kForgotten);
  EXPECT_TRUE(memory.points().empty());
}

TEST(CollisionMemory, BoundaryPointsNeverExpire) {
  CollisionMemory memory(kRange, 3);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kBoundary));
  const auto changes = memory.Update(1.0, 0.0);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, MemoryChange::Kind::kEscaped);
  EXPECT_EQ(memory.points()[0].countdown_ticks, -1);
  for (int t = 0; t < 100000; ++t) ASSERT_TRUE(memory.Update(1.0, 0.0).empty());
  EXPECT_EQ(memory.points().size(), 1u);
}

TEST(CollisionMemory, ForgettingOnePointKeepsTheOthersCounting) {
  CollisionMemory memory(kRange, 2);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kRobot));
  ASSERT_TRUE(memory.Add(0.0, 1.0, ObstacleKind::kRobot));
  memory.Update(0.0, 0.5);  // both escape
  memory.Update(0.0, 0.5);
  const auto changes = memory.Update(0.0, 0.5);
  EXPECT_EQ(changes.size(), 2u);
  EXPECT_TRUE(memory.points().empty());
}

class BannedTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(memory_.Add(0.0, 0.0, ObstacleKind::kRobot));
    memory_.Update(1.0, 0.0);  // escaped
  }
  CollisionMemory memory_{kRange, 1000};
};

TEST_F(BannedTest, EscapedPointAheadWithinRangeIsBanned) {
  // Robot 0.1 m east of the point, heading west (towards it): bearing 0.
  const auto hit = memory_.FindBanned({0.1, 0.0, kPi}, false);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->bearing_rad, 0.0, 1e-12);
  EXPECT_NEAR(hit->distance_m, 0.1, 1e-12);
}

TEST_F(BannedTest, SignOfTheBearingFollowsTheSide) {
  // Heading west (yaw = pi), the robot's left is -y. From (0.1, 0.05) the point at the
  // origin lies ahead and to the south: on the left, so a positive (CCW) bearing.
  const auto left = memory_.FindBanned({0.1, 0.05, kPi}, false);
  ASSERT_TRUE(left);
  EXPECT_GT(left->bearing_rad, 0.0);
  const auto right = memory_.FindBanned({0.1, -0.05, kPi}, false);
  ASSERT_TRUE(right);
  EXPECT_LT(right->bearing_rad, 0.0);
}

TEST_F(BannedTest, PointBehindOrAtNinetyDegreesIsNotBanned) {
  EXPECT_FALSE(memory_.FindBanned({0.1, 0.0, 0.0}, false));         // behind
  EXPECT_FALSE(memory_.FindBanned({0.0, 0.1, 0.0}, false));         // exactly 90 deg right
  EXPECT_TRUE(memory_.FindBanned({0.0, 0.1, DegToRad(-89.0)}, false));  // 89 deg: banned
}

TEST_F(BannedTest, OutOfRangeIsNotBanned) {
  EXPECT_FALSE(memory_.FindBanned({kRange + 1e-6, 0.0, kPi}, false));
  EXPECT_TRUE(memory_.FindBanned({kRange, 0.0, kPi}, false));  // on the edge counts (thesis "within or on the edge")
}

TEST(CollisionMemory, UnescapedPointIsNotBanned) {
  CollisionMemory memory(kRange, 1000);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kRobot));
  EXPECT_FALSE(memory.FindBanned({0.1, 0.0, kPi}, false));
}

TEST(CollisionMemory, BoundaryPointsAreBannedOnlyWhenSelected) {
  CollisionMemory memory(kRange, 1000);
  ASSERT_TRUE(memory.Add(0.0, 0.0, ObstacleKind::kBoundary));
  memory.Update(1.0, 0.0);
  EXPECT_FALSE(memory.FindBanned({0.1, 0.0, kPi}, false));  // thesis text: robot points only
  EXPECT_TRUE(memory.FindBanned({0.1, 0.0, kPi}, true));    // appendix code
}

// The plain full scans the memory's shortcuts (active list, counters, the
// FindBanned clear radius) must agree with, bit for bit.
std::optional<BannedHit> ReferenceBanned(const std::vector<MemoryPoint>& points, double range,
                                         const wire::Pose2D& pose, bool include_boundary) {
  for (size_t i = 0; i < points.size(); ++i) {
    const MemoryPoint& p = points[i];
    if (!p.escaped || (p.kind == ObstacleKind::kBoundary && !include_boundary)) continue;
    const double distance = std::hypot(p.x_m - pose.x_m, p.y_m - pose.y_m);
    if (distance > range) continue;
    const double bearing = WrapToPi(std::atan2(p.y_m - pose.y_m, p.x_m - pose.x_m) - pose.yaw_rad);
    if (std::abs(bearing) >= kPi / 2.0) continue;
    return BannedHit{i, bearing, distance};
  }
  return std::nullopt;
}

TEST(CollisionMemory, ShortcutsAgreeWithFullScansOnARandomWalk) {
  CollisionMemory memory(kRange, 300);
  Rng rng(7);
  double x = 0.0, y = 0.0, yaw = 0.0;
  int hits = 0;
  for (int t = 0; t < 200000; ++t) {
    if (t % 500 == 0) yaw = rng.Uniform(-kPi, kPi);
    x = std::clamp(x + 0.003 * std::cos(yaw), -0.5, 0.5);
    y = std::clamp(y + 0.003 * std::sin(yaw), -0.5, 0.5);
    if (t % 97 == 0) {
      memory.Add(x + rng.Uniform(-0.1, 0.1), y + rng.Uniform(-0.1, 0.1),
                 t % 3 == 0 ? ObstacleKind::kBoundary : ObstacleKind::kRobot);
    }
    memory.Update(x, y);
    const wire::Pose2D pose{x, y, yaw};
    for (const bool boundary : {false, true}) {
      const std::optional<BannedHit> got = memory.FindBanned(pose, boundary);
      const std::optional<BannedHit> want = ReferenceBanned(memory.points(), kRange, pose, boundary);
      ASSERT_EQ(got.has_value(), want.has_value()) << "tick " << t;
      if (got) {
        ++hits;
        EXPECT_EQ(got->index, want->index);
        EXPECT_EQ(got->bearing_rad, want->bearing_rad);
        EXPECT_EQ(got->distance_m, want->distance_m);
      }
    }
    uint16_t robots = 0, boundaries = 0;
    for (const MemoryPoint& p : memory.points()) {
      robots += p.kind == ObstacleKind::kRobot ? 1 : 0;
      boundaries += p.kind == ObstacleKind::kBoundary ? 1 : 0;
    }
    ASSERT_EQ(memory.Count(ObstacleKind::kRobot), robots);
    ASSERT_EQ(memory.Count(ObstacleKind::kBoundary), boundaries);
  }
  EXPECT_GT(hits, 100);  // the walk does run into remembered points
}

TEST(WrapToPi, FastPathGivesTheFmodBits) {
  for (const double a : {0.0, -0.0, 1.0, -1.0, 3.0, -3.0, kPi, -kPi, 3.2, -3.2, 7.0, -7.0, 1e-300, 100.0}) {
    double ref = std::fmod(a + kPi, 2.0 * kPi);
    if (ref < 0.0) ref += 2.0 * kPi;
    ref -= kPi;
    EXPECT_EQ(std::bit_cast<uint64_t>(WrapToPi(a)), std::bit_cast<uint64_t>(ref)) << a;
  }
}

}  // namespace
}  // namespace swarm::controller
