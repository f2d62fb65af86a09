// Test helpers for swarm_dds tests and the test writer process: samples with
// every field set to a non-default value, and a reader that collects samples.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "swarm_dds/participant.h"

namespace swarm::dds::testing {

// Every field differs from its default, so a field dropped by a conversion
// fails operator==. `i` varies the values.
inline wire::Pose2D MakePose(int i) { return {1.25 + i, -2.5 - i, 0.75}; }

// Every ControllerParams field off its default.
inline wire::ControllerParams MakeControllerParams() {
  return {.rho = 0.91, .dead_band_rad = 0.11, .step_lambda_m = 0.21, .step_min_m = 0.031, .step_max_m = 0.61,
          .turn_rate_rad_s = 1.9, .speed_m_s = 0.13, .ir_threshold = 321, .debounce_ticks = 6,
          .camera_timeout_ticks = 77, .detect_range_m = 0.041, .robot_radius_m = 0.036, .impact_range_m = 0.17,
          .memory_time_s = 99.5, .repel_method = wire::RepelMethod::kSensorTable, .turn_back_jitter_rad = 0.44,
          .random_range_width_rad = 1.33, .braitenberg_gain = 0.00031, .banned_repel_boundary = true,
          .collision_offset = wire::CollisionOffset::kAppendix, .odometry = wire::OdometryMode::kEncoder,
          .wheel_radius_m = 0.0211, .axle_m = 0.0544, .steps_per_rev = 1234,
          .debounce_mode = wire::DebounceMode::kAppendix, .camera_none_robot = true,
          .banned_turn = wire::BannedTurn::kTangent, .boundary_distance_m = 0.1, .repel_distance_m = 0.11,
          .dead_end_escape = wire::DeadEndEscape::kRetreat, .escape_repels = 5, .escape_window_s = 12.5,
          .escape_radius_m = 0.19, .escape_step_m = 0.42, .heading_side_repel = true};
}

inline wire::TrialCommand MakeTrialCommand(int i = 0) {
  return {.trial_id = "trial-" + std::to_string(i), .action = wire::TrialAction::kStart,
          .seq = static_cast<uint32_t>(7 + i), .t_ns = 1'700'000'000'123'456'789 + i,
          .params = MakeControllerParams(), .robot_ids = {"epuck-1", "epuck-2", "sim-3"},
          .seed = 0xdeadbeefcafe0000ULL + i, .duration_s = 300.5,
          .calibrations = {{"epuck-1", wire::OdometryMode::kTime, {0.81, 1.02, 0.013}},
                           {"epuck-2", wire::OdometryMode::kEncoder, {0.99, 0.97, -0.021 - i}}}};
}

inline wire::AgentStatus MakeAgentStatus(int i = 0) {
  wire::AgentStatus s;
  s.robot_id = "epuck-" + std::to_string(i);
  s.kind = wire::AgentKind::kSim;
  s.state = wire::AgentState::kFault;
  s.trial_id = "trial-x";
  s.dds_vendor = "cyclonedds";
  s.mocap_subject = "subject-9";
  s.host = "host.example";
  s.instance_id = 0x7123'4567'89ab'cdefULL - static_cast<uint64_t>(i);  // 63 bits survive the wire
  s.t_ns = 5'000'000'001 + i;
  s.overruns = 42;
  s.message = "motor stalled: left wheel";
  return s;
}

inline wire::Telemetry MakeTelemetry(int i = 0) {
  return {.robot_id = "epuck-" + std::to_string(i % 5), .trial_id = "trial-t",
          .seq = static_cast<uint32_t>(1000 + i), .t_ns = 123'456'789 + i, .pose = MakePose(i),
          .fsm_state = wire::FsmState::kRepelMove,
          .ir = {1, 2, 3, 4, 5, 6, 7, static_cast<uint16_t>(4000 + i % 10)}, .wheel_left_m_s = 0.051,
          .wheel_right_m_s = -0.052, .memory_size = 11, .memory_robot = 4, .memory_boundary = 7,
          .odom_distance_m = 12.75, .overruns = 3, .tick = static_cast<uint64_t>(98'765 + i)};
}

inline wire::RobotEvent MakeRobotEvent(int i = 0) {
  return {.robot_id = "epuck-7", .trial_id = "trial-e", .seq = static_cast<uint32_t>(i), .t_ns = 777'000'000 + i,
          .kind = wire::EventKind::kRepelBanned, .pose = MakePose(i), .point_x_m = 0.33, .point_y_m = -0.44,
          .obstacle_kind = wire::ObstacleKind::kBoundary, .camera_class = wire::CameraClass::kNeither, .sensor = 6,
          .angle_rad = -1.23, .memory_size = 5, .detail = "event " + std::to_string(i)};
}

inline wire::MocapPose MakeMocapPose(int i = 0) {
  return {.subject = "epuck_marker_" + std::to_string(i), .frame = static_cast<uint64_t>(123'456 + i),
          .t_ns = 9'000'000'000 + i, .x_m = 1.5, .y_m = -0.5, .z_m = 0.02, .qx = 0.1, .qy = 0.2, .qz = 0.3,
          .qw = 0.9, .occluded = true};
}

inline wire::VirtualProximity MakeVirtualProximity(int i = 0) {
  wire::VirtualProximity s;
  s.robot_id = "epuck-" + std::to_string(i);
  s.t_ns = 555 + i;
  s.ir = {10, 20, 30, 40, 50, 60, 70, 80};
  return s;
}

inline wire::BodySensors MakeBodySensors(int i = 0) {
  return {.robot_id = "sim-" + std::to_string(i), .tick = static_cast<uint64_t>(4242 + i), .t_ns = 42'420'000 + i,
          .ir = {900, 800, 700, 600, 500, 400, 300, 200}, .camera_class = wire::CameraClass::kRobot,
          .steps_left = -1234, .steps_right = 5678};
}

inline wire::BodyCommand MakeBodyCommand(int i = 0) {
  return {.robot_id = "sim-" + std::to_string(i), .tick = static_cast<uint64_t>(4243 + i), .wheel_left_m_s = 0.1,
          .wheel_right_m_s = -0.1, .camera_request = true};
}

// Calls `fn(sample)` once per wire type with its Make*(i) sample, so every
// backend's conversion test covers the same, complete list of types.
template <typename Fn>
void ForEachSample(int i, Fn&& fn) {
  fn(MakeTrialCommand(i));
  fn(MakeAgentStatus(i));
  fn(MakeTelemetry(i));
  fn(MakeRobotEvent(i));
  fn(MakeMocapPose(i));
  fn(MakeVirtualProximity(i));
  fn(MakeBodySensors(i));
  fn(MakeBodyCommand(i));
}

// Collects the samples, lost keys and liveliness changes of one Reader<T>.
template <typename T>
class Collector {
 public:
  explicit Collector(Participant& participant, const ReaderOptions& options = {})
      : reader_(participant, ReaderCallbacks<T>{
                                 [this](const T& s, const SampleInfo& info) {
                                   std::lock_guard<std::mutex> lock(mutex_);
                                   samples_.push_back(s);
                                   infos_.push_back(info);
                                   cv_.notify_all();
                                 },
                                 [this](const std::string& key) {
                                   std::lock_guard<std::mutex> lock(mutex_);
                                   lost_.push_back(key);
                                   cv_.notify_all();
                                 },
                                 [this](const LivelinessChange& c) {
                                   std::lock_guard<std::mutex> lock(mutex_);
                                   liveliness_.push_back(c);
                                   cv_.notify_all();
                                 }}, options) {}

  // Waits until `pred(*this)` holds (checked under the lock) or the timeout.
  template <typename Pred>
  bool WaitUntil(Pred pred, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return pred(); });
  }
  bool WaitForSamples(size_t n, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    return WaitUntil([&] { return samples_.size() >= n; }, timeout);
  }

  std::vector<T> samples() {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }
  std::vector<SampleInfo> infos() {
    std::lock_guard<std::mutex> lock(mutex_);
    return infos_;
  }
  std::vector<std::string> lost() {
    std::lock_guard<std::mutex> lock(mutex_);
    return lost_;
  }
  std::vector<LivelinessChange> liveliness() {
    std::lock_guard<std::mutex> lock(mutex_);
    return liveliness_;
  }
  // Unlocked views for WaitUntil predicates.
  const std::vector<T>& samples_locked() const { return samples_; }
  const std::vector<std::string>& lost_locked() const { return lost_; }
  const std::vector<LivelinessChange>& liveliness_locked() const { return liveliness_; }

  Reader<T>& reader() { return reader_; }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<T> samples_;
  std::vector<SampleInfo> infos_;  // one per sample
  std::vector<std::string> lost_;
  std::vector<LivelinessChange> liveliness_;
  Reader<T> reader_;  // last: destroyed first, so callbacks never see dead members
};

// A reader of T that hands each sample to `keep` under `mutex` (which guards
// the test's own state).
template <typename T, typename F>
std::unique_ptr<Reader<T>> ReadUnderLock(Participant& participant, std::mutex& mutex, F keep) {
  ReaderCallbacks<T> callbacks;
  callbacks.on_sample = [&mutex, keep = std::move(keep)](const T& sample, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    keep(sample);
  };
  return std::make_unique<Reader<T>>(participant, std::move(callbacks));
}

}  // namespace swarm::dds::testing
