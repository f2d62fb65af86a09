#include "robot_agent/camera/async_camera.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "robot_agent/camera/synthetic_frames.h"

namespace swarm::camera {
namespace {

// Polls like the 10 ms control loop does, for at most `max_ticks` ticks (a
// generous bound so a loaded CI machine never fails the test; no timing is
// asserted). Returns the answer and the number of ticks it took.
std::pair<std::optional<wire::CameraClass>, int> PollLikeTheLoop(Camera& camera, int max_ticks = 1000) {
  for (int tick = 1; tick <= max_ticks; ++tick) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (auto a = camera.Poll()) return {a, tick};
  }
  return {std::nullopt, max_ticks};
}

cv::Mat Frame(SceneKind kind) {
  SceneSpec s;
  s.kind = kind;
  s.distance_m = 0.15;
  return RenderScene(s);
}

TEST(AsyncCamera, AnswersARequestOnceWithTheClassOfAFreshFrame) {
  // Frame 0 is stale (a robot); with flush_frames 1 the answer is about frame 1.
  AsyncCamera camera(std::make_unique<MemoryFrameSource>(std::vector<cv::Mat>{Frame(SceneKind::kRobot),
                                                                              Frame(SceneKind::kBoundary)}),
                     ClassifierConfig{}, /*flush_frames=*/1);
  EXPECT_FALSE(camera.Poll().has_value());  // nothing asked, nothing answered
  camera.Request();
  const auto [answer, ticks] = PollLikeTheLoop(camera);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(*answer, wire::CameraClass::kBoundary);
  EXPECT_FALSE(camera.Poll().has_value());  // exactly once
  EXPECT_EQ(camera.stats().answered, 1u);
  EXPECT_GT(camera.stats().last_classification.boundary_frac, 0.08);
}

TEST(AsyncCamera, RepeatedRequestsWhileBusyGiveOneAnswer) {
  AsyncCamera camera(std::make_unique<MemoryFrameSource>(std::vector<cv::Mat>{Frame(SceneKind::kRobot)}),
                     ClassifierConfig{}, 0);
  for (int i = 0; i < 5; ++i) camera.Request();
  const auto [answer, ticks] = PollLikeTheLoop(camera);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(*answer, wire::CameraClass::kRobot);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_LE(camera.stats().answered, 2u);  // merged (at most one more if a request landed after the first capture)
}

TEST(AsyncCamera, FailedCaptureAnswersNone) {
  AsyncCamera camera(std::make_unique<MemoryFrameSource>(std::vector<cv::Mat>{}), ClassifierConfig{}, 0);
  camera.Request();
  const auto [answer, ticks] = PollLikeTheLoop(camera);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(*answer, wire::CameraClass::kNone);
  EXPECT_EQ(camera.stats().capture_failures, 1u);
}

TEST(AsyncCamera, DestroysCleanlyWithARequestPending) {
  auto camera = std::make_unique<AsyncCamera>(
      std::make_unique<MemoryFrameSource>(std::vector<cv::Mat>{Frame(SceneKind::kRobot)}), ClassifierConfig{}, 0);
  camera->Request();
  camera.reset();  // must join, not hang or crash
  SUCCEED();
}

}  // namespace
}  // namespace swarm::camera
