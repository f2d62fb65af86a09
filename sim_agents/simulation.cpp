#include "sim_agents/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::sim {

namespace {
constexpr uint64_t kMocapStream = 100;

std::string Subject(const RobotSpec& r) { return r.mocap_subject.empty() ? r.id : r.mocap_subject; }
}  // namespace

// Forwards the AgentCores' samples to the Sink.
class Simulation::AgentSinkAdapter final : public agent::AgentSink {
 public:
  explicit AgentSinkAdapter(Sink* sink) : sink_(sink) {}
  void PublishStatus(const wire::AgentStatus& s) override {
    if (sink_ != nullptr) sink_->OnStatus(s);
  }
  void PublishTelemetry(const wire::Telemetry& t) override {
    if (sink_ != nullptr) sink_->OnTelemetry(t);
  }
  void PublishEvent(const wire::RobotEvent& e) override {
    if (sink_ != nullptr) sink_->OnEvent(e);
  }

 private:
  Sink* sink_;
};

Simulation::Simulation(const SimSpec& spec, const SimIdentity& identity, Sink* sink, RemoteBodies* remote)
    : spec_(spec),
      sink_(sink),
      remote_(remote),
      mocap_period_ticks_(TicksPerSample(spec.mocap.rate_hz, "mocap.rate_hz")),
      world_(std::make_unique<World>(spec)),
      agent_sink_(std::make_unique<AgentSinkAdapter>(sink)) {
  agent::AgentCoreOptions options;
  options.telemetry_rate_hz = spec.telemetry_rate_hz;
  options.local_calibrations = spec.calibrations;
  const size_t n = spec.robots.size();
  agents_.resize(n);
  frames_.resize(n);
  commands_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const RobotSpec& r = spec.robots[i];
    switch (r.body) {
      case BodyKind::kSim: {
        agent::AgentIdentity id;
        id.robot_id = r.id;
        id.kind = wire::AgentKind::kSim;
        id.dds_vendor = identity.dds_vendor;
        id.host = identity.host;
        id.mocap_subject = Subject(r);
        agents_[i] = std::make_unique<agent::AgentCore>(id, options, *agent_sink_);
        break;
      }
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
  ResetWorld();
}

Simulation::~Simulation() = default;

void Simulation::ResetWorld() {
  if (!world_fresh_) world_ = std::make_unique<World>(spec_);
  world_fresh_ = true;
  mocap_.assign(spec_.robots.size(), MocapStream{});
  for (size_t i = 0; i < spec_.robots.size(); ++i) {
    mocap_[i].rng = Rng(StreamSeed(spec_.seed, Subject(spec_.robots[i]), kMocapStream));
  }
  for (auto& c : commands_) c = {};
  for (auto& f : frames_) f = {};
}

void Simulation::Announce() {
  for (auto& a : agents_) {
    if (a) a->Announce();
  }
}

const controller::Controller* Simulation::controller(size_t i) const {
  return agents_[i] ? agents_[i]->controller() : nullptr;
}

void Simulation::HandleCommand(const wire::TrialCommand& command) {
  bool names_ours = false;
  for (const RobotSpec& r : spec_.robots) {
    if (std::find(command.robot_ids.begin(), command.robot_ids.end(), r.id) != command.robot_ids.end()) {
      names_ours = true;
    }
  }
  if (!names_ours) return;
  if (command.action == wire::TrialAction::kStart && !(running_ && command.trial_id == trial_id_)) {
    ResetWorld();  // a new trial starts from the spec's poses
    if (command.trial_id != join_trial_id_) t0_ns_ = 0;  // only the joined trial goes on from its hand-over
    running_ = true;
    trial_id_ = command.trial_id;
    duration_s_ = command.duration_s;
  }
  for (auto& a : agents_) {
    if (a) a->HandleCommand(command);
  }
  if ((command.action == wire::TrialAction::kStop || command.action == wire::TrialAction::kAbort) &&
      command.trial_id == trial_id_) {
    running_ = false;
  }
}

wire::MocapPose Simulation::TruthPose(size_t i, uint64_t frame) const {
  const wire::Pose2D pose_W = world_->pose(i);
  wire::MocapPose m;
  m.subject = Subject(spec_.robots[i]);
  m.frame = frame;
  m.t_ns = t0_ns_ + static_cast<int64_t>(frame * mocap_period_ticks_) * kTickNs;
  m.x_m = pose_W.x_m;
  m.y_m = pose_W.y_m;
  m.z_m = 0.0;
  m.qx = 0.0;
  m.qy = 0.0;
  m.qz = std::sin(0.5 * pose_W.yaw_rad);
  m.qw = std::cos(0.5 * pose_W.yaw_rad);
  return m;
}

void Simulation::EmitMocap() {
  if (sink_ == nullptr || world_->tick() % mocap_period_ticks_ != 0) return;
  const MocapSpec& ms = spec_.mocap;
  const uint64_t frame = world_->tick() / mocap_period_ticks_;
  const double frame_s = static_cast<double>(mocap_period_ticks_) * kTickS;
  for (size_t i = 0; i < world_->size(); ++i) {
    if (!world_->simulated(i)) continue;
    MocapStream& st = mocap_[i];
    wire::MocapPose m = TruthPose(i, frame);
    // Occlusion episodes start at occlusion_rate_hz and last an exponential time.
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
      const double yaw = world_->pose(i).yaw_rad + ms.noise_yaw_rad * st.rng.Gaussian();
      m.qz = std::sin(0.5 * yaw);
      m.qw = std::cos(0.5 * yaw);
    }
    if (ms.dropout_prob > 0.0 && st.rng.Bernoulli(ms.dropout_prob)) continue;
    sink_->OnMocap(m);
  }
}

void Simulation::Tick() {
  if (!running_) return;
  world_fresh_ = false;
  World& w = *world_;
  const uint64_t tick = w.tick();
  const int64_t t_ns = t0_ns_ + static_cast<int64_t>(tick) * kTickNs;
  EmitMocap();
  const size_t n = w.size();
  for (size_t i = 0; i < n; ++i) {
    if (!w.simulated(i)) continue;
    w.Sense(i, frames_[i]);
    if (agents_[i]) commands_[i] = agents_[i]->Tick(frames_[i], t_ns, 0);
  }
  if (!remote_index_.empty()) {
    for (size_t k = 0; k < remote_index_.size(); ++k) {
      const size_t i = remote_index_[k];
      wire::BodySensors& s = remote_sensors_[k];
      s.robot_id = spec_.robots[i].id;
      s.tick = tick;
      s.t_ns = t_ns;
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
      if (!spec_.robots[i].wants_virtual_ir) continue;
      wire::VirtualProximity vp;
      vp.robot_id = spec_.robots[i].id;
      vp.t_ns = t_ns;
      vp.ir = w.VirtualIr(i);
      sink_->OnVirtualIr(vp);
    }
  }
  w.Step(commands_);
  // The agents end the trial themselves at duration_s (AgentCore, on the
  // tick with t >= duration_s, as on a real robot); so does the world.
  if (duration_s_ > 0.0 && static_cast<double>(t_ns) >= duration_s_ * 1e9) running_ = false;
}

void Simulation::Join(const Handover& handover) {
  for (const StandIn& r : handover.robots) {
    size_t i = 0;
    while (i < spec_.robots.size() && spec_.robots[i].id != r.robot_id) ++i;
    if (i == spec_.robots.size() || !agents_[i]) {
      throw std::invalid_argument("hand-over robot '" + r.robot_id + "': not simulated in this process");
    }
    agents_[i]->SetTakeover({.trial_id = handover.trial_id, .snapshot = r.controller, .seed = r.seed,
                             .t0_ns = handover.t0_ns, .next_event_seq = r.next_event_seq,
                             .next_telemetry_seq = r.next_telemetry_seq});
  }
  join_trial_id_ = handover.trial_id;
  t0_ns_ = handover.t0_ns;
}

void Simulation::Shutdown() {
  for (auto& a : agents_) {
    if (a) a->Shutdown(t0_ns_ + world_->t_ns());
  }
  running_ = false;
}

wire::TrialCommand BatchCommand(const SimSpec& spec, wire::TrialAction action) {
  wire::TrialCommand c;
  c.trial_id = spec.trial_id;
  c.action = action;
  c.seq = action == wire::TrialAction::kStart ? 1 : 2;
  c.params = spec.controller;
  for (const RobotSpec& r : spec.robots) c.robot_ids.push_back(r.id);
  c.seed = spec.seed;
  c.duration_s = 0.0;  // batch mode ends the run itself
  return c;
}

}  // namespace swarm::sim
