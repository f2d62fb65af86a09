#include "robot_agent/camera/frame_source.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <stdexcept>

#include "robot_agent/camera/synthetic_frames.h"

namespace swarm::camera {
namespace {

namespace fs = std::filesystem;

TEST(MemoryFrameSource, CyclesAndSkips) {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 3; ++i) frames.push_back(cv::Mat(4, 4, CV_8UC3, cv::Scalar(i, i, i)));
  MemoryFrameSource source(frames);
  cv::Mat f;
  ASSERT_TRUE(source.Read(f));
  EXPECT_EQ(f.at<cv::Vec3b>(0, 0)[0], 0);
  source.Skip(1);
  ASSERT_TRUE(source.Read(f));
  EXPECT_EQ(f.at<cv::Vec3b>(0, 0)[0], 2);
  ASSERT_TRUE(source.Read(f));
  EXPECT_EQ(f.at<cv::Vec3b>(0, 0)[0], 0);
  MemoryFrameSource empty({});
  EXPECT_FALSE(empty.Read(f));
}

// The real capture class on an image sequence (OpenCV's CAP_IMAGES), the
// way recorded frames are replayed: same VideoCapture code as on the robot.
TEST(VideoCaptureSource, ReplaysAnImageSequence) {
  const fs::path dir = fs::temp_directory_path() / ("swarm_frames_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (int i = 0; i < 3; ++i) {
    SceneSpec s;
    s.kind = i == 1 ? SceneKind::kBoundary : SceneKind::kRobot;
    s.seed = i;
    char name[32];
    std::snprintf(name, sizeof name, "f_%03d.png", i);
    ASSERT_TRUE(cv::imwrite((dir / name).string(), RenderScene(s)));
  }
  CaptureConfig config;
  config.device = (dir / "f_%03d.png").string();
  VideoCaptureSource source(config);
  cv::Mat f;
  ASSERT_TRUE(source.Read(f));
  EXPECT_EQ(f.cols, 640);
  EXPECT_EQ(f.type(), CV_8UC3);
  source.Skip(1);
  ASSERT_TRUE(source.Read(f));
  EXPECT_FALSE(source.Read(f));  // end of the sequence
  fs::remove_all(dir);
}

TEST(VideoCaptureSource, MissingDeviceNamesIt) {
  CaptureConfig config;
  config.device = "/dev/video-does-not-exist";
  try {
    VideoCaptureSource source(config);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/video-does-not-exist"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("V4L2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarm::camera
