// The agent's DDS side: writers for swarm/status, swarm/telemetry and
// swarm/events, and the reader of swarm/trial, whose samples go to the loop's
// mailbox. The agent never reads another robot's data or any coordinates
// (docs/design.md section 1: it only senses itself). The one other reader, for mixed trials
// and real bodies only, is sim/virtual_ir (DdsVirtualIrInput): IR values, not
// coordinates, and only this robot's are kept.
#pragma once

#include <atomic>
#include <cstdint>

#include "robot_agent/agent/agent_loop.h"
#include "robot_agent/agent/agent_sink.h"
#include "robot_agent/agent/mailbox.h"
#include "robot_agent/agent/virtual_ir_mixer.h"
#include "swarm_dds/participant.h"

namespace swarm::agent {

class DdsAgentIo final : public AgentSink {
 public:
  DdsAgentIo(dds::Participant& participant, Mailbox<wire::TrialCommand>& trial_commands);

  void PublishStatus(const wire::AgentStatus& status) override;
  void PublishTelemetry(const wire::Telemetry& telemetry) override;
  void PublishEvent(const wire::RobotEvent& event) override;

  uint64_t write_failures() const { return write_failures_.load(); }
  // Waits up to timeout_ms for at least one matched swarm/status reader
  // (before exiting on a startup failure, so the FAULT is seen). Returns
  // true if one matched.
  bool WaitForStatusReader(int timeout_ms) const;

 private:
  dds::Writer<wire::AgentStatus> status_;
  dds::Writer<wire::Telemetry> telemetry_;
  dds::Writer<wire::RobotEvent> events_;
  dds::Reader<wire::TrialCommand> trial_;
  std::atomic<uint64_t> write_failures_{0};
};

// sim/virtual_ir -> `mixer` (which keeps only this robot's samples), each
// stamped on arrival with `clock`, the control loop's clock, so staleness is
// judged on the robot's own time. `mixer` and `clock` must outlive this.
class DdsVirtualIrInput {
 public:
  DdsVirtualIrInput(dds::Participant& participant, VirtualIrMixer& mixer, Clock& clock);

  uint64_t samples_used() const { return used_.load(); }  // those for this robot
  int MatchedWriters() const { return reader_.MatchedWriters(); }

 private:
  std::atomic<uint64_t> used_{0};  // declared first: outlives the reader's callbacks
  dds::Reader<wire::VirtualProximity> reader_;
};

}  // namespace swarm::agent
