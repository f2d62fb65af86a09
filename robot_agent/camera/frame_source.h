// Where camera frames come from. VideoCaptureSource is the real one: OpenCV's
// VideoCapture on the V4L2 device (/dev/video0 on the extension board, UYVY
// converted to BGR by OpenCV), or on an image sequence pattern for replaying
// recorded frames through the same code. MemoryFrameSource serves frames
// held in memory (tests, benchmark).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot_agent/camera/camera_config.h"

namespace cv {
class VideoCapture;
}

namespace swarm::camera {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Drops `count` frames (the driver's queue holds old ones).
  virtual void Skip(int count) = 0;
  // The next frame, 8-bit BGR; false if none could be read.
  virtual bool Read(cv::Mat& bgr) = 0;
};

class VideoCaptureSource final : public FrameSource {
 public:
  // A device path ("/dev/video0") opens with the V4L2 backend at the
  // configured size (UYVY requested, as the PO3030K/PO6030K deliver); any
  // other string is handed to VideoCapture as a file / image sequence.
  // Throws std::runtime_error naming the device if it cannot be opened.
  explicit VideoCaptureSource(const CaptureConfig& config);
  ~VideoCaptureSource() override;
  void Skip(int count) override;
  bool Read(cv::Mat& bgr) override;

 private:
  std::unique_ptr<cv::VideoCapture> capture_;
};

class MemoryFrameSource final : public FrameSource {
 public:
  explicit MemoryFrameSource(std::vector<cv::Mat> frames) : frames_(std::move(frames)) {}
  void Skip(int count) override { next_ += static_cast<std::size_t>(count); }
  bool Read(cv::Mat& bgr) override;  // cycles through the frames; false if there are none

 private:
  std::vector<cv::Mat> frames_;
  std::size_t next_ = 0;
};

}  // namespace swarm::camera
