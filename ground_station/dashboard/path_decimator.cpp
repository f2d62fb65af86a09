#include "ground_station/dashboard/path_decimator.h"

#include <cmath>

namespace swarm::dashboard {

std::string DecimationOptions::Validate() const {
  if (!(min_step_m > 0.0 && min_step_m < 10.0)) return "min_step_m must be in (0, 10) m";
  if (max_interval_ns <= 0) return "max_interval_ns must be > 0";
  return "";
}

bool PathDecimator::Offer(const PathPoint& sample) {
  ++raw_count_;
  if (!head_ || sample.t_ns >= head_->t_ns) head_ = sample;
  if (points_.empty()) {
    points_.push_back(sample);
    return true;
  }
  const PathPoint& last = points_.back();
  if (sample.t_ns <= last.t_ns) return false;
  const double step_m = std::hypot(sample.x_m - last.x_m, sample.y_m - last.y_m);
  if (step_m >= options_.min_step_m || sample.t_ns - last.t_ns >= options_.max_interval_ns) {
    points_.push_back(sample);
    return true;
  }
  return false;
}

}  // namespace swarm::dashboard
