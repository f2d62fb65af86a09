#include "ground_station/orchestrator/live_monitor.h"

#include <algorithm>

#include "common/clock.h"

namespace swarm::orchestrator {

LiveMonitor::LiveMonitor(const analysis::ArenaPolygon& arena, const analysis::CoverageOptions& options,
                         std::map<std::string, std::string> subject_to_robot, bool shared_sim_clock)
    : grid_(std::make_unique<analysis::CoverageGrid>(arena, options)),
      subject_to_robot_(std::move(subject_to_robot)),
      shared_(shared_sim_clock) {}

void LiveMonitor::Start(int64_t start_recv_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  start_recv_ns_ = start_recv_ns;
}

void LiveMonitor::OnTruth(const wire::MocapPose& truth_W, int64_t recv_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (start_recv_ns_ < 0 || truth_W.occluded || subject_to_robot_.count(truth_W.subject) == 0) return;
  if (recv_ns < start_recv_ns_) return;
  const int64_t t_ns = shared_ ? truth_W.t_ns : recv_ns - start_recv_ns_;
  grid_->Add(truth_W.subject, t_ns, truth_W.x_m, truth_W.y_m);
  if (shared_) trial_time_ns_ = std::max(trial_time_ns_, t_ns);
}

void LiveMonitor::OnTelemetry(const wire::Telemetry& telemetry, int64_t recv_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (start_recv_ns_ < 0 || recv_ns < start_recv_ns_) return;
  if (telemetry.fsm_state == wire::FsmState::kStopped && telemetry.t_ns == 0) return;  // not started yet
  ++telemetry_counts_[telemetry.robot_id];
  last_telemetry_arrival_ns_[telemetry.robot_id] = common::MonotonicNowNs();
  trial_time_ns_ = std::max(trial_time_ns_, telemetry.t_ns);
}

LiveState LiveMonitor::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {grid_->coverage(), grid_->t_target_s(), static_cast<double>(trial_time_ns_) * 1e-9, telemetry_counts_,
          last_telemetry_arrival_ns_};
}

}  // namespace swarm::orchestrator
