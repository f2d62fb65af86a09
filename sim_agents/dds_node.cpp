#include "sim_agents/dds_node.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <spdlog/spdlog.h>

#include "common/angles.h"
#include "common/clock.h"
#include "common/signals.h"

namespace swarm::sim {

namespace {
SimIdentity Identity(const dds::Participant& p, const SimNodeOptions& o) {
  SimIdentity id;
  id.dds_vendor = std::string(dds::VendorName(p.vendor()));
  id.host = o.host;
  return id;
}
}  // namespace

RemoteMode ParseRemoteMode(std::string_view text, std::string_view what) {
  if (text == "lockstep") return RemoteMode::kLockStep;
  if (text == "realtime") return RemoteMode::kRealtime;
  throw std::invalid_argument(std::string(what) + " " + std::string(text) + ": must be lockstep or realtime");
}

void Validate(const SimNodeOptions& options) {
  if (options.remote_mode == RemoteMode::kRealtime && options.time_factor != 1.0) {
    throw std::invalid_argument("remote bodies in real time need the world at time factor 1 (is " +
                                (options.time_factor > 0 ? std::to_string(options.time_factor) : std::string("max")) + ")");
  }
}

SimNode::SimNode(dds::Participant& participant, const SimSpec& spec, const SimNodeOptions& options)
    : options_(options),
      sim_(spec, Identity(participant, options), this, this),
      status_(participant),
      telemetry_(participant),
      events_(participant),
      mocap_(participant),
      virtual_ir_(participant),
      body_sensors_(participant) {
  Validate(options_);
  if (!options.handover.robots.empty()) sim_.Join(options.handover);  // checks the robots now; the clock at START
  for (size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& r = spec.robots[i];
    if (r.body == BodyKind::kReal) real_by_subject_[r.mocap_subject.empty() ? r.id : r.mocap_subject] = i;
    if (r.body == BodyKind::kRemote) remote_by_id_[r.id] = i;
  }
  dds::ReaderCallbacks<wire::TrialCommand> trial_cb;
  trial_cb.on_sample = [this](const wire::TrialCommand& c, const dds::SampleInfo&) {
    trial_commands_.Post(c);
    if (c.action == wire::TrialAction::kStop || c.action == wire::TrialAction::kAbort) {
      {
        std::lock_guard lock(mutex_);
        stop_pending_ = true;
      }
      commands_cv_.notify_all();
    }
  };
  trial_reader_ = std::make_unique<dds::Reader<wire::TrialCommand>>(participant, std::move(trial_cb));
  if (!real_by_subject_.empty()) {
    dds::ReaderCallbacks<wire::MocapPose> cb;
    cb.on_sample = [this](const wire::MocapPose& m, const dds::SampleInfo&) { OnMocapSample(m); };
    mocap_reader_ = std::make_unique<dds::Reader<wire::MocapPose>>(participant, std::move(cb));
  }
  if (!remote_by_id_.empty()) {
    dds::ReaderCallbacks<wire::BodyCommand> cb;
    cb.on_sample = [this](const wire::BodyCommand& c, const dds::SampleInfo&) { OnBodyCommand(c); };
    dds::ReaderOptions reader_options;
    reader_options.best_effort = options_.remote_mode == RemoteMode::kRealtime;
    body_command_reader_ =
        std::make_unique<dds::Reader<wire::BodyCommand>>(participant, std::move(cb), reader_options);
  }
}

SimNode::~SimNode() {
  body_command_reader_.reset();
  mocap_reader_.reset();
  trial_reader_.reset();
}

void SimNode::OnStatus(const wire::AgentStatus& s) { Write(status_, s); }
void SimNode::OnTelemetry(const wire::Telemetry& t) { Write(telemetry_, t); }
void SimNode::OnEvent(const wire::RobotEvent& e) { Write(events_, e); }
void SimNode::OnMocap(const wire::MocapPose& m) { Write(mocap_, m); }
void SimNode::OnVirtualIr(const wire::VirtualProximity& v) { Write(virtual_ir_, v); }

void SimNode::FlushWriters() {
  status_.Flush();
  telemetry_.Flush();
  events_.Flush();
  mocap_.Flush();
  virtual_ir_.Flush();
  body_sensors_.Flush();
}

void SimNode::OnMocapSample(const wire::MocapPose& m) {
  const auto it = real_by_subject_.find(m.subject);
  if (it == real_by_subject_.end() || m.occluded) return;  // ours, or no valid pose
  const double yaw = QuaternionYaw(m.qx, m.qy, m.qz, m.qw);
  std::lock_guard lock(mutex_);
  real_poses_[it->second] = {m.x_m, m.y_m, yaw};
}

void SimNode::ApplyRealPoses() {
  std::map<size_t, wire::Pose2D> poses;
  {
    std::lock_guard lock(mutex_);
    poses = real_poses_;
  }
  for (const auto& [i, pose] : poses) sim_.world().SetExternalPose(i, pose);
}

void SimNode::OnBodyCommand(const wire::BodyCommand& c) {
  const auto it = remote_by_id_.find(c.robot_id);
  if (it == remote_by_id_.end()) return;
  controller::WheelCommand w;
  w.left_m_s = c.wheel_left_m_s;
  w.right_m_s = c.wheel_right_m_s;
  w.camera_request = c.camera_request;
  if (options_.remote_mode == RemoteMode::kRealtime) {
    std::lock_guard lock(mutex_);
    // A command for a tick the world has not reached is an earlier trial's.
    if (c.tick > expected_tick_) return;
    const auto newest = newest_.find(it->second);
    if (newest != newest_.end() && c.tick < newest->second.tick) return;  // overtaken
    newest_[it->second] = {c.tick, common::MonotonicNowNs(), false, w};
    return;
  }
  {
    std::lock_guard lock(mutex_);
    if (c.tick != expected_tick_) {  // late answer to an earlier tick, or another world's
      silent_remotes_.erase(it->second);  // but alive: wait for it again from the next tick
      return;
    }
    answers_[it->second] = w;
  }
  commands_cv_.notify_all();
}

void SimNode::ExchangeRealtime(const std::vector<size_t>& robots, const std::vector<wire::BodySensors>& sensors,
                               std::vector<controller::WheelCommand>& commands) {
  {
    std::lock_guard lock(mutex_);
    expected_tick_ = sensors.empty() ? 0 : sensors.front().tick;
    if (first_exchange_) newest_.clear();  // a new trial: its ticks start again at 0
    first_exchange_ = false;
  }
  for (const wire::BodySensors& s : sensors) Write(body_sensors_, s);
  FlushWriters();
  std::lock_guard lock(mutex_);
  const int64_t now_ns = common::MonotonicNowNs();
  for (size_t k = 0; k < robots.size(); ++k) {
    commands[k] = {};  // no command yet, or a stale one: the body stands still
    auto it = newest_.find(robots[k]);
    if (it == newest_.end()) continue;
    NewestCommand& newest = it->second;
    if (now_ns - newest.received_ns > options_.remote_hold_ms * 1'000'000) {
      if (remote_timeouts_++ % 100 == 0) {
        spdlog::warn("remote body {}: no command for {} ms (wheels stopped)", sensors[k].robot_id,
                     (now_ns - newest.received_ns) / 1'000'000);
      }
      continue;
    }
    commands[k] = newest.command;
    if (newest.used) commands[k].camera_request = false;  // one camera answer per request
    newest.used = true;
  }
}

void SimNode::Exchange(const std::vector<size_t>& robots, const std::vector<wire::BodySensors>& sensors,
                       std::vector<controller::WheelCommand>& commands) {
  if (options_.remote_mode == RemoteMode::kRealtime) {
    ExchangeRealtime(robots, sensors, commands);
    return;
  }
  std::unique_lock lock(mutex_);
  expected_tick_ = sensors.empty() ? 0 : sensors.front().tick;
  answers_.clear();
  const int64_t timeout_ms = first_exchange_ ? options_.remote_first_timeout_ms : options_.remote_timeout_ms;
  first_exchange_ = false;
  lock.unlock();
  for (const wire::BodySensors& s : sensors) Write(body_sensors_, s);
  FlushWriters();  // the bodies answer only once they have their frames
  lock.lock();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  // A STOP ends the wait early: the remote agents stop answering on it.
  auto all_expected = [&] {
    for (size_t i : robots) {
      if (!answers_.count(i) && !silent_remotes_.count(i)) return false;
    }
    return true;
  };
  commands_cv_.wait_until(lock, deadline, [&] { return all_expected() || stop_pending_; });
  const bool stopping = stop_pending_;
  for (size_t k = 0; k < robots.size(); ++k) {
    const auto it = answers_.find(robots[k]);
    if (it != answers_.end()) {
      commands[k] = it->second;
      silent_remotes_.erase(robots[k]);
    } else {
      commands[k] = {};  // a silent body stands still
      if (stopping || silent_remotes_.count(robots[k])) continue;
      silent_remotes_.insert(robots[k]);
      ++remote_timeouts_;
      spdlog::warn("remote body {} did not answer tick {} within {} ms: wheels stopped, not waited for until it "
                   "answers again",
                   sensors[k].robot_id, expected_tick_, timeout_ms);
    }
  }
}

void SimNode::JoinNow() {
  joined_ = true;
  Handover h = options_.handover;
  // The robots' clock went on while this process started.
  if (h.t0_unix_ns > 0 && options_.time_factor > 0.0) {
    const int64_t since_ns = std::max<int64_t>(0, common::RealtimeNowNs() - h.t0_unix_ns);
    h.t0_ns += static_cast<int64_t>(static_cast<double>(since_ns) * options_.time_factor);
  }
  sim_.Join(h);
  spdlog::info("joining trial {}: {} robots taken over at t = {:.2f} s", h.trial_id, h.robots.size(),
               static_cast<double>(h.t0_ns) * 1e-9);
}

void SimNode::Run(const std::function<bool()>& stop) {
  sim_.Announce();
  FlushWriters();
  int64_t t0_ns = 0;
  uint64_t tick0 = 0;
  while (!stop()) {
    stop_pending_ = false;  // the commands below are handled now
    for (const wire::TrialCommand& c : trial_commands_.Drain()) {
      if (!joined_ && !options_.handover.robots.empty() && c.action == wire::TrialAction::kStart &&
          c.trial_id == options_.handover.trial_id) {
        JoinNow();
      }
      const bool was_running = sim_.running();
      const std::string was_trial = sim_.trial_id();
      sim_.HandleCommand(c);
      if (sim_.running() && (!was_running || sim_.trial_id() != was_trial)) {
        ++trials_started_;
        first_exchange_ = true;
        t0_ns = common::MonotonicNowNs();
        tick0 = sim_.tick();
        spdlog::info("trial {} started: {} robots, time factor {}", sim_.trial_id(), sim_.world().size(),
                     options_.time_factor > 0 ? std::to_string(options_.time_factor) : std::string("max"));
      } else if (was_running && !sim_.running()) {
        spdlog::info("trial {} ended at t = {:.2f} s", was_trial, static_cast<double>(sim_.tick()) * kTickS);
      }
    }
    if (!sim_.running()) {
      FlushWriters();  // status changes of the commands above
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    if (options_.time_factor > 0.0) {
      const double ahead_ns = static_cast<double>(sim_.tick() - tick0) * static_cast<double>(kTickNs) / options_.time_factor;
      const int64_t deadline = t0_ns + static_cast<int64_t>(ahead_ns);
      const int64_t now = common::MonotonicNowNs();
      if (deadline > now) std::this_thread::sleep_for(std::chrono::nanoseconds(deadline - now));
    }
    ApplyRealPoses();
    sim_.Tick();
    FlushWriters();
    ++ticks_run_;
    if (!sim_.running()) spdlog::info("trial {} reached its duration", sim_.trial_id());
  }
  common::SetShutdownStage("ending the running trial (final statuses and events)");
  sim_.Shutdown();
  FlushWriters();
}

}  // namespace swarm::sim
