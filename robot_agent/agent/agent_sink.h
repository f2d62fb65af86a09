// Where an agent's outgoing samples go: DDS writers in the executable
// (dds_agent_io.h), a recorder in tests. The agent logic only sees this.
#pragma once

#include "idl/wire_types.h"

namespace swarm::agent {

class AgentSink {
 public:
  virtual ~AgentSink() = default;
  virtual void PublishStatus(const wire::AgentStatus& status) = 0;       // swarm/status
  virtual void PublishTelemetry(const wire::Telemetry& telemetry) = 0;   // swarm/telemetry
  virtual void PublishEvent(const wire::RobotEvent& event) = 0;          // swarm/events
};

}  // namespace swarm::agent
