#include "sim_agents/simulation.h"

#include <cmath>
#include <stdexcept>

namespace swarm::sim {

namespace {
constexpr uint64_t kMocapStream = 100;
}

Simulation::Simulation(const SimSpec& spec, const wire::ControllerParams& params, uint64_t trial_seed,
                       const std::string& trial_id, Sink* sink, RemoteBodies* remote)
    : world_(spec),
      trial_id_(trial_id),
      sink_(sink),
      remote_(remote),
      telemetry_period_ticks_(TicksPerSample(spec.telemetry_rate_hz, "telemetry_rate_hz")),
      mocap_period_ticks_(TicksPerSample(spec.mocap.rate_hz, "mocap.rate_hz")) {
  controller::Validate(params);
  const size_t n = spec.robots.size();
  agents_.resize(n);
  mocap_.resize(n);
  frames_.resize(n);
  commands_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const RobotSpec& r = spec.robots[i];
    const std::string subject = r.mocap_subject.empty() ? r.id : r.mocap_subject;
    mocap_[i].rng = Rng(StreamSeed(spec.seed, subject, kMocapStream));
    switch (r.body) {
      case BodyKind::kSim:
        agents_[i].controller =
            std::make_unique<controller::Controller>(params, controller::RobotSeed(trial_seed, r.id));
        break;
      case BodyKind::kRemote:
        remote_index_.push_back(i);
        break;
      case BodyKind::kReal:
        real_index_.push_back(i);
        break;
    }
  }
  if (!remote_index_.empty() && remote_ == nullptr) {
    throw std::invalid_argument("robots: remote bodies need a RemoteBodies (DDS mode)");
  }
  remote_sensors_.resize(remote_index_.size());
  remote_commands_.resize(remote_index_.size());
}

wire::MocapPose Simulation::TruthPose(size_t i, uint64_t frame) const {
  const RobotSpec& r = world_.robot(i);
  const wire::Pose2D p = world_.pose(i);
  wire::MocapPose m;
  m.subject = r.mocap_subject.empty() ? r.id : r.mocap_subject;
  m.frame = frame;
  m.t_ns = static_cast<int64_t>(frame * mocap_period_ticks_) * kTickNs;
  m.x_m = p.x_m;
  m.y_m = p.y_m;
  m.z_m = 0.0;
  m.qx = 0.0;
  m.qy = 0.0;
  m.qz = std::sin(0.5 * p.yaw_rad);
  m.qw = std::cos(0.5 * p.yaw_rad);
  return m;
}

void Simulation::EmitMocap() {
  if (sink_ == nullptr || world_.tick() % mocap_period_ticks_ != 0) return;
  const MocapSpec& ms = world_.spec().mocap;
  const uint64_t frame = world_.tick() / mocap_period_ticks_;
  const double frame_s = static_cast<double>(mocap_period_ticks_) * kTickS;
  for (size_t i = 0; i < world_.size(); ++i) {
    if (!world_.simulated(i)) continue;
    MocapStream& st = mocap_[i];
    wire::MocapPose m = TruthPose(i, frame);
    // Occlusion episodes: start with rate occlusion_rate_hz, exponential length.
    if (st.occluded_ticks_left <= 0 && ms.occlusion_rate_hz > 0.0 &&
        st.rng.Bernoulli(ms.occlusion_rate_hz * frame_s)) {
      const double len_s = -ms.occlusion_mean_s * std::log(1.0 - st.rng.Uniform());
      st.occluded_ticks_left = std::max<int64_t>(1, std::llround(len_s / kTickS));
    }
    if (st.occluded_ticks_left > 0) {
      st.occluded_ticks_left -= static_cast<int64_t>(mocap_period_ticks_);
      m.occluded = true;
      m.x_m = m.y_m = m.z_m = 0.0;
      m.qz = 0.0;
      m.qw = 1.0;
    } else if (ms.noise_xy_m > 0.0 || ms.noise_yaw_rad > 0.0) {
      m.x_m += ms.noise_xy_m * st.rng.Gaussian();
      m.y_m += ms.noise_xy_m * st.rng.Gaussian();
      const double yaw = world_.pose(i).yaw_rad + ms.noise_yaw_rad * st.rng.Gaussian();
      m.qz = std::sin(0.5 * yaw);
      m.qw = std::cos(0.5 * yaw);
    }
    if (ms.dropout_prob > 0.0 && st.rng.Bernoulli(ms.dropout_prob)) continue;
    sink_->OnMocap(m);
  }
}

void Simulation::EmitEvent(size_t i, const controller::Event& e, int64_t t_ns) {
  Agent& a = agents_[i];
  wire::RobotEvent ev;
  ev.robot_id = world_.robot(i).id;
  ev.trial_id = trial_id_;
  ev.seq = a.event_seq++;
  ev.t_ns = t_ns;
  ev.kind = e.kind;
  ev.pose = e.pose_odom;
  ev.point_x_m = e.point_x_m;
  ev.point_y_m = e.point_y_m;
  ev.obstacle_kind = e.obstacle_kind;
  ev.camera_class = e.camera_class;
  ev.sensor = e.sensor;
  ev.angle_rad = e.angle_rad;
  ev.memory_size = e.memory_size;
  if (sink_ != nullptr) sink_->OnEvent(ev);
}

void Simulation::EmitMarker(size_t i, wire::EventKind kind, int64_t t_ns) {
  controller::Event e;
  e.kind = kind;
  e.pose_odom = agents_[i].controller->pose_odom();
  e.memory_size = static_cast<uint32_t>(agents_[i].controller->memory().size());
  EmitEvent(i, e, t_ns);
}

void Simulation::EmitTelemetry(size_t i, int64_t t_ns) {
  if (sink_ == nullptr) return;
  Agent& a = agents_[i];
  const controller::Controller& c = *a.controller;
  wire::Telemetry t;
  t.robot_id = world_.robot(i).id;
  t.trial_id = trial_id_;
  t.seq = a.telemetry_seq++;
  t.t_ns = t_ns;
  t.pose = a.last.pose_odom;
  t.fsm_state = a.last.state;
  t.ir = frames_[i].ir;
  t.wheel_left_m_s = a.last.command.left_m_s;
  t.wheel_right_m_s = a.last.command.right_m_s;
  uint16_t robot = 0;
  uint16_t boundary = 0;
  for (const controller::MemoryPoint& p : c.memory()) {
    if (p.kind == wire::ObstacleKind::kRobot) ++robot;
    if (p.kind == wire::ObstacleKind::kBoundary) ++boundary;
  }
  t.memory_size = static_cast<uint16_t>(c.memory().size());
  t.memory_robot = robot;
  t.memory_boundary = boundary;
  t.odom_distance_m = c.odom_distance_m();
  t.overruns = 0;
  t.tick = c.tick();
  sink_->OnTelemetry(t);
}

void Simulation::Tick() {
  const size_t n = world_.size();
  if (!started_) {
    started_ = true;
    for (size_t i = 0; i < n; ++i) {
      if (agents_[i].controller) EmitMarker(i, wire::EventKind::kTrialStart, 0);
    }
  }
  EmitMocap();
  const uint64_t tick = world_.tick();
  const int64_t t_end_ns = static_cast<int64_t>(tick + 1) * kTickNs;
  const bool telemetry_due = (tick + 1) % telemetry_period_ticks_ == 0;
  for (size_t i = 0; i < n; ++i) {
    if (!world_.simulated(i)) continue;
    world_.Sense(i, frames_[i]);
    Agent& a = agents_[i];
    if (!a.controller) continue;
    a.last = a.controller->Step(frames_[i]);
    commands_[i] = a.last.command;
    for (const controller::Event& e : a.last.events) EmitEvent(i, e, t_end_ns);
    if (telemetry_due) EmitTelemetry(i, t_end_ns);
  }
  if (!remote_index_.empty()) {
    for (size_t k = 0; k < remote_index_.size(); ++k) {
      const size_t i = remote_index_[k];
      wire::BodySensors& s = remote_sensors_[k];
      s.robot_id = world_.robot(i).id;
      s.tick = tick;
      s.t_ns = static_cast<int64_t>(tick) * kTickNs;
      s.ir = frames_[i].ir;
      s.camera_class = frames_[i].camera;
      s.steps_left = (*frames_[i].steps)[0];
      s.steps_right = (*frames_[i].steps)[1];
    }
    remote_->Exchange(remote_index_, remote_sensors_, remote_commands_);
    for (size_t k = 0; k < remote_index_.size(); ++k) commands_[remote_index_[k]] = remote_commands_[k];
  }
  if (sink_ != nullptr) {
    for (size_t i : real_index_) {
      wire::VirtualProximity vp;
      vp.robot_id = world_.robot(i).id;
      vp.t_ns = static_cast<int64_t>(tick) * kTickNs;
      vp.ir = world_.VirtualIr(i);
      sink_->OnVirtualIr(vp);
    }
  }
  world_.Step(commands_);
}

void Simulation::Finish() {
  if (finished_) return;
  finished_ = true;
  const int64_t t_ns = world_.t_ns();
  for (size_t i = 0; i < world_.size(); ++i) {
    if (!agents_[i].controller) continue;
    EmitMarker(i, wire::EventKind::kTrialStop, t_ns);
  }
}

}  // namespace swarm::sim
