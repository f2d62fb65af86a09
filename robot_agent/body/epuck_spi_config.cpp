#include "robot_agent/body/epuck_spi_config.h"

#include <stdexcept>

#include "robot_agent/camera/yaml_fields.h"

namespace swarm::body {

namespace y = camera::yaml;

namespace {
// The `spi` section; mode, word size and clock are range-checked here, at
// their own lines, because they are narrowed into the options' small types.
void ReadSpi(const std::string& file, const YAML::Node& spi, spi::SpidevOptions& o) {
  y::RejectUnknownKeys(file, spi, "spi", {"device", "speed_hz", "mode", "bits_per_word"});
  int mode = o.mode, bits = o.bits_per_word;
  long long speed = o.speed_hz;
  y::Read(file, spi, "spi", "device", o.path);
  y::Read(file, spi, "spi", "mode", mode);
  y::Read(file, spi, "spi", "bits_per_word", bits);
  y::Read(file, spi, "spi", "speed_hz", speed);
  if (mode < 0 || mode > 3) y::Fail(file, spi["mode"], "spi.mode", std::to_string(mode) + ": must be 0..3");
  if (bits != 8 && bits != 16) y::Fail(file, spi["bits_per_word"], "spi.bits_per_word", std::to_string(bits) + ": must be 8 or 16");
  if (speed <= 0 || speed > 100'000'000) y::Fail(file, spi["speed_hz"], "spi.speed_hz", std::to_string(speed) + ": must be in 1..1e8");
  o.mode = static_cast<uint8_t>(mode);
  o.bits_per_word = static_cast<uint8_t>(bits);
  o.speed_hz = static_cast<uint32_t>(speed);
}
}  // namespace

void Validate(const EpuckSpiConfig& config) {
  spi::Validate(config.spi);
  Validate(config.motion);
  Validate(config.fault);
}

EpuckSpiConfig ParseEpuckSpiConfig(const YAML::Node& root, const std::string& file) {
  EpuckSpiConfig c;
  ReadBoardConfig(root, file, "spi", [&](const YAML::Node& spi) { ReadSpi(file, spi, c.spi); }, c);
  y::ValidateAtKey(file, root, [&] { Validate(c); });  // e.g. "robot.yaml:12: motion.axle_m = -1: must be > 0"
  return c;
}

EpuckSpiConfig LoadEpuckSpiConfig(const std::string& file) { return ParseEpuckSpiConfig(y::LoadFile(file), file); }

}  // namespace swarm::body
