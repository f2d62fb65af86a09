#include "robot_agent/camera/frame_source.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "common/test_util.h"
#include "robot_agent/camera/synthetic_frames.h"

namespace swarm::camera {
namespace {

using common::testing::WhatOf;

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

// The factory: "fake" is the fake device behind the real V4L2 code.
TEST(MakeFrameSource, FakeDeviceServesRenderedScenesThroughV4l2) {
  CaptureConfig config;
  config.device = "fake";
  auto source = MakeFrameSource(config);
  cv::Mat f;
  ASSERT_TRUE(source->Read(f));
  EXPECT_EQ(f.cols, 640);
  EXPECT_EQ(f.rows, 480);
  EXPECT_EQ(f.type(), CV_8UC3);
  source->Skip(2);
  EXPECT_TRUE(source->Read(f));
}

// The real system calls on paths that are not cameras: errors name the
// device and the step that failed.
TEST(V4l2FrameSource, MissingDeviceNamesIt) {
  CaptureConfig config;
  config.device = "/dev/video-does-not-exist";
  const std::string e = WhatOf<std::runtime_error>([&] { V4l2FrameSource source(config); });
  EXPECT_NE(e.find("/dev/video-does-not-exist: cannot open"), std::string::npos) << e;
}

TEST(V4l2FrameSource, NotAV4l2DeviceIsRefused) {
  CaptureConfig config;
  config.device = "/dev/null";
  const std::string e = WhatOf<std::runtime_error>([&] { V4l2FrameSource source(config); });
  EXPECT_NE(e.find("/dev/null: VIDIOC_QUERYCAP"), std::string::npos) << e;
}

}  // namespace
}  // namespace swarm::camera
