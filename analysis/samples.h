// Plain input records for the trial analysis (analysis).
//
// Each struct mirrors one row of the trial log (docs/design.md section 8, "The log") so the
// log reader maps a row to a struct field for field, and the live path maps a
// DDS sample (swarm::wire type + the recorder's receive time) the same way.
// No SQLite, DDS or Eigen here: this header is included by the recorder, the
// dashboard and the report.
//
// Clocks (see analysis/README.md, "Clocks"):
//   - `t_ns` is the SOURCE's time: for OdomSample/EventSample the robot's clock,
//     ns since the robot received START; for TruthSample the mocap clock (any
//     epoch; the sim uses its sim clock, ns since START).
//   - `recv_ns` is the recorder's receive time (ground station clock, any
//     epoch, e.g. CLOCK_REALTIME ns), the same clock for every table.
// Frames: OdomSample/EventSample poses are in the robot's own odom frame
// (origin and zero heading where it stood at START). TruthSample and
// ArenaPolygon are in the mocap (arena) frame. Metres, radians, CCW positive.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "idl/wire_types.h"

namespace swarm::analysis {

// The fields of the three sample records, in their table's column order,
// each column named like its field: F(type, name, default). The lists make
// the structs below and LogReader's SELECTs and row reading
// (ground_station/log/log_reader.cpp); a field added to a list is read from
// its column, which ground_station/log/schema.sql must have.

// One row of `mocap`: a ground-truth pose of one subject (a robot's markers).
#define SWARM_RECORD_FIELDS_TruthSample(F)                                                      \
  F(std::string, subject, {})  /* mocap subject name (agents.mocap_subject) */                  \
  F(uint64_t, frame, 0)        /* mocap frame number */                                         \
  F(int64_t, t_ns, 0)          /* mocap clock */                                                \
  F(int64_t, recv_ns, 0)       /* recorder clock */                                             \
  F(double, x_m, 0.0)          /* mocap frame */                                                \
  F(double, y_m, 0.0)                                                                           \
  F(double, z_m, 0.0)                                                                           \
  F(double, yaw_rad, 0.0)      /* heading about +z, mocap frame, CCW from +x */                 \
  F(bool, occluded, false)     /* true: pose fields are not valid; the sample is skipped */

// One row of `telemetry`: the robot's dead-reckoned pose (what it believes).
#define SWARM_RECORD_FIELDS_OdomSample(F)                                                       \
  F(std::string, robot_id, {})                                                                  \
  F(uint32_t, seq, 0)                                                                           \
  F(int64_t, t_ns, 0)          /* robot clock, ns since START */                                \
  F(int64_t, recv_ns, 0)       /* recorder clock */                                             \
  F(double, x_m, 0.0)          /* robot's odom frame */                                         \
  F(double, y_m, 0.0)                                                                           \
  F(double, yaw_rad, 0.0)                                                                       \
  F(wire::FsmState, fsm_state, wire::FsmState::kStopped)                                        \
  F(double, odom_distance_m, 0.0) /* distance the robot believes it travelled since START */

// One row of `events`: a controller event (RobotEvent), robot's clock and frame.
#define SWARM_RECORD_FIELDS_EventSample(F)                                                      \
  F(std::string, robot_id, {})                                                                  \
  F(uint32_t, seq, 0)                                                                           \
  F(int64_t, t_ns, 0)          /* robot clock, ns since START */                                \
  F(int64_t, recv_ns, 0)       /* recorder clock */                                             \
  F(wire::EventKind, kind, wire::EventKind::kObstacleConfirmed)                                 \
  F(double, x_m, 0.0)          /* robot's dead-reckoned pose at the event, odom frame */        \
  F(double, y_m, 0.0)                                                                           \
  F(double, yaw_rad, 0.0)                                                                       \
  F(double, point_x_m, 0.0)    /* collision point, odom frame (point events) */                 \
  F(double, point_y_m, 0.0)                                                                     \
  F(wire::ObstacleKind, obstacle_kind, wire::ObstacleKind::kUnknown) /* decided kind */         \
  F(wire::CameraClass, camera_class, wire::CameraClass::kNone)       /* raw camera answer */    \
  F(int16_t, sensor, -1)                                                                        \
  F(double, angle_rad, 0.0)                                                                     \
  F(std::string, detail, {})

#define SWARM_RECORD_MEMBER(type, name, init) type name = init;
struct TruthSample {
  SWARM_RECORD_FIELDS_TruthSample(SWARM_RECORD_MEMBER)
};
struct OdomSample {
  SWARM_RECORD_FIELDS_OdomSample(SWARM_RECORD_MEMBER)
};
struct EventSample {
  SWARM_RECORD_FIELDS_EventSample(SWARM_RECORD_MEMBER)
};
#undef SWARM_RECORD_MEMBER

// One row of `agents`: who took part.
struct AgentInfo {
  std::string robot_id;
  wire::AgentKind kind = wire::AgentKind::kSim;
  std::string dds_vendor;     // "fastdds" | "cyclonedds"
  std::string mocap_subject;  // empty: the subject is named like the robot id
  // The subject whose truth belongs to this robot.
  const std::string& Subject() const { return mocap_subject.empty() ? robot_id : mocap_subject; }
};

// One row of `agent_kinds`: from trial time t_ns on, the robot is `kind` and
// its truth is `mocap_subject`'s (a hand-over to a sim stand-in changes both).
struct AgentSegment {
  std::string robot_id;
  wire::AgentKind kind = wire::AgentKind::kReal;
  std::string mocap_subject;
  int64_t t_ns = 0;         // trial time, ns since START (recorder clock)
  std::string reason;       // "start" | "agent lost" | "sim_agents died"
};

// Points and the arena floor (common/geometry.h). The arena is in the mocap
// frame, metres: a simple outer polygon (either winding) minus optional
// holes (obstacles inside the arena), as the log's arena_json holds it.
using swarm::Point2;
using ArenaPolygon = PolygonWithHoles;

// Everything the analysis reads about one trial: the log's rows plus the arena.
struct TrialData {
  ArenaPolygon arena;
  std::vector<AgentInfo> agents;
  std::vector<TruthSample> truth;  // any order
  std::vector<OdomSample> odom;    // any order
  std::vector<EventSample> events;
  // Who each robot was over time, in log order (empty in a log from before
  // hand-overs, or of a trial without them: then a robot is its agent row).
  std::vector<AgentSegment> segments;
  // Recorder time at which START was published (trial.start_ns); 0 = unknown,
  // then the earliest robot sample defines it (see README "Clocks").
  int64_t start_recv_ns = 0;
};

}  // namespace swarm::analysis
