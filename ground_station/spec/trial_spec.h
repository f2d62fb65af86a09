// A trial spec: everything the ground station needs to run one trial.
//
// This is the validated, SI-unit form of a trial spec YAML file (schema in
// ground_station/README.md). Build it with LoadTrialSpec / ParseTrialSpec
// (spec_loader.h): every value here has passed its range checks. All
// positions are in the mocap (arena) frame, metres, right-handed, yaw
// counter-clockwise from +x.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "idl/wire_types.h"

namespace swarm::spec {

// A point in the mocap (arena) frame, metres.
struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
  bool operator==(const Point2&) const = default;
};

enum class ArenaShape { kRectangle, kWedge, kPolygon };

// The arena as a polygon with holes, mocap frame. `outer` is always filled
// (a rectangle or wedge is expanded to its polygon), counter-clockwise.
struct Arena {
  ArenaShape shape = ArenaShape::kRectangle;
  // Rectangle / wedge room: [origin, origin + (width, height)].
  Point2 origin;
  double width_m = 0.0;
  double height_m = 0.0;
  // Wedge only: a dead-end channel on the room's +x wall, centred in y. Its
  // walls close at full angle theta toward an end wall of end_width_m at
  // depth length_m (theta = 0: parallel walls).
  double theta_rad = 0.0;
  double length_m = 0.0;
  double end_width_m = 0.0;
  std::vector<Point2> outer;                   // boundary polygon, counter-clockwise
  std::vector<std::vector<Point2>> obstacles;  // inner obstacles (holes), each a polygon
  // Bounding box of `outer`.
  double x_min_m = 0.0, y_min_m = 0.0, x_max_m = 0.0, y_max_m = 0.0;
};

// real: must show up within the discovery timeout; sim: always simulated;
// auto: real if an agent claims the id in time, else simulated.
enum class SlotMode { kReal, kSim, kAuto };

struct RobotSlot {
  std::string id;             // robot id, [A-Za-z0-9_-]+
  SlotMode mode = SlotMode::kAuto;
  std::string mocap_subject;  // defaults to the id
  bool has_start_pose = false;
  wire::Pose2D start_pose;    // mocap frame; used when the slot is simulated
};

struct ViconSettings {
  std::string host = "127.0.0.1";  // Vicon Tracker host (UDP object stream)
  int port = 51001;                // UDP port of the object stream
  std::string command;             // optional command line that starts the bridge; empty = started elsewhere
};

enum class MocapKind { kSim, kVicon };

struct MocapSource {
  MocapKind kind = MocapKind::kSim;
  double rate_hz = 100.0;         // truth rate (sim) / expected frame rate (vicon)
  double noise_m = 0.0;           // sim: position noise sigma
  double occlusion_prob = 0.0;    // sim: probability a frame is marked occluded
  ViconSettings vicon;
};

// The trial ends at whichever comes first (or at Ctrl-C).
struct StopCondition {
  double duration_s = 0.0;  // 0 = no time limit
  double coverage = 0.0;    // stop when coverage >= this; 0 = no coverage stop
};

// Simulated-world settings; the simulator's own SimSpec is built from these
// (see sim_spec_builder.h once sim_agents defines it).
struct SimSettings {
  double speed = 1.0;            // speed factor vs real time; 0 = as fast as possible
  uint64_t seed = 1;             // world and trial seed
  std::string error_model = "default";  // "none" | "default" (thesis-like errors)
  double lux = 310.0;            // arena illuminance (camera misclassification), thesis 310 / 147
  double tick_s = 0.01;          // world tick
};

struct DdsSettings {
  std::string vendor = "fastdds";  // "fastdds" | "cyclonedds"
  int domain = 0;                  // 0..232
  std::string config_file;         // optional vendor XML
};

struct TrialSpec {
  std::string source_path;  // file the spec came from ("<string>" when parsed from text)
  std::string text;         // the YAML text as given
  std::string name;         // trial name, [A-Za-z0-9_.-]+
  Arena arena;
  std::vector<RobotSlot> robots;
  MocapSource mocap;
  wire::ControllerParams controller;  // SI, thesis defaults for what the spec leaves out
  StopCondition stop;
  SimSettings sim;
  DdsSettings dds;
  std::string log_path;          // empty = runs/<trial id>/log.db
  double discovery_timeout_s = 5.0;
  double coverage_cell_m = 0.01; // analysis grid cell
};

const char* SlotModeName(SlotMode mode);  // "real" | "sim" | "auto"

}  // namespace swarm::spec
