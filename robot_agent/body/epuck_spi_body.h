// The `epuck-spi` body: an e-puck with the Linux extension board, a BoardBody
// (board_body.h: motion, faults, camera) whose every transaction is one
// full-duplex SPI exchange with the dsPIC (spi_codec.h): it sends this tick's
// wheel speeds and returns the IR readings and the wheel step counters. A
// reply with the bus floating high (all 0xFFFF) or an IR value beyond 12 bits
// is a failed exchange like an SpiError. See README_hardware.md.
#pragma once

#include <memory>

#include "robot_agent/body/board_body.h"
#include "robot_agent/body/epuck_spi_config.h"
#include "robot_agent/body/spi_device.h"
#include "robot_agent/camera/camera.h"

namespace swarm::body {

class EpuckSpiBody final : public BoardBody {
 public:
  // `device` is the SPI endpoint (SpidevDevice on the robot, FakeDspic in
  // tests); `camera` may be null. Throws std::invalid_argument if the config
  // is invalid or there is no device.
  EpuckSpiBody(const EpuckSpiConfig& config, std::unique_ptr<spi::SpiDevice> device,
               std::unique_ptr<camera::Camera> camera);

  // The last good reply as decoded, in firmware units (battery, accelerometer, ...).
  const spi::Sensors& raw() const;
};

}  // namespace swarm::body
