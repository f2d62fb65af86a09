// Plain (idl/wire_types.h) <-> Cyclone DDS generated C (gen_cyclone/swarm.h)
// types. Internal to swarm_dds. Every field of every type is converted, from
// the field lists of idl/wire_fields.h.
//
// ToGen builds a *borrowing* view for dds_write: its char* point into the
// plain sample's strings, and sequences into `scratch`, so both must outlive
// the write. Nothing in it is to be freed. FromGen deep-copies.
#pragma once

#include <vector>

#include "gen_cyclone/swarm.h"
#include "idl/wire_types.h"

namespace swarm::dds::cyclone {

// Storage for the pointer arrays a borrowing view needs.
struct Scratch {
  std::vector<char*> strings;
  std::vector<swarm_msg_RobotCalibration> calibrations;  // TrialCommand.calibrations
};

// ToGen / FromGen for every struct of the IDL (SWARM_WIRE_STRUCTS), e.g.
//   void ToGen(const wire::Telemetry& in, swarm_msg_Telemetry& out, Scratch& scratch);
//   void FromGen(const swarm_msg_Telemetry& in, wire::Telemetry& out);
#define SWARM_DECLARE_CONVERT(Name)                                               \
  void ToGen(const wire::Name& in, swarm_msg_##Name& out, Scratch& scratch); \
  void FromGen(const swarm_msg_##Name& in, wire::Name& out);
SWARM_WIRE_STRUCTS(SWARM_DECLARE_CONVERT)
#undef SWARM_DECLARE_CONVERT

// The generated C type and its topic descriptor for a plain type.
template <typename Plain> struct GenOf;
template <> struct GenOf<wire::TrialCommand> { using Type = swarm_msg_TrialCommand; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_TrialCommand_desc; } };
template <> struct GenOf<wire::AgentStatus> { using Type = swarm_msg_AgentStatus; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_AgentStatus_desc; } };
template <> struct GenOf<wire::Telemetry> { using Type = swarm_msg_Telemetry; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_Telemetry_desc; } };
template <> struct GenOf<wire::RobotEvent> { using Type = swarm_msg_RobotEvent; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_RobotEvent_desc; } };
template <> struct GenOf<wire::MocapPose> { using Type = swarm_msg_MocapPose; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_MocapPose_desc; } };
template <> struct GenOf<wire::VirtualProximity> { using Type = swarm_msg_VirtualProximity; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_VirtualProximity_desc; } };
template <> struct GenOf<wire::BodySensors> { using Type = swarm_msg_BodySensors; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_BodySensors_desc; } };
template <> struct GenOf<wire::BodyCommand> { using Type = swarm_msg_BodyCommand; static const dds_topic_descriptor_t* Desc() { return &swarm_msg_BodyCommand_desc; } };

}  // namespace swarm::dds::cyclone
