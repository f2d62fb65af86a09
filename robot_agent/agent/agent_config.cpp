#include "robot_agent/agent/agent_config.h"

#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "common/yaml_file.h"
#include "robot_agent/agent/loop_priority.h"

namespace swarm::agent {

AgentConfig LoadAgentConfig(const std::string& path) {
  AgentConfig config;
  const YAML::Node root = common::LoadYamlFile(path, "cannot open config file");
  const YAML::Node agent = root["agent"];
  if (!agent) return config;
  auto where = [&](const YAML::Node& n, const std::string& key) {
    return path + ":" + std::to_string(n.Mark().line + 1) + ": agent." + key;
  };
  if (!agent.IsMap()) throw std::invalid_argument(where(agent, "") + " must be a map");
  for (const auto& kv : agent) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    try {
      if (key == "telemetry_rate_hz") {
        config.telemetry_rate_hz = v.as<double>();
        if (!(config.telemetry_rate_hz > 0.0 && config.telemetry_rate_hz <= 100.0)) {
          throw std::invalid_argument(where(v, key) + " = " + v.as<std::string>() + ": must be in (0, 100]");
        }
      } else if (key == "mocap_subject") {
        config.mocap_subject = v.as<std::string>();
      } else if (key == "max_late_ms") {
        config.max_late_ms = v.as<double>();
        if (!(config.max_late_ms >= 10.0)) {
          throw std::invalid_argument(where(v, key) + " = " + v.as<std::string>() + ": must be >= 10");
        }
      } else if (key == "loop_priority") {
        config.loop_priority = v.as<int>();
        if (config.loop_priority < 0 || config.loop_priority > kMaxLoopPriority) {
          throw std::invalid_argument(where(v, key) + " = " + v.as<std::string>() +
                                      ": must be 0 (normal) or 1.." + std::to_string(kMaxLoopPriority) + " (SCHED_FIFO)");
        }
      } else {
        throw std::invalid_argument(where(kv.first, key) +
                                    ": unknown key (telemetry_rate_hz, mocap_subject, max_late_ms, loop_priority)");
      }
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(where(v, key) + ": not a valid value");
    }
  }
  return config;
}

}  // namespace swarm::agent
