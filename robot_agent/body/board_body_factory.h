// The body registry's factories of the two board bodies, `epuck-spi`
// (epuck_spi_body.h) and `pipuck` (pipuck_body.h): each builds its body from
// the robot YAML of `--config` (an empty or absent file means all defaults)
// and the `--body-opt key=value` options, the device on the robot or the
// board's test double, and the V4L2 camera with the classifier configured
// from the same file's `camera:` section (camera_config.h) unless the body's
// camera.enabled or the camera's own config says no. Options, BUS being `spi`
// or `i2c`:
//   BUS=fake          the board's test double (FakeDspic, FakeEpuck2) instead
//                     of the device: a dry run on a desktop (the wheels
//                     "turn", IR reads 0)
//   BUS_device=PATH   overrides spi.device / i2c.device
//   camera=off        no camera (the controller's camera timeout decides)
//   camera=fake       the fake V4L2 device (rendered frames) behind the real
//                     V4L2 capture code
// Each throws with a message naming the file/key, option or device on any
// error; an unknown option is an error ("--body-opt x=1: not a pipuck option
// (i2c=fake, ...)").
#pragma once

#include <memory>

#include "robot_agent/body/body_registry.h"

namespace swarm::body {

// `--body epuck-spi`: SpidevDevice on spi.device (spi=fake: FakeDspic).
std::unique_ptr<Body> MakeEpuckSpiBody(const BodyContext& context);
// `--body pipuck`: I2cDevDevice on i2c.device (i2c=fake: FakeEpuck2).
std::unique_ptr<Body> MakePipuckBody(const BodyContext& context);

}  // namespace swarm::body
