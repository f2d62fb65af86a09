#include "robot_agent/agent/agent_core.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "robot_agent/controller/event_text.h"

namespace swarm::agent {

using wire::AgentState;
using wire::EventKind;

std::optional<ChosenCalibration> ChooseCalibration(const wire::TrialCommand& start, const std::string& robot_id,
                                                   const std::vector<wire::RobotCalibration>& local) {
  auto find = [&](const std::vector<wire::RobotCalibration>& list) -> const wire::RobotCalibration* {
    for (const wire::RobotCalibration& r : list) {
      if (r.robot_id == robot_id && r.odometry == start.params.odometry) return &r;
    }
    return nullptr;
  };
  if (const wire::RobotCalibration* r = find(start.calibrations)) return ChosenCalibration{r->calibration, "trial"};
  if (const wire::RobotCalibration* r = find(local)) return ChosenCalibration{r->calibration, "file"};
  return std::nullopt;
}

void ValidateAgentCoreOptions(const AgentCoreOptions& options) {
  if (!(options.telemetry_rate_hz > 0.0 && options.telemetry_rate_hz <= 100.0)) {
    throw std::invalid_argument("telemetry_rate_hz = " + std::to_string(options.telemetry_rate_hz) +
                                ": must be in (0, 100] (one sample per 10 ms tick at most)");
  }
}

AgentCore::AgentCore(AgentIdentity identity, AgentCoreOptions options, AgentSink& sink)
    : identity_(std::move(identity)), options_(options), sink_(sink) {
  ValidateAgentCoreOptions(options_);
  telemetry_period_ticks_ =
      std::max<int64_t>(1, std::llround(1e9 / options_.telemetry_rate_hz / static_cast<double>(controller::kTickNs)));
}

void AgentCore::Announce() { SetState(state_, ""); }

void AgentCore::SetState(AgentState state, const std::string& message) {
  state_ = state;
  wire::AgentStatus s;
  s.robot_id = identity_.robot_id;
  s.kind = identity_.kind;
  s.state = state;
  s.trial_id = trial_id_;
  s.dds_vendor = identity_.dds_vendor;
  s.mocap_subject = identity_.mocap_subject;
  s.host = identity_.host;
  s.instance_id = identity_.instance_id;
  s.t_ns = t_ns_;
  s.overruns = overruns_;
  s.message = message;
  overruns_reported_ = overruns_;
  sink_.PublishStatus(s);
}

AgentCore::BodyAction AgentCore::HandleCommand(const wire::TrialCommand& c) {
  if (std::find(c.robot_ids.begin(), c.robot_ids.end(), identity_.robot_id) == c.robot_ids.end()) {
    return BodyAction::kNone;
  }
  if (const auto it = last_seq_.find(c.trial_id); it != last_seq_.end() && c.seq <= it->second) {
    return BodyAction::kNone;  // re-delivered (transient-local) or out of order
  }
  last_seq_[c.trial_id] = c.seq;
  const bool current = c.trial_id == trial_id_;

  switch (c.action) {
    case wire::TrialAction::kPrepare:
      return Prepare(c);
    case wire::TrialAction::kStart:
      return Start(c, current);
    case wire::TrialAction::kStop:
    case wire::TrialAction::kAbort:
      return StopOrAbort(c, current);
  }
  return BodyAction::kNone;
}

AgentCore::BodyAction AgentCore::Prepare(const wire::TrialCommand& c) {
  if (fault_latched_ || running()) return BodyAction::kNone;
  trial_id_ = c.trial_id;
  t_ns_ = 0;
  try {
    controller::Validate(c.params);
  } catch (const std::invalid_argument& e) {
    SetState(AgentState::kFault, std::string("trial ") + c.trial_id + ": " + e.what());
    return BodyAction::kNone;
  }
  SetState(AgentState::kReady, "");
  return BodyAction::kNone;
}

AgentCore::BodyAction AgentCore::Start(const wire::TrialCommand& c, bool current) {
  if (fault_latched_) {
    SetState(AgentState::kFault, "trial " + c.trial_id + " not started: body or loop failed earlier");
    return BodyAction::kNone;
  }
  if (running()) {
    if (current) return BodyAction::kNone;
    EndTrial("preempted by trial " + c.trial_id);
  }
  trial_id_ = c.trial_id;
  t_ns_ = 0;
  const std::optional<ChosenCalibration> calibration =
      ChooseCalibration(c, identity_.robot_id, options_.local_calibrations);
  const bool takeover = takeover_ && takeover_->trial_id == c.trial_id;
  const uint64_t seed = takeover ? takeover_->seed : controller::RobotSeed(c.seed, identity_.robot_id);
  try {
    controller_ = std::make_unique<controller::Controller>(
        c.params, seed, calibration ? calibration->calibration : wire::OdometryCalibration{});
  } catch (const std::invalid_argument& e) {
    controller_.reset();
    SetState(AgentState::kFault, std::string("trial ") + c.trial_id + ": " + e.what());
    return BodyAction::kStopMotors;
  }
  duration_s_ = c.duration_s;
  ticks_to_telemetry_ = telemetry_period_ticks_;
  event_seq_ = 0;
  telemetry_seq_ = 0;
  overruns_ = 0;
  last_status_tick_ = 0;
  std::string detail = "seed=" + std::to_string(seed);
  if (takeover) {
    try {
      detail += TakeOver();
    } catch (const std::exception& e) {
      controller_.reset();
      SetState(AgentState::kFault, std::string("trial ") + c.trial_id + ": hand-over: " + e.what());
      return BodyAction::kStopMotors;
    }
  }
  if (calibration) detail += std::string(" calibration=") + calibration->source;
  SetState(AgentState::kRunning, "");
  PublishEvent(EventKind::kTrialStart, detail);
  return BodyAction::kStartTrial;
}

AgentCore::BodyAction AgentCore::StopOrAbort(const wire::TrialCommand& c, bool current) {
  if (!current) return BodyAction::kNone;
  if (running()) {
    EndTrial(c.action == wire::TrialAction::kStop ? "stop" : "abort");
    return BodyAction::kStopMotors;
  }
  if (state_ == AgentState::kReady) SetState(AgentState::kFinished, "");
  return BodyAction::kNone;
}

std::string AgentCore::TakeOver() {
  const Takeover t = *takeover_;
  takeover_.reset();  // once: a later trial starts afresh
  controller::ControllerSnapshot snapshot = t.snapshot;
  if (snapshot.rng_state.empty()) snapshot.rng_state = controller::RngStateForSeed(t.seed);
  controller_->Restore(snapshot);
  t_ns_ = t.t0_ns;
  event_seq_ = t.next_event_seq;
  telemetry_seq_ = t.next_telemetry_seq;
  ticks_to_telemetry_ = 1;  // telemetry on the first tick, as at a fresh START
  const wire::Pose2D pose_odom = controller_->pose_odom();
  char text[128];
  std::snprintf(text, sizeof text, "[%.17g,%.17g,%.17g]", pose_odom.x_m, pose_odom.y_m, pose_odom.yaw_rad);
  return std::string(" handover pose_odom=") + text + " memory=" + MemoryJson(controller_->memory());
}

std::string MemoryJson(const std::vector<controller::MemoryPoint>& memory) {
  std::string out = "[";
  char buf[160];
  for (const controller::MemoryPoint& m : memory) {
    std::snprintf(buf, sizeof buf, "%s[%.17g,%.17g,\"%s\",%d,%lld]", out.size() > 1 ? "," : "", m.x_m, m.y_m,
                  m.kind == wire::ObstacleKind::kRobot ? "ROBOT" : "BOUNDARY", m.escaped ? 1 : 0,
                  static_cast<long long>(m.countdown_ticks));
    out += buf;
  }
  return out + "]";
}

void AgentCore::EndTrial(const std::string& why) {
  PublishEvent(EventKind::kTrialStop, why);
  SetState(AgentState::kFinished, why);
}

controller::WheelCommand AgentCore::Tick(const controller::SensorFrame& frame, int64_t t_ns, uint32_t overruns) {
  if (!running()) return {};
  t_ns_ = t_ns;
  overruns_ = overruns;
  const controller::StepOutput out = controller_->Step(frame);
  for (const controller::Event& e : out.events) PublishControllerEvent(e);
  const uint64_t tick = controller_->tick();
  // On the first tick and every telemetry period (tick % period == 0,
  // counted down: a 64-bit division per tick showed in the sim's profile).
  const bool period_due = --ticks_to_telemetry_ == 0;
  if (period_due) ticks_to_telemetry_ = telemetry_period_ticks_;
  if (tick == 1 || period_due) PublishTelemetry(frame, out);
  // Overruns reach the status too, at most once a second.
  if (overruns_ != overruns_reported_ && tick - last_status_tick_ >= 100) {
    last_status_tick_ = tick;
    SetState(state_, "");
  }
  if (duration_s_ > 0.0 && static_cast<double>(t_ns) >= duration_s_ * 1e9) {
    PublishTelemetry(frame, out);
    EndTrial("duration");
    return {};
  }
  return out.command;
}

void AgentCore::Fault(const std::string& message, int64_t t_ns) {
  fault_latched_ = true;
  if (running()) {
    t_ns_ = t_ns;
    PublishEvent(EventKind::kFault, message);
  }
  SetState(AgentState::kFault, message);
}

void AgentCore::Shutdown(int64_t t_ns) {
  if (!running()) return;
  t_ns_ = t_ns;
  EndTrial("signal");
}

wire::RobotEvent AgentCore::NewEvent(EventKind kind) {
  wire::RobotEvent e;
  e.robot_id = identity_.robot_id;
  e.trial_id = trial_id_;
  e.seq = event_seq_++;
  e.t_ns = t_ns_;
  e.kind = kind;
  return e;
}

void AgentCore::PublishEvent(EventKind kind, const std::string& detail) {
  wire::RobotEvent e = NewEvent(kind);
  if (controller_) {
    e.pose = controller_->pose_odom();
    e.memory_size = static_cast<uint32_t>(controller_->memory().size());
  }
  e.detail = detail;
  sink_.PublishEvent(e);
}

void AgentCore::PublishControllerEvent(const controller::Event& c) {
  wire::RobotEvent e = NewEvent(c.kind);
  e.pose = c.pose_odom;
  e.point_x_m = c.point_x_m;
  e.point_y_m = c.point_y_m;
  e.obstacle_kind = c.obstacle_kind;
  e.camera_class = c.camera_class;
  e.sensor = c.sensor;
  e.angle_rad = c.angle_rad;
  e.memory_size = c.memory_size;
  sink_.PublishEvent(e);
}

void AgentCore::PublishTelemetry(const controller::SensorFrame& frame, const controller::StepOutput& out) {
  wire::Telemetry t;
  t.robot_id = identity_.robot_id;
  t.trial_id = trial_id_;
  t.seq = telemetry_seq_++;
  t.t_ns = t_ns_;
  t.pose = out.pose_odom;
  t.fsm_state = out.state;
  t.ir = frame.ir;
  t.wheel_left_m_s = out.command.left_m_s;
  t.wheel_right_m_s = out.command.right_m_s;
  const controller::CollisionMemory& memory = controller_->collision_memory();
  t.memory_size = static_cast<uint16_t>(std::min<size_t>(memory.points().size(), UINT16_MAX));
  t.memory_robot = memory.Count(wire::ObstacleKind::kRobot);
  t.memory_boundary = memory.Count(wire::ObstacleKind::kBoundary);
  t.odom_distance_m = controller_->odom_distance_m();
  t.overruns = overruns_;
  t.tick = controller_->tick();
  sink_.PublishTelemetry(t);
}

}  // namespace swarm::agent
