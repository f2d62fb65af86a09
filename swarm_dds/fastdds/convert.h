// Plain (idl/wire_types.h) <-> Fast DDS generated (gen_fastdds/swarm.h) types.
// Internal to swarm_dds. Every field of every type is converted; the
// round-trip tests compare every field.
#pragma once

#include "gen_fastdds/swarm.h"
#include "gen_fastdds/swarmPubSubTypes.h"
#include "idl/wire_types.h"

namespace swarm::dds::fast {

void ToGen(const wire::Pose2D& in, msg::Pose2D& out);
void ToGen(const wire::ControllerParams& in, msg::ControllerParams& out);
void ToGen(const wire::TrialCommand& in, msg::TrialCommand& out);
void ToGen(const wire::AgentStatus& in, msg::AgentStatus& out);
void ToGen(const wire::Telemetry& in, msg::Telemetry& out);
void ToGen(const wire::RobotEvent& in, msg::RobotEvent& out);
void ToGen(const wire::MocapPose& in, msg::MocapPose& out);
void ToGen(const wire::VirtualProximity& in, msg::VirtualProximity& out);
void ToGen(const wire::BodySensors& in, msg::BodySensors& out);
void ToGen(const wire::BodyCommand& in, msg::BodyCommand& out);

void FromGen(const msg::Pose2D& in, wire::Pose2D& out);
void FromGen(const msg::ControllerParams& in, wire::ControllerParams& out);
void FromGen(const msg::TrialCommand& in, wire::TrialCommand& out);
void FromGen(const msg::AgentStatus& in, wire::AgentStatus& out);
void FromGen(const msg::Telemetry& in, wire::Telemetry& out);
void FromGen(const msg::RobotEvent& in, wire::RobotEvent& out);
void FromGen(const msg::MocapPose& in, wire::MocapPose& out);
void FromGen(const msg::VirtualProximity& in, wire::VirtualProximity& out);
void FromGen(const msg::BodySensors& in, wire::BodySensors& out);
void FromGen(const msg::BodyCommand& in, wire::BodyCommand& out);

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
