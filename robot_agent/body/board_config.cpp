#include "robot_agent/body/board_config.h"

#include <cmath>
#include <stdexcept>

#include "robot_agent/camera/yaml_fields.h"

namespace swarm::body {

namespace y = camera::yaml;

namespace {
void Positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(name) + " = " + std::to_string(value) + ": must be > 0");
  }
}

void ReadMotion(const std::string& file, const YAML::Node& motion, MotionCalibration& m) {
  y::RequireMap(file, motion, "motion");
  y::RejectUnknownKeys(file, motion, "motion",
                       {"forward_command_steps_s", "forward_speed_m_s", "turn_command_steps_s", "turn_rate_deg_s",
                        "axle_m", "max_command_steps_s"});
  y::Read(file, motion, "motion", "forward_command_steps_s", m.forward_command_steps_s);
  y::Read(file, motion, "motion", "forward_speed_m_s", m.forward_speed_m_s);
  y::Read(file, motion, "motion", "turn_command_steps_s", m.turn_command_steps_s);
  y::Read(file, motion, "motion", "turn_rate_deg_s", m.turn_rate_deg_s);
  y::Read(file, motion, "motion", "axle_m", m.axle_m);
  y::Read(file, motion, "motion", "max_command_steps_s", m.max_command_steps_s);
}

void ReadFault(const std::string& file, const YAML::Node& fault, FaultPolicy& f) {
  y::RequireMap(file, fault, "fault");
  y::RejectUnknownKeys(file, fault, "fault", {"retry_interval_ticks", "recover_after_ok"});
  y::Read(file, fault, "fault", "retry_interval_ticks", f.retry_interval_ticks);
  y::Read(file, fault, "fault", "recover_after_ok", f.recover_after_ok);
}
}  // namespace

void Validate(const MotionCalibration& m) {
  Positive(m.forward_command_steps_s, "motion.forward_command_steps_s");
  Positive(m.forward_speed_m_s, "motion.forward_speed_m_s");
  Positive(m.turn_command_steps_s, "motion.turn_command_steps_s");
  Positive(m.turn_rate_deg_s, "motion.turn_rate_deg_s");
  Positive(m.axle_m, "motion.axle_m");
  if (m.max_command_steps_s <= 0 || m.max_command_steps_s > 1000) {
    throw std::invalid_argument("motion.max_command_steps_s = " + std::to_string(m.max_command_steps_s) +
                                ": must be in 1..1000 (the e-puck's steppers top out near 1000 steps/s)");
  }
}

void Validate(const FaultPolicy& fault) {
  if (fault.retry_interval_ticks < 1) {
    throw std::invalid_argument("fault.retry_interval_ticks = " + std::to_string(fault.retry_interval_ticks) +
                                ": must be >= 1");
  }
  if (fault.recover_after_ok < 1) {
    throw std::invalid_argument("fault.recover_after_ok = " + std::to_string(fault.recover_after_ok) +
                                ": must be >= 1");
  }
}

void ReadBoardConfig(const YAML::Node& root, const std::string& file, const std::string& bus_key,
                     const std::function<void(const YAML::Node& bus)>& read_bus, BoardConfig& config) {
  config.source = file;
  if (!root || root.IsNull()) return;
  if (!root.IsMap()) y::Fail(file, root, "<root>", "must be a mapping");
  const YAML::Node bus = root[bus_key];
  y::RequireMap(file, bus, bus_key);
  read_bus(bus);
  ReadMotion(file, root["motion"], config.motion);
  ReadFault(file, root["fault"], config.fault);
  const YAML::Node camera = root["camera"];
  y::RequireMap(file, camera, "camera");
  y::Read(file, camera, "camera", "enabled", config.camera_enabled);
}

}  // namespace swarm::body
