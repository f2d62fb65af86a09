// Per-robot configuration of the `epuck-spi` body, read from the robot's
// hardware YAML (example: robot_agent/body/epuck_spi_example.yaml; every key
// is documented there and in robot_agent/README_hardware.md). Keys carry
// their unit as a suffix (`_steps_s`, `_m_s`, `_deg_s`, `_m`, `_hz`).
#pragma once

#include <cstdint>
#include <string>

#include "robot_agent/body/fault_latch.h"
#include "robot_agent/body/spi_spidev.h"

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
};

struct EpuckSpiConfig {
  std::string source = "<defaults>";  // file the config came from (for messages)
  spi::SpidevOptions spi;
  MotionCalibration motion;
  FaultPolicy fault;
  bool camera_enabled = true;         // false: no camera (camera requests answered kNone forever)
};

// Throw std::invalid_argument naming the field and value.
void Validate(const MotionCalibration& motion);
void Validate(const FaultPolicy& fault);
void Validate(const EpuckSpiConfig& config);

// The `motion` and `fault` sections (shared by the e-puck bodies): missing
// keys keep what is in `motion` / `fault`; unknown keys and bad types throw
// std::invalid_argument("FILE:LINE: KEY: ..."). Values are not validated here.
void ReadMotionAndFault(const YAML::Node& root, const std::string& file, MotionCalibration& motion, FaultPolicy& fault);

// Reads the `spi`, `motion` and `fault` sections (and `camera.enabled`) of a
// robot YAML; other top-level sections are left to their owners. Missing
// keys keep the defaults above; unknown keys in these sections, bad types and
// invalid values throw std::invalid_argument("FILE:LINE: KEY: ...").
EpuckSpiConfig ParseEpuckSpiConfig(const YAML::Node& root, const std::string& file);
EpuckSpiConfig LoadEpuckSpiConfig(const std::string& file);

}  // namespace swarm::body
