// Plain (idl/wire_types.h) <-> Fast DDS generated (gen_fastdds/swarm.h) types.
// Internal to swarm_dds. Every field of every type is converted, from the
// field lists of idl/wire_fields.h; the round-trip tests compare every field.
#pragma once

#include "gen_fastdds/swarm.h"
#include "gen_fastdds/swarmPubSubTypes.h"
#include "idl/wire_types.h"

namespace swarm::dds::fast {

// ToGen / FromGen for every struct of the IDL (SWARM_WIRE_STRUCTS), e.g.
//   void ToGen(const wire::Telemetry& in, msg::Telemetry& out);
//   void FromGen(const msg::Telemetry& in, wire::Telemetry& out);
#define SWARM_DECLARE_CONVERT(Name)                  \
  void ToGen(const wire::Name& in, msg::Name& out); \
  void FromGen(const msg::Name& in, wire::Name& out);
SWARM_WIRE_STRUCTS(SWARM_DECLARE_CONVERT)
#undef SWARM_DECLARE_CONVERT

// The generated type and its TopicDataType for a plain type.
template <typename Plain> struct GenOf;
template <> struct GenOf<wire::TrialCommand> { using Type = msg::TrialCommand; using PubSub = msg::TrialCommandPubSubType; };
template <> struct GenOf<wire::AgentStatus> { using Type = msg::AgentStatus; using PubSub = msg::AgentStatusPubSubType; };
template <> struct GenOf<wire::Telemetry> { using Type = msg::Telemetry; using PubSub = msg::TelemetryPubSubType; };
template <> struct GenOf<wire::RobotEvent> { using Type = msg::RobotEvent; using PubSub = msg::RobotEventPubSubType; };
template <> struct GenOf<wire::MocapPose> { using Type = msg::MocapPose; using PubSub = msg::MocapPosePubSubType; };
template <> struct GenOf<wire::VirtualProximity> { using Type = msg::VirtualProximity; using PubSub = msg::VirtualProximityPubSubType; };
template <> struct GenOf<wire::BodySensors> { using Type = msg::BodySensors; using PubSub = msg::BodySensorsPubSubType; };
template <> struct GenOf<wire::BodyCommand> { using Type = msg::BodyCommand; using PubSub = msg::BodyCommandPubSubType; };

}  // namespace swarm::dds::fast
