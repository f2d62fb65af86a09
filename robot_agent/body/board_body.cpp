#include "robot_agent/body/board_body.h"

#include <stdexcept>
#include <utility>

namespace swarm::body {

BoardBody::BoardBody(std::string name, const BoardConfig& config, int sensor_period_ticks,
                     std::unique_ptr<BoardLink> link, std::unique_ptr<camera::Camera> camera)
    : name_(std::move(name)),
      motion_(config.motion),
      sensor_period_ticks_(sensor_period_ticks),
      link_(std::move(link)),
      camera_(std::move(camera)),
      fault_(name_, config.fault) {}

BoardBody::~BoardBody() { Stop(); }

void BoardBody::Transact(int16_t left_steps_s, int16_t right_steps_s) {
  const BoardSensors sensors = link_->Transact(left_steps_s, right_steps_s);
  ++readings_.exchanges;
  readings_.sensors = sensors;
  readings_.steps = steps_.Update(sensors.left_steps, sensors.right_steps);
  ticks_since_transfer_ = 0;
}

void BoardBody::EnterFault(const std::string& why) {
  ++readings_.faults;
  const std::string message = fault_.Enter(why);
  // The board keeps the last speeds it was given: try to stop it right away
  // (a transient glitch lets this through; a dead link does not, and then
  // nothing on this side can stop the wheels).
  Stop();
  throw std::runtime_error(message);
}

controller::SensorFrame BoardBody::Frame() {
  controller::SensorFrame frame;
  frame.ir = readings_.sensors.ir;
  frame.steps = readings_.steps;
  if (camera_) {
    if (auto answer = camera_->Poll()) frame.camera = *answer;
  }
  return frame;
}

controller::SensorFrame BoardBody::Exchange(const controller::WheelCommand& command) {
  if (fault_.faulted()) {
    fault_.Retry([&] { Transact(0, 0); }, readings_.faults);
    readings_.command = StepCommand{};
    return Frame();
  }
  const StepCommand steps = WheelSpeedsToSteps(command.left_m_s, command.right_m_s, motion_);
  if (command.camera_request && camera_) camera_->Request();
  ++ticks_since_transfer_;
  if (readings_.exchanges == 0 || ticks_since_transfer_ >= sensor_period_ticks_) {
    try {
      Transact(steps.left_steps_s, steps.right_steps_s);
    } catch (const BusError& e) {
      EnterFault(e.what());
    }
    readings_.command = steps;
  }
  return Frame();
}

void BoardBody::Stop() noexcept {
  try {
    Transact(0, 0);
    readings_.command = StepCommand{};
  } catch (...) {
    // Stop() must not throw; the fault is reported by Exchange().
  }
}

}  // namespace swarm::body
