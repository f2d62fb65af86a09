// What the robot YAML of both board bodies (`epuck-spi`, `pipuck`) holds
// besides its bus section: the wheel calibration (`motion`), the fault policy
// (`fault`) and `camera.enabled`; and the parse the two share. Keys carry
// their unit as a suffix (`_steps_s`, `_m_s`, `_deg_s`, `_m`); every key is
// in robot_agent/body/epuck_spi_example.yaml and README_hardware.md.
#pragma once

#include <functional>
#include <string>

#include "robot_agent/body/fault_latch.h"

namespace YAML {
class Node;
}

namespace swarm::body {

// How wheel surface speeds (m/s, what the controller commands) become stepper
// speeds (steps/s). Forward and turning motion are calibrated separately
// because on the real robot they differ (thesis: 600 steps/s gives about
// 10 cm/s, and 410 steps/s spinning turns 90 deg in 0.9 s, neither of which
// follows from the nominal 0.129 mm per step).
struct MotionCalibration {
  double forward_command_steps_s = 600.0;  // a straight command of this many steps/s ...
  double forward_speed_m_s = 0.10;         // ... moves the robot at this speed
  double turn_command_steps_s = 410.0;     // a spin in place at +/- this many steps/s ...
  double turn_rate_deg_s = 100.0;          // ... turns at this rate (90 deg in 90 ticks of 10 ms)
  double axle_m = 0.053;                   // wheel separation the controller assumes (ControllerParams.axle_m)
  int max_command_steps_s = 800;           // both wheels scaled down together beyond this
  bool operator==(const MotionCalibration&) const = default;
};

// The part of a board body's config that does not depend on its bus.
struct BoardConfig {
  std::string source = "<defaults>";  // file the config came from (for messages)
  MotionCalibration motion;
  FaultPolicy fault;
  bool camera_enabled = true;         // false: no camera (camera requests answered kNone forever)
};

// Throw std::invalid_argument naming the field and value.
void Validate(const MotionCalibration& motion);
void Validate(const FaultPolicy& fault);

// Reads a board body's config from a robot YAML into `config`: nothing from
// an empty document (the defaults stay); else the bus section `bus_key`
// ("spi", "i2c"), a mapping, by `read_bus(section)`, then `motion`, `fault`
// and `camera.enabled`. Other top-level sections are left to their owners.
// Missing keys keep what is in `config`; unknown keys in these sections and
// bad types throw std::invalid_argument("FILE:LINE: KEY: ..."). Values are
// not validated here (the caller does, camera::yaml::ValidateAtKey).
void ReadBoardConfig(const YAML::Node& root, const std::string& file, const std::string& bus_key,
                     const std::function<void(const YAML::Node& bus)>& read_bus, BoardConfig& config);

}  // namespace swarm::body
