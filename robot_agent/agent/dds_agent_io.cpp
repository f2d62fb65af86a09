#include "robot_agent/agent/dds_agent_io.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "idl/wire_names.h"

namespace swarm::agent {
namespace {

dds::ReaderCallbacks<wire::TrialCommand> TrialCallbacks(Mailbox<wire::TrialCommand>& mailbox) {
  dds::ReaderCallbacks<wire::TrialCommand> callbacks;
  callbacks.on_sample = [&mailbox](const wire::TrialCommand& c, const dds::SampleInfo&) { mailbox.Post(c); };
  return callbacks;
}

dds::ReaderCallbacks<wire::VirtualProximity> VirtualIrCallbacks(VirtualIrMixer& mixer, Clock& clock,
                                                                std::atomic<uint64_t>& used) {
  dds::ReaderCallbacks<wire::VirtualProximity> callbacks;
  callbacks.on_sample = [&mixer, &clock, &used](const wire::VirtualProximity& v, const dds::SampleInfo&) {
    if (mixer.Update(v, clock.NowNs())) ++used;
  };
  return callbacks;
}

}  // namespace

DdsVirtualIrInput::DdsVirtualIrInput(dds::Participant& participant, VirtualIrMixer& mixer, Clock& clock)
    : reader_(participant, VirtualIrCallbacks(mixer, clock, used_)) {}

DdsAgentIo::DdsAgentIo(dds::Participant& participant, Mailbox<wire::TrialCommand>& trial_commands)
    : status_(participant),
      telemetry_(participant),
      events_(participant),
      trial_(participant, TrialCallbacks(trial_commands)) {}

bool DdsAgentIo::WaitForStatusReader(int timeout_ms) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (status_.MatchedReaders() < 1) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

void DdsAgentIo::PublishStatus(const wire::AgentStatus& status) {
  if (!status_.Write(status)) {
    ++write_failures_;
    spdlog::warn("swarm/status write failed (state {})", static_cast<int>(status.state));
  }
}

void DdsAgentIo::PublishTelemetry(const wire::Telemetry& telemetry) {
  if (!telemetry_.Write(telemetry)) ++write_failures_;  // best effort: the next one supersedes it
}

void DdsAgentIo::PublishEvent(const wire::RobotEvent& event) {
  if (!events_.Write(event)) {
    ++write_failures_;
    spdlog::error("swarm/events write failed: event seq {} lost", event.seq);
    return;
  }
  // The sender's witness of every event (the virtual lab's scenarios check
  // that each one reached the log).
  spdlog::debug("event written: trial={} seq={} kind={}", event.trial_id, event.seq,
                wire::LowerName(event.kind));
}

}  // namespace swarm::agent
