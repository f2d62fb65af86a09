// The `epuck-spi` body: an e-puck with the Linux extension board. Each
// Exchange() is one full-duplex SPI exchange with the dsPIC (spi_codec.h):
// it sends this tick's wheel speeds (m/s converted to steps/s with the
// robot's calibration, epuck_spi_motion.h) and returns the IR readings, the
// wheel step counters (for encoder odometry) and any camera answer.
//
// Faults: a failed exchange (SpiError, or a reply with the bus floating high)
// puts the body in the faulted state: it requests a motor stop on the bus
// and throws std::runtime_error from Exchange() (the agent then publishes
// FAULT). While faulted, every Exchange() throws; once every
// fault.retry_interval_ticks calls it probes the bus with a stop command, and
// after fault.recover_after_ok consecutive good probes it returns frames
// again (the first good frame after a fault still carries zero speeds: the
// wheels start again only from the next command). See README_hardware.md.
#pragma once

#include <memory>
#include <string>

#include "robot_agent/body/body.h"
#include "robot_agent/body/epuck_spi_config.h"
#include "robot_agent/body/epuck_spi_motion.h"
#include "robot_agent/body/spi_device.h"
#include "robot_agent/camera/camera.h"

namespace swarm::body {

// Everything the last good exchange reported, in firmware units, for
// telemetry and diagnostics beyond the controller's SensorFrame.
struct EpuckReadings {
  spi::Sensors raw;                       // as decoded
  std::array<int32_t, 2> steps{0, 0};     // unwrapped, since the first exchange
  StepCommand command;                    // what was sent
  uint64_t exchanges = 0;                 // good exchanges so far
  uint64_t faults = 0;                    // exchanges that failed
};

class EpuckSpiBody final : public Body {
 public:
  // `device` is the SPI endpoint (SpidevDevice on the robot, FakeDspic in
  // tests); `camera` may be null (no camera: requests are never answered and
  // the controller's camera timeout decides). Throws std::invalid_argument
  // if the config is invalid.
  EpuckSpiBody(const EpuckSpiConfig& config, std::unique_ptr<spi::SpiDevice> device,
               std::unique_ptr<camera::Camera> camera);
  ~EpuckSpiBody() override;

  controller::SensorFrame Exchange(const controller::WheelCommand& command) override;
  void Stop() noexcept override;
  std::string name() const override { return "epuck-spi"; }
  bool has_camera() const override { return camera_ != nullptr; }

  bool faulted() const { return fault_.faulted(); }
  const std::string& last_fault() const { return fault_.last_fault(); }
  const EpuckReadings& readings() const { return readings_; }

 private:
  // One exchange; throws SpiError on a failed or implausible exchange.
  spi::Sensors Transact(const spi::Command& command);
  spi::Command MotorCommand(int16_t left_steps_s, int16_t right_steps_s) const;
  [[noreturn]] void EnterFault(const std::string& why);
  controller::SensorFrame ToFrame(const spi::Sensors& sensors);

  EpuckSpiConfig config_;
  std::unique_ptr<spi::SpiDevice> device_;
  std::unique_ptr<camera::Camera> camera_;
  StepCounterUnwrapper steps_;
  EpuckReadings readings_;
  FaultLatch fault_;
};

struct BodyContext;  // robot_agent/body/body_registry.h

// The `epuck-spi` factory of the body registry (`--body epuck-spi --config
// ROBOT.yaml`): SpidevDevice on spi.device and, unless camera.enabled is
// false, the V4L2 camera with the classifier configured from the same file
// (camera_config.h). An empty config file means all defaults. Options
// (`--body-opt key=value`):
//   spi=fake          the dsPIC test double instead of spidev (a dry run on
//                     a desktop: the wheels "turn", IR reads 0)
//   spi_device=PATH   overrides spi.device
//   camera=off        no camera (the controller's camera timeout decides)
//   camera=fake       the fake V4L2 device (rendered frames) behind the real
//                     V4L2 capture code
// Throws with a message naming the file/key, option or device on any error.
std::unique_ptr<Body> MakeEpuckSpiBody(const BodyContext& context);

}  // namespace swarm::body
