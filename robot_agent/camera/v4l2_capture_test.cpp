// V4l2Capture against FakeV4l2Device: the real protocol code, faked only at
// the system-call boundary (no camera, no vivid module needed).
#include "robot_agent/camera/v4l2_capture.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include <linux/videodev2.h>

#include <cerrno>
#include <chrono>
#include <stdexcept>

#include "robot_agent/camera/color_classifier.h"
#include "robot_agent/camera/synthetic_frames.h"
#include "robot_agent/camera/v4l2_fake_device.h"

namespace swarm::camera {
namespace {

cv::Mat Solid(cv::Scalar bgr) { return cv::Mat(480, 640, CV_8UC3, bgr); }

CaptureConfig Config() {
  CaptureConfig c;
  c.device = "/dev/video0";
  return c;
}

TEST(V4l2Capture, SetsUpInTheKernelsOrderAndTearsDown) {
  FakeV4l2Device dev({}, [](uint32_t) { return Solid({0, 0, 200}); });
  {
    V4l2Capture cap(Config(), dev);
    const std::vector<std::string> expected = {"QUERYCAP", "S_FMT", "REQBUFS", "QUERYBUF", "QUERYBUF",
                                               "QBUF", "QBUF", "STREAMON"};
    const FakeV4l2Device::Snapshot streaming = dev.snapshot();
    EXPECT_EQ(streaming.calls, expected);
    EXPECT_TRUE(streaming.streaming);
    EXPECT_EQ(streaming.mappings, 2);
    EXPECT_EQ(cap.format().pixel_format, static_cast<uint32_t>(V4L2_PIX_FMT_UYVY));
    EXPECT_EQ(cap.format().width_px, 640);
    EXPECT_EQ(cap.format().bytes_per_line, 1280);
  }
  const FakeV4l2Device::Snapshot closed = dev.snapshot();
  EXPECT_FALSE(closed.streaming);
  EXPECT_EQ(closed.mappings, 0);
  EXPECT_EQ(closed.open_fds, 0);
  const std::vector<std::string>& calls = closed.calls;
  ASSERT_GE(calls.size(), 2u);
  EXPECT_EQ(calls[calls.size() - 2], "STREAMOFF");
  EXPECT_EQ(calls.back(), "REQBUFS");  // count 0: buffers freed before close
}

// UYVY and YUYV decode back to the colour the device was shown (BT.601
// limited range both ways; 4:2:2 chroma is exact on a solid frame).
TEST(V4l2Capture, DecodesPackedYuvToBgr) {
  for (uint32_t fmt : {V4L2_PIX_FMT_UYVY, V4L2_PIX_FMT_YUYV}) {
    FakeV4l2Options o;
    o.formats = {fmt};
    FakeV4l2Device dev(o, [](uint32_t) { return Solid({40, 90, 200}); });
    CaptureConfig c = Config();
    c.pixel_format = FourCcName(fmt);
    V4l2Capture cap(c, dev);
    cv::Mat bgr;
    ASSERT_TRUE(cap.Read(bgr, 100)) << cap.last_error();
    ASSERT_EQ(bgr.type(), CV_8UC3);
    const cv::Vec3b px = bgr.at<cv::Vec3b>(240, 320);
    EXPECT_NEAR(px[0], 40, 3) << FourCcName(fmt);
    EXPECT_NEAR(px[1], 90, 3) << FourCcName(fmt);
    EXPECT_NEAR(px[2], 200, 3) << FourCcName(fmt);
  }
}

// The driver's answer wins: another size and another (convertible) format,
// rows padded beyond width * 2 bytes.
TEST(V4l2Capture, TakesTheFormatTheDriverChose) {
  FakeV4l2Options o;
  o.formats = {V4L2_PIX_FMT_YUYV};
  o.max_width_px = 322;  // 644 bytes per row, padded to 672 by the fake
  o.max_height_px = 240;
  FakeV4l2Device dev(o, [](uint32_t) { return Solid({200, 50, 20}); });
  V4l2Capture cap(Config(), dev);  // asks for 640x480 UYVY
  EXPECT_EQ(cap.format().pixel_format, static_cast<uint32_t>(V4L2_PIX_FMT_YUYV));
  EXPECT_EQ(cap.format().width_px, 322);
  EXPECT_EQ(cap.format().bytes_per_line, 672);
  cv::Mat bgr;
  ASSERT_TRUE(cap.Read(bgr, 100));
  EXPECT_EQ(bgr.cols, 322);
  EXPECT_EQ(bgr.rows, 240);
  EXPECT_NEAR(bgr.at<cv::Vec3b>(239, 321)[0], 200, 3);
}

TEST(V4l2Capture, RefusesAFormatItCannotConvert) {
  FakeV4l2Options o;
  o.formats = {V4L2_PIX_FMT_MJPEG};
  FakeV4l2Device dev(o, nullptr);
  try {
    V4l2Capture cap(Config(), dev);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/video0: the driver offers MJPG instead of UYVY"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(dev.snapshot().open_fds, 0);  // closed on the way out
}

TEST(V4l2Capture, RefusesDevicesWithoutCaptureOrStreaming) {
  FakeV4l2Options o;
  o.capabilities = V4L2_CAP_VIDEO_OUTPUT | V4L2_CAP_STREAMING;
  FakeV4l2Device out(o, nullptr);
  EXPECT_THROW(V4l2Capture(Config(), out), std::runtime_error);
  o.capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE;
  FakeV4l2Device read_only(o, nullptr);
  EXPECT_TRUE(common::testing::ThrowsWith<std::runtime_error>(
      [&] { V4l2Capture cap(Config(), read_only); }, "no streaming I/O"));
  EXPECT_EQ(read_only.snapshot().open_fds, 0);
}

// A failure half-way through the setup undoes what was done (no leaked
// mapping, buffer or descriptor).
TEST(V4l2Capture, FailedSetupUndoesItself) {
  FakeV4l2Device dev({}, nullptr);
  dev.FailNext(VIDIOC_STREAMON, EIO);
  EXPECT_TRUE(common::testing::ThrowsWith<std::runtime_error>(
      [&] { V4l2Capture cap(Config(), dev); }, "VIDIOC_STREAMON: Input/output error"));
  EXPECT_EQ(dev.snapshot().mappings, 0);
  EXPECT_EQ(dev.snapshot().open_fds, 0);
}

TEST(V4l2Capture, BuffersCycleInOrderAndSkipDropsFrames) {
  FakeV4l2Device dev({}, [](uint32_t seq) { return Solid({static_cast<double>(seq * 20), 0, 0}); });
  CaptureConfig c = Config();
  c.buffers = 3;
  V4l2Capture cap(c, dev);
  EXPECT_EQ(dev.snapshot().mappings, 3);
  cv::Mat bgr;
  for (uint32_t i = 0; i < 7; ++i) {  // more reads than buffers: each is queued back
    ASSERT_TRUE(cap.Read(bgr, 100)) << i << ": " << cap.last_error();
    EXPECT_EQ(cap.last_sequence(), i);
  }
  cap.Skip(2, 100);
  ASSERT_TRUE(cap.Read(bgr, 100));
  EXPECT_EQ(cap.last_sequence(), 9u);
  EXPECT_NEAR(bgr.at<cv::Vec3b>(0, 0)[0], 180, 3);
}

TEST(V4l2Capture, StalledStreamTimesOut) {
  FakeV4l2Device dev({}, [](uint32_t) { return Solid({0, 0, 0}); });
  V4l2Capture cap(Config(), dev);
  dev.SetStalled(true);
  cv::Mat bgr;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(cap.Read(bgr, 30));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(25));
  EXPECT_EQ(cap.last_error(), "no frame within 30 ms");
  dev.SetStalled(false);
  EXPECT_TRUE(cap.Read(bgr, 30));
}

TEST(V4l2Capture, CorruptFramesAndIoctlErrorsFailOneReadOnly) {
  FakeV4l2Device dev({}, [](uint32_t) { return Solid({0, 0, 0}); });
  V4l2Capture cap(Config(), dev);
  cv::Mat bgr;
  dev.CorruptNextFrame();
  EXPECT_FALSE(cap.Read(bgr, 50));
  EXPECT_NE(cap.last_error().find("marked corrupt"), std::string::npos) << cap.last_error();
  dev.FailNext(VIDIOC_DQBUF, EIO);
  EXPECT_FALSE(cap.Read(bgr, 50));
  EXPECT_EQ(cap.last_error(), "VIDIOC_DQBUF: Input/output error");
  // The corrupt frame's buffer went back to the driver: capture goes on.
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(cap.Read(bgr, 50)) << cap.last_error();
}

// End to end on the robot's path: rendered scenes through UYVY and the
// V4L2 code still classify as what they show.
TEST(V4l2Capture, ClassifierSeesTheSceneThroughUyvy) {
  const SceneKind kinds[] = {SceneKind::kRobot, SceneKind::kBoundary, SceneKind::kEmpty};
  FakeV4l2Device dev({}, [&](uint32_t seq) {
    SceneSpec s;
    s.kind = kinds[seq % 3];
    s.seed = seq + 1;
    return RenderScene(s);
  });
  V4l2Capture cap(Config(), dev);
  ColorClassifier classifier(ClassifierConfig{});
  cv::Mat bgr;
  for (uint32_t i = 0; i < 6; ++i) {
    ASSERT_TRUE(cap.Read(bgr, 100));
    EXPECT_EQ(classifier.Classify(bgr).camera_class, TruthOf(kinds[i % 3])) << i;
  }
}

TEST(FourCc, NamesRoundTrip) {
  EXPECT_EQ(FourCc("UYVY"), static_cast<uint32_t>(V4L2_PIX_FMT_UYVY));
  EXPECT_EQ(FourCcName(V4L2_PIX_FMT_YUYV), "YUYV");
  EXPECT_THROW(FourCc("UYV"), std::invalid_argument);
  EXPECT_TRUE(CanConvert(V4L2_PIX_FMT_GREY));
  EXPECT_FALSE(CanConvert(V4L2_PIX_FMT_MJPEG));
}

}  // namespace
}  // namespace swarm::camera
