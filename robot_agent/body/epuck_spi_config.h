// Per-robot configuration of the `epuck-spi` body, read from the robot's
// hardware YAML (example: robot_agent/body/epuck_spi_example.yaml; every key
// is documented there and in robot_agent/README_hardware.md): the `spi`
// section and what every board body has (board_config.h).
#pragma once

#include <string>

#include "robot_agent/body/board_config.h"
#include "robot_agent/body/spi_spidev.h"

namespace YAML {
class Node;
}

namespace swarm::body {

struct EpuckSpiConfig : BoardConfig {
  spi::SpidevOptions spi;
};

// Throws std::invalid_argument naming the field and value.
void Validate(const EpuckSpiConfig& config);

// Reads the `spi`, `motion` and `fault` sections (and `camera.enabled`) of a
// robot YAML; other top-level sections are left to their owners. Missing
// keys keep the defaults above; unknown keys in these sections, bad types and
// invalid values throw std::invalid_argument("FILE:LINE: KEY: ...").
EpuckSpiConfig ParseEpuckSpiConfig(const YAML::Node& root, const std::string& file);
EpuckSpiConfig LoadEpuckSpiConfig(const std::string& file);

}  // namespace swarm::body
