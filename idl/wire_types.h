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

#include "idl/wire_fields.h"

namespace swarm::wire {

// Raw IR proximity readings, index = e-puck sensor number.
using IrReadings = std::array<uint16_t, 8>;

// A member with its default, from a field list.
#define SWARM_WIRE_MEMBER(type, name, init) type name = init;

struct Pose2D {
  SWARM_FIELDS_Pose2D(SWARM_WIRE_MEMBER)
  bool operator==(const Pose2D&) const = default;
};

enum class TrialAction : int32_t { kPrepare = 0, kStart, kStop, kAbort };
enum class RepelMethod : int32_t { kTurnBack = 0, kHeading, kRandomRange, kBraitenberg, kSensorTable };
enum class OdometryMode : int32_t { kTime = 0, kEncoder };
enum class CollisionOffset : int32_t { kText = 0, kAppendix };
enum class DebounceMode : int32_t { kText = 0, kConsecutive, kAppendix };
enum class BannedTurn : int32_t { kReflect = 0, kTangent, kAppendix };
enum class DeadEndEscape : int32_t { kOff = 0, kRetreat };

struct ControllerParams {
  SWARM_FIELDS_ControllerParams(SWARM_WIRE_MEMBER)
  bool operator==(const ControllerParams&) const = default;
};

// A robot's odometry calibration (`swarm-gs calibrate`): the dead reckoning
// turns each nominal increment (ds, dyaw) into ds' = distance_scale * ds and
// dyaw' = turn_scale * dyaw + curvature_rad_per_m * ds'. Neutral = nominal.
struct OdometryCalibration {
  SWARM_FIELDS_OdometryCalibration(SWARM_WIRE_MEMBER)
  bool operator==(const OdometryCalibration&) const = default;
  bool neutral() const { return distance_scale == 1.0 && turn_scale == 1.0 && curvature_rad_per_m == 0.0; }
};

// One robot's calibration for one odometry mode, carried in TrialCommand.
struct RobotCalibration {
  SWARM_FIELDS_RobotCalibration(SWARM_WIRE_MEMBER)
  bool operator==(const RobotCalibration&) const = default;
};

struct TrialCommand {
  SWARM_FIELDS_TrialCommand(SWARM_WIRE_MEMBER)
  bool operator==(const TrialCommand&) const = default;
};

enum class AgentKind : int32_t { kReal = 0, kSim };
enum class AgentState : int32_t { kIdle = 0, kReady, kRunning, kFinished, kFault };

struct AgentStatus {
  SWARM_FIELDS_AgentStatus(SWARM_WIRE_MEMBER)
  bool operator==(const AgentStatus&) const = default;
};

enum class FsmState : int32_t {
  kChooseAngle = 0,
  kTurning,
  kChooseStep,
  kMoving,
  kDebounce,
  kFaceObstacle,
  kCameraWait,
  kRepelTurn,
  kRepelMove,
  kStopped
};

struct Telemetry {
  SWARM_FIELDS_Telemetry(SWARM_WIRE_MEMBER)
  bool operator==(const Telemetry&) const = default;
};

enum class EventKind : int32_t {
  kObstacleConfirmed = 0,
  kCameraResult,
  kPointStored,
  kPointDuplicate,
  kPointEscaped,
  kPointForgotten,
  kRepelObstacle,
  kRepelBanned,
  kTrialStart,
  kTrialStop,
  kAgentLost,
  kFault,
  kHandover  // ground station: a sim stand-in took the robot over
};

// AGENT_LOST and HANDOVER rows are the ground station's, not the robot's:
// their t_ns is the trial time (recorder clock, ns since START).
inline bool WrittenByGroundStation(EventKind kind) {
  return kind == EventKind::kAgentLost || kind == EventKind::kHandover;
}
enum class ObstacleKind : int32_t { kUnknown = 0, kRobot, kBoundary };
enum class CameraClass : int32_t { kNone = 0, kRobot, kBoundary, kNeither };

struct RobotEvent {
  SWARM_FIELDS_RobotEvent(SWARM_WIRE_MEMBER)
  bool operator==(const RobotEvent&) const = default;
};

struct MocapPose {
  SWARM_FIELDS_MocapPose(SWARM_WIRE_MEMBER)
  bool operator==(const MocapPose&) const = default;
};

struct VirtualProximity {
  SWARM_FIELDS_VirtualProximity(SWARM_WIRE_MEMBER)
  bool operator==(const VirtualProximity&) const = default;
};

struct BodySensors {
  SWARM_FIELDS_BodySensors(SWARM_WIRE_MEMBER)
  bool operator==(const BodySensors&) const = default;
};

struct BodyCommand {
  SWARM_FIELDS_BodyCommand(SWARM_WIRE_MEMBER)
  bool operator==(const BodyCommand&) const = default;
};

#undef SWARM_WIRE_MEMBER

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
