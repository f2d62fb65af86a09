// Internal to swarm_dds: what the vendor backends share. Vendor-free.
//
// `VisitTopic` maps a run-time TopicId to its plain value type, so each backend
// writes its writer/reader once as a template over the plain type. `KeyOf`
// gives the instance key of a sample (the topic's @key field).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "swarm_dds/participant.h"

namespace swarm::dds::detail {

std::unique_ptr<Participant> CreateFastDdsParticipant(const ParticipantOptions& options);
std::unique_ptr<Participant> CreateCycloneDdsParticipant(const ParticipantOptions& options);

// ParticipantOptions::socket_receive_buffer_bytes clamped to what the kernel
// grants without privileges (net.core.rmem_max), with a warning when it
// clamps. 0 stays 0 (vendor default).
int64_t ReceiveBufferBytes(int64_t requested);

template <typename T>
struct TypeTag {
  using type = T;
};

template <typename F>
decltype(auto) VisitTopic(TopicId id, F&& f) {
  switch (id) {
    case TopicId::kTrial: return f(TypeTag<wire::TrialCommand>{});
    case TopicId::kStatus: return f(TypeTag<wire::AgentStatus>{});
    case TopicId::kTelemetry: return f(TypeTag<wire::Telemetry>{});
    case TopicId::kEvents: return f(TypeTag<wire::RobotEvent>{});
    case TopicId::kMocap: return f(TypeTag<wire::MocapPose>{});
    case TopicId::kVirtualIr: return f(TypeTag<wire::VirtualProximity>{});
    case TopicId::kBodySensors: return f(TypeTag<wire::BodySensors>{});
    case TopicId::kBodyCommand: return f(TypeTag<wire::BodyCommand>{});
  }
  throw std::invalid_argument("swarm_dds: unknown TopicId " + std::to_string(static_cast<int>(id)));
}

inline const std::string& KeyOf(const wire::TrialCommand& s) { return s.trial_id; }
inline const std::string& KeyOf(const wire::AgentStatus& s) { return s.robot_id; }
inline const std::string& KeyOf(const wire::Telemetry& s) { return s.robot_id; }
inline const std::string& KeyOf(const wire::RobotEvent& s) { return s.robot_id; }
inline const std::string& KeyOf(const wire::MocapPose& s) { return s.subject; }
inline const std::string& KeyOf(const wire::VirtualProximity& s) { return s.robot_id; }
inline const std::string& KeyOf(const wire::BodySensors& s) { return s.robot_id; }
inline const std::string& KeyOf(const wire::BodyCommand& s) { return s.robot_id; }

}  // namespace swarm::dds::detail
