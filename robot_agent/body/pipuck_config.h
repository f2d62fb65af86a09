// Per-robot configuration of the `pipuck` body (e-puck2 + Pi-puck), read from
// the robot's hardware YAML: the `i2c` section and what every board body has
// (board_config.h). Keys: README_hardware.md ("The Pi-puck body").
#pragma once

#include <string>

#include "robot_agent/body/board_config.h"
#include "robot_agent/body/i2c_device.h"

namespace YAML {
class Node;
}

namespace swarm::body {

struct PipuckConfig : BoardConfig {
  i2c::I2cDevOptions i2c;
  int sensor_period_ticks = 5;  // one transaction every N ticks (5 = 20 Hz, the e-puck2's limit)
};

// Throws std::invalid_argument naming the field.
void Validate(const PipuckConfig& config);
// The `i2c` (device, address, timeout_ms, sensor_period_ticks), `motion`,
// `fault` sections and camera.enabled; errors "FILE:LINE: KEY: ...".
PipuckConfig ParsePipuckConfig(const YAML::Node& root, const std::string& file);
PipuckConfig LoadPipuckConfig(const std::string& file);

}  // namespace swarm::body
