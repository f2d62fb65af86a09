// BoardBody: a Body whose robot is driven through a board on a bus, one
// transaction per exchange: `epuck-spi` (SPI to the e-puck's dsPIC,
// epuck_spi_body.h) and `pipuck` (I2C to the e-puck2, pipuck_body.h). What
// the two do alike is here: wheel speeds (m/s) to steps/s with the robot's
// calibration (epuck_spi_motion.h), the step counters unwrapped for encoder
// odometry, the camera, and the fault latch with its safe stop. What differs,
// the bus and its codec, is a BoardLink.
//
// Sensor rate: the body transacts on every `sensor_period_ticks`-th
// Exchange() (1: every tick) and in between returns the last reading again
// (zero-order hold); a wheel command reaches the robot with the next
// transaction. The camera is polled every tick.
//
// Faults: a failed transaction (BusError) puts the body in the faulted state:
// it tries one stop transaction right away (the board keeps the last speeds
// it was given) and Exchange() throws std::runtime_error (the agent then
// publishes FAULT). While faulted, every Exchange() throws; once every
// fault.retry_interval_ticks calls it probes the bus with a stop, and after
// fault.recover_after_ok consecutive good probes it returns frames again (the
// first still with zero speeds: the wheels start again only from the next
// command). See README_hardware.md.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "robot_agent/body/body.h"
#include "robot_agent/body/board_config.h"
#include "robot_agent/body/bus_error.h"
#include "robot_agent/body/epuck_spi_motion.h"
#include "robot_agent/body/fault_latch.h"
#include "robot_agent/camera/camera.h"

namespace swarm::body {

// What one transaction with a board reports, in the SensorFrame's units.
struct BoardSensors {
  // Proximity per IR sensor (index = e-puck IR number), ADC counts 0..4095
  // (12 bits; more is nearer).
  std::array<uint16_t, 8> ir{};
  // The wheels' step counters as the board keeps them: 16 bits, wrapping.
  int16_t left_steps = 0;
  int16_t right_steps = 0;
};

// The bus side of a BoardBody; one per board (the SPI link to the dsPIC, the
// I2C link to the e-puck2).
class BoardLink {
 public:
  virtual ~BoardLink() = default;
  // One transaction: sends the wheel speeds (steps/s, + = forward; the board's
  // codec clamps them to the calibration's max_command_steps_s) and returns
  // what the board measured. Throws BusError if the transaction failed or its
  // reply cannot be right.
  virtual BoardSensors Transact(int16_t left_steps_s, int16_t right_steps_s) = 0;
};

// Everything the last good transaction reported, for telemetry and
// diagnostics beyond the controller's SensorFrame.
struct BoardReadings {
  BoardSensors sensors;                // as the link reported them
  std::array<int32_t, 2> steps{0, 0};  // unwrapped, since the first transaction
  StepCommand command;                 // what was sent
  uint64_t exchanges = 0;              // good transactions so far
  uint64_t faults = 0;                 // transactions that failed
};

// The link `Link(device, max_command_steps_s)` of a board body whose config
// is valid (Validate(config), else std::invalid_argument naming the field)
// and that has a device (else std::invalid_argument(no_device)).
template <typename Link, typename Config, typename Device>
std::unique_ptr<BoardLink> MakeBoardLink(const Config& config, std::unique_ptr<Device> device, const char* no_device) {
  Validate(config);
  if (!device) throw std::invalid_argument(no_device);
  return std::make_unique<Link>(std::move(device), static_cast<int16_t>(config.motion.max_command_steps_s));
}

class BoardBody : public Body {
 public:
  // `name` is the body's (messages start with it); `camera` may be null (no
  // camera: requests are never answered and the controller's camera timeout
  // decides). The config is the caller's to validate.
  BoardBody(std::string name, const BoardConfig& config, int sensor_period_ticks, std::unique_ptr<BoardLink> link,
            std::unique_ptr<camera::Camera> camera);
  ~BoardBody() override;  // sends a stop

  controller::SensorFrame Exchange(const controller::WheelCommand& command) override;
  void Stop() noexcept override;
  std::string name() const override { return name_; }
  bool has_camera() const override { return camera_ != nullptr; }

  bool faulted() const { return fault_.faulted(); }
  const std::string& last_fault() const { return fault_.last_fault(); }
  const BoardReadings& readings() const { return readings_; }

 protected:
  const BoardLink& link() const { return *link_; }

 private:
  void Transact(int16_t left_steps_s, int16_t right_steps_s);
  [[noreturn]] void EnterFault(const std::string& why);
  controller::SensorFrame Frame();

  std::string name_;
  MotionCalibration motion_;
  int sensor_period_ticks_;
  std::unique_ptr<BoardLink> link_;
  std::unique_ptr<camera::Camera> camera_;
  StepCounterUnwrapper steps_;
  BoardReadings readings_;
  int ticks_since_transfer_ = 0;
  FaultLatch fault_;
};

}  // namespace swarm::body
