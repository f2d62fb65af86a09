#include "robot_agent/camera/async_camera.h"

#include <stdexcept>

#include "common/clock.h"

namespace swarm::camera {

AsyncCamera::AsyncCamera(std::unique_ptr<FrameSource> source, const ClassifierConfig& classifier, int flush_frames)
    : source_(std::move(source)), classifier_(classifier), flush_frames_(flush_frames) {
  if (!source_) throw std::invalid_argument("AsyncCamera: no frame source");
  if (flush_frames_ < 0) throw std::invalid_argument("AsyncCamera: flush_frames < 0");
  worker_ = std::thread([this] { Run(); });
}

AsyncCamera::~AsyncCamera() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void AsyncCamera::Request() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (busy_ || requested_) return;  // merged into the request being served
    requested_ = true;
    answer_.reset();  // an answer not yet polled belongs to an older request
  }
  wake_.notify_one();
}

std::optional<wire::CameraClass> AsyncCamera::Poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<wire::CameraClass> out = answer_;
  answer_.reset();
  return out;
}

CameraStats AsyncCamera::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void AsyncCamera::Run() {
  cv::Mat frame;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || requested_; });
      if (stop_) return;
      requested_ = false;
      busy_ = true;
    }
    // Capture and classify without the lock: Poll() must never wait for a frame.
    const int64_t t0 = common::MonotonicNowNs();
    source_->Skip(flush_frames_);
    const bool ok = source_->Read(frame);
    const int64_t t1 = common::MonotonicNowNs();
    Classification result;
    bool classified = false;
    if (ok) {
      try {
        result = classifier_.Classify(frame);
        classified = true;
      } catch (const std::invalid_argument&) {
        classified = false;  // wrong pixel format: answered as a failed capture
      }
    }
    const int64_t t2 = common::MonotonicNowNs();
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ = false;
    stats_.last_capture_ns = t1 - t0;
    stats_.last_classify_ns = t2 - t1;
    if (classified) {
      stats_.last_classification = result;
      answer_ = result.camera_class;
      ++stats_.answered;
    } else {
      ++stats_.capture_failures;
      answer_ = wire::CameraClass::kNone;
    }
  }
}

}  // namespace swarm::camera
