// The `pipuck` body: an e-puck2 with a Pi-puck (Raspberry Pi Zero W / Zero 2
// W) on top, a BoardBody (board_body.h: motion, faults, camera) whose every
// transaction is one I2C transaction with the e-puck2's main processor
// (i2c_codec.h, i2c_device.h): it sends the wheel speeds and returns
// proximity and the wheel step counters. The camera is V4L2 through the
// Pi-puck's USB bridge.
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
// Faults: a failed transaction or a sensor packet with a wrong checksum (a bus
// error, a short read, a stalled slave timed out by the adapter), with the
// safe stop and recovery of board_body.h; while faulted the bus is touched
// only by the probes.
#pragma once

#include <memory>

#include "robot_agent/body/board_body.h"
#include "robot_agent/body/i2c_device.h"
#include "robot_agent/body/pipuck_config.h"
#include "robot_agent/camera/camera.h"

namespace swarm::body {

class PipuckBody final : public BoardBody {
 public:
  // `camera` may be null. Throws std::invalid_argument on an invalid config
  // or without a device.
  PipuckBody(const PipuckConfig& config, std::unique_ptr<i2c::I2cDevice> device,
             std::unique_ptr<camera::Camera> camera);
};

}  // namespace swarm::body
