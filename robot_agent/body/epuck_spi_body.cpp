#include "robot_agent/body/epuck_spi_body.h"

#include <algorithm>
#include <stdexcept>

namespace swarm::body {

namespace {
// Ask for every sensor group each exchange; the firmware samples them anyway
// and a cleared bit must not silently freeze a reading.
constexpr uint16_t kReadAll =
    spi::cmd_bit::kReadIr | spi::cmd_bit::kReadLight | spi::cmd_bit::kReadMic | spi::cmd_bit::kReadAcc;
constexpr int16_t kIrMax = 4095;  // 12-bit ADC
}  // namespace

EpuckSpiBody::EpuckSpiBody(const EpuckSpiConfig& config, std::unique_ptr<spi::SpiDevice> device,
                           std::unique_ptr<camera::Camera> camera)
    : config_(config), device_(std::move(device)), camera_(std::move(camera)), fault_("epuck-spi", config.fault) {
  Validate(config_);
  if (!device_) throw std::invalid_argument("EpuckSpiBody: no SPI device");
}

EpuckSpiBody::~EpuckSpiBody() { Stop(); }

spi::Command EpuckSpiBody::MotorCommand(int16_t left_steps_s, int16_t right_steps_s) const {
  spi::Command c;
  c.cmd = spi::cmd_bit::kSetMotor | kReadAll;
  c.left_steps_s = left_steps_s;
  c.right_steps_s = right_steps_s;
  return c;
}

spi::Sensors EpuckSpiBody::Transact(const spi::Command& command) {
  const auto limit = static_cast<int16_t>(config_.motion.max_command_steps_s);
  const spi::Frame reply = device_->Transfer(spi::EncodeCommand(command, limit));
  if (std::all_of(reply.begin(), reply.end(), [](uint8_t b) { return b == 0xFF; })) {
    throw spi::SpiError(device_->name() + ": reply is all 0xFFFF: the dsPIC is not answering (off, in reset or unplugged)");
  }
  const spi::Sensors sensors = spi::DecodeSensors(reply);
  for (std::size_t i = 0; i < sensors.ir.size(); ++i) {
    if (sensors.ir[i] > kIrMax || sensors.ir[i] < -kIrMax) {
      throw spi::SpiError(device_->name() + ": implausible reply: ir[" + std::to_string(i) + "] = " +
                          std::to_string(sensors.ir[i]) + " (12-bit sensor): frame out of step?");
    }
  }
  ++readings_.exchanges;
  readings_.raw = sensors;
  readings_.steps = steps_.Update(sensors.tacl, sensors.tacr);
  return sensors;
}

void EpuckSpiBody::EnterFault(const std::string& why) {
  ++readings_.faults;
  const std::string message = fault_.Enter(why);
  // The dsPIC keeps the last speeds it was given: try to stop it right away
  // (a transient glitch lets this through; a dead link does not, and then
  // nothing on this side can stop the wheels).
  Stop();
  throw std::runtime_error(message);
}

controller::SensorFrame EpuckSpiBody::ToFrame(const spi::Sensors& sensors) {
  controller::SensorFrame frame;
  for (std::size_t i = 0; i < frame.ir.size(); ++i) {
    // Proximity is (LED on) - (LED off); noise can make it slightly negative.
    frame.ir[i] = static_cast<uint16_t>(std::clamp<int16_t>(sensors.ir[i], 0, kIrMax));
  }
  frame.steps = readings_.steps;
  if (camera_) {
    if (auto answer = camera_->Poll()) frame.camera = *answer;
  }
  return frame;
}

controller::SensorFrame EpuckSpiBody::Exchange(const controller::WheelCommand& command) {
  if (fault_.faulted()) {
    spi::Sensors probe;
    fault_.Retry<spi::SpiError>([&] { probe = Transact(MotorCommand(0, 0)); }, readings_.faults);
    readings_.command = StepCommand{};
    return ToFrame(probe);
  }

  const StepCommand steps = WheelSpeedsToSteps(command.left_m_s, command.right_m_s, config_.motion);
  if (command.camera_request && camera_) camera_->Request();
  spi::Sensors sensors;
  try {
    sensors = Transact(MotorCommand(steps.left_steps_s, steps.right_steps_s));
  } catch (const spi::SpiError& e) {
    EnterFault(e.what());
  }
  readings_.command = steps;
  return ToFrame(sensors);
}

void EpuckSpiBody::Stop() noexcept {
  try {
    Transact(MotorCommand(0, 0));
    readings_.command = StepCommand{};
  } catch (...) {
    // Stop() must not throw; the fault is reported by Exchange().
  }
}

}  // namespace swarm::body
