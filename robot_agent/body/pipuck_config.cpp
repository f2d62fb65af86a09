#include "robot_agent/body/pipuck_config.h"

#include <stdexcept>

#include "robot_agent/camera/yaml_fields.h"

namespace swarm::body {

namespace y = camera::yaml;

void Validate(const PipuckConfig& c) {
  i2c::Validate(c.i2c);
  Validate(c.motion);
  Validate(c.fault);
  if (c.sensor_period_ticks < 1 || c.sensor_period_ticks > 100) {
    throw std::invalid_argument("i2c.sensor_period_ticks = " + std::to_string(c.sensor_period_ticks) + ": must be in 1..100");
  }
  if (c.fault.retry_interval_ticks < c.sensor_period_ticks) {
    throw std::invalid_argument("fault.retry_interval_ticks = " + std::to_string(c.fault.retry_interval_ticks) +
                                ": must be >= i2c.sensor_period_ticks (" + std::to_string(c.sensor_period_ticks) +
                                "): probes must not exceed the e-puck2's transaction rate");
  }
}

PipuckConfig ParsePipuckConfig(const YAML::Node& root, const std::string& file) {
  PipuckConfig c;
  ReadBoardConfig(
      root, file, "i2c",
      [&](const YAML::Node& bus) {
        y::RejectUnknownKeys(file, bus, "i2c", {"device", "address", "timeout_ms", "sensor_period_ticks"});
        y::Read(file, bus, "i2c", "device", c.i2c.path);
        y::Read(file, bus, "i2c", "address", c.i2c.address);
        y::Read(file, bus, "i2c", "timeout_ms", c.i2c.timeout_ms);
        y::Read(file, bus, "i2c", "sensor_period_ticks", c.sensor_period_ticks);
      },
      c);
  y::ValidateAtKey(file, root, [&] { Validate(c); });
  return c;
}

PipuckConfig LoadPipuckConfig(const std::string& file) { return ParsePipuckConfig(y::LoadFile(file), file); }

}  // namespace swarm::body
