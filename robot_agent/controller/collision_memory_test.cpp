#include "robot_agent/controller/collision_memory.h"

#include <gtest/gtest.h>

#include "robot_agent/controller/angles.h"

namespace swarm::controller {
namespace {

using wire::ObstacleKind;
constexpr double kRange = 0.15 + 0.035;  // thesis impact range + robot radius

TEST(CollisionMemory, DeduplicatesWithinRangePerKind) {
  CollisionMemory memory(kRange, 100);
  EXPECT_TRUE(memory.Add(1.0, 0.0, ObstacleKind::kRobot));
  EXPECT_FALSE(memory.Add(1.0 + kRange - 1e-6, 0.0, ObstacleKind::kRobot));  // inside: duplicate
  EXPECT_TRUE(memory.Add(1.0 + kRange + 1e-6, 0.0, ObstacleKind::kRobot));   // just outside: new
  // A boundary point at the robot point's position is not a duplicate of it.
  EXPECT_TRUE(memory.Add(1.0, 0.0, ObstacleKind::kBoundary));
  EXPECT_FALSE(memory.Add(1.0, 0.1, ObstacleKind::kBoundary));
  EXPECT_EQ(memory.points().size(), 3u);
  EXPECT_EQ(memory.Count(ObstacleKind::kRobot), 2);
  EXPECT_EQ(memory.Count(ObstacleKind::kBoundary), 1);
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

}  // namespace
}  // namespace swarm::controller
