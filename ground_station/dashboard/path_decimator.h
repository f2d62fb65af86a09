// PathDecimator: online, per-source downsampling of a 2D path for display.
//
// The page never gets raw 100 Hz mocap or telemetry: a sample is kept when it
// is at least `min_step_m` from the last kept one (so a path keeps its shape at
// the screen's resolution) or `max_interval_ns` after it (so a standing robot
// still advances in time, which the time slider needs). The newest raw sample
// is always available as head() for the robot's current position.
// Times are trial time (ns since START); positions in the source's frame.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/pose_track.h"

namespace swarm::dashboard {

// A pose of the path (trial time, the source's frame) and when the model took it.
struct PathPoint : analysis::TimedPose {
  uint64_t stamp = 0;  // model-wide insertion counter (see TrialModel), 0 until kept
};

struct DecimationOptions {
  double min_step_m = 0.01;            // 1 cm: finer than a pixel of a 2 m arena on screen
  int64_t max_interval_ns = 1'000'000'000;  // keep at least one point a second

  // Empty when valid, else a message naming the bad field.
  std::string Validate() const;
};

class PathDecimator {
 public:
  explicit PathDecimator(const DecimationOptions& options) : options_(options) {}

  // Offers a raw sample; returns true if it was kept (appended to points()).
  // Samples older than the last kept one are ignored (the log is in receive
  // order; a late sample would draw a spike back in time).
  bool Offer(const PathPoint& sample);

  const std::vector<PathPoint>& points() const { return points_; }
  std::vector<PathPoint>& mutable_points() { return points_; }
  const std::optional<PathPoint>& head() const { return head_; }
  int64_t raw_count() const { return raw_count_; }

 private:
  DecimationOptions options_;
  std::vector<PathPoint> points_;
  std::optional<PathPoint> head_;
  int64_t raw_count_ = 0;
};

}  // namespace swarm::dashboard
