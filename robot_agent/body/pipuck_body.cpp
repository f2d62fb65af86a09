#include "robot_agent/body/pipuck_body.h"

#include <algorithm>
#include <stdexcept>


namespace swarm::body {

namespace {
constexpr uint16_t kIrMax = 4095;

// One I2C transaction (write the actuator packet, read the sensor packet). A
// sensor packet with a wrong checksum is a failed transaction.
class PipuckLink final : public BoardLink {
 public:
  PipuckLink(std::unique_ptr<i2c::I2cDevice> device, int16_t limit_steps_s)
      : device_(std::move(device)), limit_steps_s_(limit_steps_s) {}
  BoardSensors Transact(int16_t left_steps_s, int16_t right_steps_s) override;

 private:
  std::unique_ptr<i2c::I2cDevice> device_;
  int16_t limit_steps_s_;
};

BoardSensors PipuckLink::Transact(int16_t left_steps_s, int16_t right_steps_s) {
  i2c::Actuators a;
  a.left_steps_s = left_steps_s;
  a.right_steps_s = right_steps_s;
  i2c::SensorPacket rx{};
  device_->Transfer(i2c::EncodeActuators(a, limit_steps_s_), rx);
  i2c::Sensors s;
  try {
    s = i2c::DecodeSensors(rx);
  } catch (const i2c::I2cError& e) {
    throw i2c::I2cError(device_->name() + ": " + e.what() + " (corrupt or short read)");
  }
  BoardSensors out;
  for (std::size_t i = 0; i < out.ir.size(); ++i) out.ir[i] = std::min(s.proximity[i], kIrMax);
  out.left_steps = s.left_steps;
  out.right_steps = s.right_steps;
  return out;
}

}  // namespace

PipuckBody::PipuckBody(const PipuckConfig& config, std::unique_ptr<i2c::I2cDevice> device,
                       std::unique_ptr<camera::Camera> camera)
    : BoardBody("pipuck", config, config.sensor_period_ticks,
                MakeBoardLink<PipuckLink>(config, std::move(device), "PipuckBody: no I2C device"), std::move(camera)) {}

}  // namespace swarm::body
