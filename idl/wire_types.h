// Plain C++ value types mirroring idl/swarm.idl, one for one.
//
// Application code (robot_agent, sim_agents, ground_station, vicon_bridge)
// uses only these; each DDS backend converts them to and from its vendor's
// generated types. Field names, units and frames are exactly the IDL's. The
// fields of each struct are listed once, in idl/wire_fields.h (with their
// defaults, units and frames); the structs below are made from those lists,
// and so are both backends' conversions, ForEachField and what uses it. The
// round-trip tests in swarm_dds/ compare every field.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "idl/wire_enums.h"
#include "idl/wire_fields.h"

namespace swarm::wire {

// Raw IR proximity readings, index = e-puck sensor number.
using IrReadings = std::array<uint16_t, 8>;

// The IDL's enums, from their lists in wire_enums.h (values 0, 1, ...).
#define SWARM_WIRE_ENUMERATOR(cpp, idl) cpp,
#define SWARM_WIRE_ENUM(Name) enum class Name : int32_t { SWARM_ENUM_##Name(SWARM_WIRE_ENUMERATOR) };
SWARM_WIRE_ENUMS(SWARM_WIRE_ENUM)
#undef SWARM_WIRE_ENUM
#undef SWARM_WIRE_ENUMERATOR

// Every struct of the IDL, from its field list in wire_fields.h (which says
// what each struct is and each field's unit and frame), in SWARM_WIRE_STRUCTS'
// order: nested structs first.
#define SWARM_WIRE_MEMBER(type, name, init) type name = init;
#define SWARM_WIRE_STRUCT(Name)                  \
  struct Name {                                  \
    SWARM_FIELDS_##Name(SWARM_WIRE_MEMBER)       \
    bool operator==(const Name&) const = default; \
  };
SWARM_WIRE_STRUCTS(SWARM_WIRE_STRUCT)
#undef SWARM_WIRE_STRUCT
#undef SWARM_WIRE_MEMBER

// The dead reckoning turns each nominal increment (ds, dyaw) into
// ds' = distance_scale * ds and dyaw' = turn_scale * dyaw + curvature_rad_per_m * ds';
// neutral is the nominal odometry (no correction).
inline bool IsNeutral(const OdometryCalibration& c) {
  return c.distance_scale == 1.0 && c.turn_scale == 1.0 && c.curvature_rad_per_m == 0.0;
}

// AGENT_LOST and HANDOVER rows are the ground station's, not the robot's:
// their t_ns is the trial time (recorder clock, ns since START).
inline bool WrittenByGroundStation(EventKind kind) {
  return kind == EventKind::kAgentLost || kind == EventKind::kHandover;
}

// ForEachField(s, visit) calls visit(name, value) for every field of wire
// struct `s`, in IDL order (name: the IDL field name; value: a const
// reference). Nested structs are one value: visit recurses if it wants to.
#define SWARM_WIRE_VISIT(type, name, init) visit(#name, s.name);
#define SWARM_WIRE_FOR_EACH_FIELD(Name)                   \
  template <typename Visit>                               \
  void ForEachField(const Name& s, Visit&& visit) {       \
    SWARM_FIELDS_##Name(SWARM_WIRE_VISIT)                 \
  }
SWARM_WIRE_STRUCTS(SWARM_WIRE_FOR_EACH_FIELD)
#undef SWARM_WIRE_FOR_EACH_FIELD
#undef SWARM_WIRE_VISIT

}  // namespace swarm::wire
