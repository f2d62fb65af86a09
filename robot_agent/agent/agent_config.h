// robot_agent's own settings from --config robot.yaml (section `agent:`),
// overridable on the command line. The rest of the file belongs to the body
// (e.g. `replay:`, the e-puck's `spi:` / `camera:` sections).
//
//   agent:
//     telemetry_rate_hz: 20     # (0, 100]
//     mocap_subject: epuck11    # reported in AgentStatus
//     max_late_ms: 250          # loop this far behind its deadlines -> FAULT
#pragma once

#include <string>

namespace swarm::agent {

struct AgentConfig {
  double telemetry_rate_hz = 20.0;
  std::string mocap_subject;
  double max_late_ms = 250.0;
  // The control loop thread's scheduling: 0 normal, 1..99 SCHED_FIFO (loop_priority.h).
  int loop_priority = 0;
};

// Reads the `agent:` section if present (a missing file section keeps the
// defaults). Throws std::invalid_argument "FILE:LINE: agent.KEY ..." on an
// unknown key or a bad value.
AgentConfig LoadAgentConfig(const std::string& path);

}  // namespace swarm::agent
