#include "robot_agent/body/sim_body.h"

#include <chrono>
#include <stdexcept>

namespace swarm::body {

SimBody::SimBody(dds::Participant& participant, std::string robot_id, SimBodyOptions options)
    : robot_id_(std::move(robot_id)), options_(options), command_writer_(participant) {
  dds::ReaderCallbacks<wire::BodySensors> cb;
  cb.on_sample = [this](const wire::BodySensors& s, const dds::SampleInfo&) { OnSensors(s); };
  sensors_reader_ = std::make_unique<dds::Reader<wire::BodySensors>>(participant, std::move(cb));
}

SimBody::~SimBody() { sensors_reader_.reset(); }

void SimBody::OnSensors(const wire::BodySensors& s) {
  if (s.robot_id != robot_id_) return;  // keyed topic shared by every remote body
  {
    std::lock_guard lock(mutex_);
    inbox_.push_back(s);
  }
  cv_.notify_one();
}

void SimBody::OnTrialStart() {
  std::lock_guard lock(mutex_);
  first_ = true;
  answer_tick_.reset();
  last_tick_.reset();
  // A world restarts its ticks at 0 on START and then waits for our answer,
  // so the new trial's first frame (tick 0) may already be here; anything
  // else is left over from an earlier trial.
  std::deque<wire::BodySensors> keep;
  for (const wire::BodySensors& f : inbox_) {
    if (f.tick == 0) keep.assign(1, f);
  }
  inbox_.swap(keep);
  last_frame_ = {};
}

controller::SensorFrame SimBody::Exchange(const controller::WheelCommand& command) {
  std::unique_lock lock(mutex_);
  if (answer_tick_) {
    wire::BodyCommand c;
    c.robot_id = robot_id_;
    c.tick = *answer_tick_;
    c.wheel_left_m_s = command.left_m_s;
    c.wheel_right_m_s = command.right_m_s;
    c.camera_request = command.camera_request;
    answer_tick_.reset();
    lock.unlock();
    if (!command_writer_.Write(c)) throw std::runtime_error("sim body: could not write sim/body_command");
    lock.lock();
  }
  const auto timeout = std::chrono::milliseconds(first_ ? options_.first_frame_timeout_ms : options_.frame_timeout_ms);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    while (!inbox_.empty()) {
      const wire::BodySensors s = inbox_.front();
      inbox_.pop_front();
      if (last_tick_ && s.tick <= *last_tick_) continue;  // re-delivery
      last_tick_ = s.tick;
      answer_tick_ = s.tick;
      first_ = false;
      ++frames_;
      controller::SensorFrame f;
      f.ir = s.ir;
      f.camera = s.camera_class;
      f.steps = std::array<int32_t, 2>{s.steps_left, s.steps_right};
      last_frame_ = f;
      return f;
    }
    if (cv_.wait_until(lock, deadline) == std::cv_status::timeout && inbox_.empty()) break;
  }
  ++holds_;
  controller::SensorFrame hold = last_frame_;
  hold.camera = wire::CameraClass::kNone;
  return hold;
}

void SimBody::Stop() noexcept {
  // The world stops the body's wheels itself when it gets no command; there
  // is nothing to send here (a zero command would answer no frame).
}

std::unique_ptr<Body> MakeSimBody(const BodyContext& context) {
  if (context.participant == nullptr) {
    throw std::invalid_argument("--body sim: needs the agent's DDS participant");
  }
  SimBodyOptions options;
  auto milliseconds = [](const std::string& key, const std::string& value) {
    size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || v <= 0) {
      throw std::invalid_argument("--body-opt " + key + "=" + value + ": must be an integer > 0 (ms)");
    }
    return static_cast<int64_t>(v);
  };
  for (const auto& [key, value] : context.options) {
    if (key == "frame_timeout_ms") {
      options.frame_timeout_ms = milliseconds(key, value);
    } else if (key == "first_frame_timeout_ms") {
      options.first_frame_timeout_ms = milliseconds(key, value);
    } else {
      throw std::invalid_argument("--body-opt " + key + ": unknown option of the sim body "
                                  "(known: frame_timeout_ms, first_frame_timeout_ms)");
    }
  }
  return std::make_unique<SimBody>(*context.participant, context.robot_id, options);
}

}  // namespace swarm::body
