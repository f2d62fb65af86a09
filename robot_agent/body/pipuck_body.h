// The `pipuck` body: an e-puck2 with a Pi-puck (Raspberry Pi Zero W / Zero 2
// W) on top. Each I2C transaction with the e-puck2's main processor
// (i2c_codec.h, i2c_device.h) sends the wheel speeds (m/s to steps/s with the
// robot's calibration, as for `epuck-spi`) and returns proximity and the
// wheel step counters; the camera is V4L2 through the Pi-puck's USB bridge.
//
// Sensor rate against the control tick: the e-puck2 answers at up to 20 Hz,
// the controller ticks at 100 Hz. The body transacts on every
// `sensor_period_ticks`-th Exchange() (default 5: 20 Hz) and in between
// returns the last reading again (zero-order hold): the controller sees IR and
// step counts change every 50 ms, in steps, and its odometry integrates the
// counter differences when they arrive (nothing is lost, the per-tick motion is
// lumpy). A wheel command reaches the robot at the next transaction, up to
// 40 ms after the controller issued it; the camera is polled every tick.
//
// Faults (a failed transaction, a sensor packet with a wrong checksum: a bus
// error, a short read, a stalled slave timed out by the adapter): the same
// safe stop and recovery as `epuck-spi` (epuck_spi_body.h): one stop
// transaction right away, Exchange() throws; while faulted it throws without
// touching the bus except every fault.retry_interval_ticks calls, when it
// probes with a stop; after fault.recover_after_ok good probes it returns
// frames again (the first still with zero speeds).
#pragma once

#include <memory>
#include <string>

#include "robot_agent/body/body.h"
#include "robot_agent/body/epuck_spi_config.h"
#include "robot_agent/body/epuck_spi_motion.h"
#include "robot_agent/body/i2c_device.h"
#include "robot_agent/camera/camera.h"

namespace YAML {
class Node;
}

namespace swarm::body {

struct PipuckConfig {
  std::string source = "<defaults>";
  i2c::I2cDevOptions i2c;
  int sensor_period_ticks = 5;  // one transaction every N ticks (5 = 20 Hz, the e-puck2's limit)
  MotionCalibration motion;
  FaultPolicy fault;
  bool camera_enabled = true;
};

// Throws std::invalid_argument naming the field.
void Validate(const PipuckConfig& config);
// The `i2c` (device, address, timeout_ms, sensor_period_ticks), `motion`,
// `fault` sections and camera.enabled; errors "FILE:LINE: KEY: ...".
PipuckConfig ParsePipuckConfig(const YAML::Node& root, const std::string& file);
PipuckConfig LoadPipuckConfig(const std::string& file);

struct PipuckReadings {
  i2c::Sensors raw;
  std::array<int32_t, 2> steps{0, 0};
  StepCommand command;
  uint64_t transfers = 0;  // good transactions
  uint64_t faults = 0;
};

class PipuckBody final : public Body {
 public:
  // `camera` may be null. Throws std::invalid_argument on an invalid config.
  PipuckBody(const PipuckConfig& config, std::unique_ptr<i2c::I2cDevice> device,
             std::unique_ptr<camera::Camera> camera);
  ~PipuckBody() override;

  controller::SensorFrame Exchange(const controller::WheelCommand& command) override;
  void Stop() noexcept override;
  std::string name() const override { return "pipuck"; }
  bool has_camera() const override { return camera_ != nullptr; }

  bool faulted() const { return fault_.faulted(); }
  const std::string& last_fault() const { return fault_.last_fault(); }
  const PipuckReadings& readings() const { return readings_; }

 private:
  i2c::Sensors Transact(int16_t left_steps_s, int16_t right_steps_s);
  [[noreturn]] void EnterFault(const std::string& why);
  controller::SensorFrame Frame();

  PipuckConfig config_;
  std::unique_ptr<i2c::I2cDevice> device_;
  std::unique_ptr<camera::Camera> camera_;
  StepCounterUnwrapper steps_;
  PipuckReadings readings_;
  int ticks_since_transfer_ = 0;
  bool have_reading_ = false;
  FaultLatch fault_;
};

struct BodyContext;

// The registry's `pipuck` factory. Options: i2c=fake (FakeEpuck2),
// i2c_device=PATH, camera=off|fake. Throws naming the file/key/option/device.
std::unique_ptr<Body> MakePipuckBody(const BodyContext& context);

}  // namespace swarm::body
