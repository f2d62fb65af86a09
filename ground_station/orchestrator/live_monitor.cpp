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

double LiveMonitor::coverage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return grid_->coverage();
}

std::optional<double> LiveMonitor::t95_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return grid_->t_target_s();
}

double LiveMonitor::trial_time_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<double>(trial_time_ns_) * 1e-9;
}

std::map<std::string, uint64_t> LiveMonitor::telemetry_counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return telemetry_counts_;
}

}  // namespace swarm::orchestrator

namespace swarm::orchestrator {

std::map<std::string, int64_t> LiveMonitor::last_telemetry_arrival_ns() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_telemetry_arrival_ns_;
}

}  // namespace swarm::orchestrator
