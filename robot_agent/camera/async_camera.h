// The camera off the control loop: a worker thread that, for each request,
// drops the stale frames the driver has queued, reads one frame, classifies
// it and leaves the answer for Poll(). The control loop (the e-puck body's
// Exchange) calls Request() when the controller sets camera_request and
// Poll() every tick, so the answer reaches the controller a few ticks later,
// as in the controller's camera request/answer protocol; the controller's
// camera_timeout_ticks bounds the wait.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "robot_agent/camera/camera.h"
#include "robot_agent/camera/color_classifier.h"
#include "robot_agent/camera/frame_source.h"

namespace swarm::camera {

// What the camera has done so far, read under one lock (one consistent moment).
struct CameraStats {
  // Details of the last classified frame (fractions, for diagnostics).
  Classification last_classification;
  // Skip + read of the last served request, ns.
  int64_t last_capture_ns = 0;
  // Classification of that frame, ns.
  int64_t last_classify_ns = 0;
  // Requests answered with a classification.
  uint64_t answered = 0;
  // Requests answered kNone (no frame, or a frame the classifier refused).
  uint64_t capture_failures = 0;
};

class AsyncCamera final : public Camera {
 public:
  AsyncCamera(std::unique_ptr<FrameSource> source, const ClassifierConfig& classifier, int flush_frames);
  ~AsyncCamera() override;  // stops and joins the worker
  AsyncCamera(const AsyncCamera&) = delete;
  AsyncCamera& operator=(const AsyncCamera&) = delete;

  void Request() override;
  std::optional<wire::CameraClass> Poll() override;

  CameraStats stats() const;

 private:
  void Run();

  std::unique_ptr<FrameSource> source_;
  ColorClassifier classifier_;
  int flush_frames_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool requested_ = false;
  bool busy_ = false;  // the worker is serving a request
  bool stop_ = false;
  std::optional<wire::CameraClass> answer_;
  CameraStats stats_;
  std::thread worker_;  // last: starts after everything above exists
};

}  // namespace swarm::camera
