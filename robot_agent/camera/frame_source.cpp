#include "robot_agent/camera/frame_source.h"

#include <opencv2/videoio.hpp>

#include <stdexcept>

namespace swarm::camera {

VideoCaptureSource::VideoCaptureSource(const CaptureConfig& config)
    : capture_(std::make_unique<cv::VideoCapture>()) {
  const bool is_device = config.device.rfind("/dev/", 0) == 0;
  const bool opened = is_device ? capture_->open(config.device, cv::CAP_V4L2) : capture_->open(config.device);
  if (!opened || !capture_->isOpened()) {
    throw std::runtime_error("camera.device " + config.device + ": cannot open" +
                             (is_device ? " with the V4L2 backend" : " (file or image sequence)"));
  }
  if (is_device) {
    // Best effort: a driver that refuses keeps its own format, OpenCV still converts to BGR.
    capture_->set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc('U', 'Y', 'V', 'Y'));
    capture_->set(cv::CAP_PROP_FRAME_WIDTH, config.width_px);
    capture_->set(cv::CAP_PROP_FRAME_HEIGHT, config.height_px);
    capture_->set(cv::CAP_PROP_BUFFERSIZE, 1);
  }
}

VideoCaptureSource::~VideoCaptureSource() = default;

void VideoCaptureSource::Skip(int count) {
  for (int i = 0; i < count; ++i) capture_->grab();
}

bool VideoCaptureSource::Read(cv::Mat& bgr) {
  if (!capture_->read(bgr) || bgr.empty()) return false;
  return bgr.type() == CV_8UC3;
}

bool MemoryFrameSource::Read(cv::Mat& bgr) {
  if (frames_.empty()) return false;
  bgr = frames_[next_ % frames_.size()];
  ++next_;
  return true;
}

}  // namespace swarm::camera
