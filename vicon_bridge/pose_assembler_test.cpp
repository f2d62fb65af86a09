#include "vicon_bridge/pose_assembler.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

#include <cmath>
#include <numbers>

namespace swarm::vicon {
namespace {

TrackerObject Obj(const std::string& name, double tx, double ty, double tz, double rz = 0.0) {
  TrackerObject o;
  o.name = name;
  o.translation_mm = {tx, ty, tz};
  o.rotation_rad = {0, 0, rz};
  return o;
}

PoseAssembler Make(double rate = 100.0, SubjectMap map = {}) {
  PoseAssemblerOptions options;
  options.frame_rate_hz = rate;
  return PoseAssembler(options, std::move(map));
}

TEST(PoseAssembler, ConvertsMillimetresAndEulerAndStampsFrameTime) {
  PoseAssembler a = Make(200.0);
  std::vector<wire::MocapPose> out;
  a.AddObjects(1000, {Obj("r1", 1500, -250, 30, std::numbers::pi / 2)}, out);
  ASSERT_EQ(out.size(), 1u);
  const auto& p = out[0];
  EXPECT_EQ(p.subject, "r1");
  EXPECT_EQ(p.frame, 1000u);
  EXPECT_EQ(p.t_ns, 5'000'000'000);  // 1000 / 200 Hz
  EXPECT_DOUBLE_EQ(p.x_m, 1.5);
  EXPECT_DOUBLE_EQ(p.y_m, -0.25);
  EXPECT_DOUBLE_EQ(p.z_m, 0.03);
  EXPECT_NEAR(p.qz, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.qw, std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(p.occluded);
}

TEST(PoseAssembler, FrameTimeKeepsNanosecondsForLargeFrameNumbers) {
  PoseAssembler a = Make(120.0);
  EXPECT_EQ(a.FrameTimeNs(4294967295u), 35791394125000000);  // 2^32-1 / 120 Hz, exact to the ns
  PoseAssembler b = Make(100.0);
  EXPECT_EQ(b.FrameTimeNs(4294967295u), 42949672950000000);
}

TEST(PoseAssembler, AllZeroPoseIsOccludedNeverTheOrigin) {
  PoseAssembler a = Make();
  std::vector<wire::MocapPose> out;
  a.AddObjects(1, {Obj("r1", 0, 0, 0)}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].occluded);
  EXPECT_TRUE(std::isnan(out[0].x_m));
  EXPECT_TRUE(std::isnan(out[0].qw));
  EXPECT_EQ(out[0].frame, 1u);
  EXPECT_EQ(a.counts().occluded_zero, 1u);
  // A real pose that is only near zero is not occluded.
  out.clear();
  a.AddObjects(2, {Obj("r1", 0.001, 0, 0)}, out);
  EXPECT_FALSE(out[0].occluded);
}

TEST(PoseAssembler, FrameSplitOverDatagramsAndAbsentSubjectsOccluded) {
  PoseAssembler a = Make();
  std::vector<wire::MocapPose> out;
  a.AddObjects(10, {Obj("a", 1, 1, 1)}, out);
  a.AddObjects(10, {Obj("b", 2, 2, 2)}, out);  // same frame, second datagram
  ASSERT_EQ(out.size(), 2u);
  out.clear();
  a.AddObjects(11, {Obj("a", 1, 1, 1)}, out);  // b does not come in frame 11...
  EXPECT_EQ(out.size(), 1u);                   // ...which is not known until frame 12 starts
  out.clear();
  a.AddObjects(12, {Obj("a", 1, 1, 1), Obj("b", 2, 2, 2)}, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].subject, "b");
  EXPECT_EQ(out[0].frame, 11u);
  EXPECT_TRUE(out[0].occluded);
  EXPECT_EQ(a.counts().occluded_absent, 1u);
  out.clear();
  a.Flush(out);
  EXPECT_TRUE(out.empty());  // both seen in frame 12
}

TEST(PoseAssembler, LateDatagramPublishedButDoesNotReopenItsFrame) {
  PoseAssembler a = Make();
  std::vector<wire::MocapPose> out;
  a.AddObjects(20, {Obj("a", 1, 1, 1)}, out);
  a.AddObjects(19, {Obj("b", 2, 2, 2)}, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].frame, 19u);
  EXPECT_EQ(a.counts().late_objects, 1u);
  out.clear();
  a.AddObjects(21, {Obj("a", 1, 1, 1)}, out);
  EXPECT_EQ(out.size(), 1u);  // b was never seen in order, so it is not "absent"
}

TEST(PoseAssembler, MappingRenamesAndFilters) {
  SubjectMap map;
  map.AddEntry("epuck11=epuck-11");
  PoseAssembler a = Make(100.0, map);
  std::vector<wire::MocapPose> out;
  a.AddObjects(1, {Obj("epuck11", 1, 2, 3), Obj("wand", 1, 1, 1)}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].subject, "epuck-11");
  EXPECT_EQ(a.counts().filtered, 1u);
}

TEST(PoseAssembler, SourceOccludedFlag) {
  PoseAssembler a = Make();
  std::vector<wire::MocapPose> out;
  const std::vector<bool> occluded = {true, false};
  a.AddObjects(1, {Obj("a", 5, 5, 5), Obj("b", 5, 5, 5)}, out, &occluded);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].occluded);
  EXPECT_FALSE(out[1].occluded);
}

TEST(PoseAssembler, BadRateRejectedNamingTheField) {
  PoseAssemblerOptions options;
  options.frame_rate_hz = 0;
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { PoseAssembler a(options, {}); }, "frame_rate_hz"));
}

}  // namespace
}  // namespace swarm::vicon
