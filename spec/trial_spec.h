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

#include "common/geometry.h"
#include "idl/enum_names.h"
#include "idl/wire_types.h"

namespace swarm::spec {

// Points in the mocap (arena) frame, metres (common/geometry.h).
using swarm::Point2;

// The arena: its shape as the spec gives it (common/geometry.h), with
// `outer` filled for every kind (a rectangle or dead end is expanded to its
// polygon by the simulator's own geometry, sim::BuildArena, so sim and
// analysis agree) and its bounding box.
struct Arena : ArenaShape {
  // Bounding box of `outer`.
  double x_min_m = 0.0, y_min_m = 0.0, x_max_m = 0.0, y_max_m = 0.0;

  // The floor the analysis measures: `outer` minus the obstacles.
  PolygonWithHoles Floor() const { return {outer, obstacles}; }
};

// real: must show up within the discovery timeout; sim: always simulated;
// auto: real if an agent claims the id in time, else simulated.
enum class SlotMode { kReal, kSim, kAuto };
inline constexpr auto kSlotModeNames = MakeEnumNames<SlotMode>("real", "sim", "auto");

struct RobotSlot {
  std::string id;             // robot id, [A-Za-z0-9_-]+
  SlotMode mode = SlotMode::kAuto;
  std::string mocap_subject;  // defaults to the id
  bool has_start_pose = false;  // false: start_pose_W was placed by the loader (seeded, clear of walls and robots)
  wire::Pose2D start_pose_W;    // start pose in the mocap (arena) frame W; used when the slot is simulated
};

struct ViconSettings {
  std::string host = "127.0.0.1";  // Vicon Tracker host (UDP object stream)
  int port = 51001;                // UDP port of the object stream
  std::string command;             // optional command line that starts the bridge; empty = started elsewhere
};

enum class MocapKind { kSim, kVicon };

struct MocapSource {
  MocapKind kind = MocapKind::kSim;
  double rate_hz = 100.0;          // truth rate (sim: must divide 100 Hz) / expected frame rate (vicon)
  // Simulated truth imperfections (sim::MocapSpec).
  double noise_xy_m = 0.0;         // position noise sd
  double noise_yaw_rad = 0.0;      // heading noise sd
  double dropout_prob = 0.0;       // probability a frame of a subject is not sent
  double occlusion_rate_hz = 0.0;  // occlusion episodes per second per subject
  double occlusion_mean_s = 0.5;   // mean occlusion episode length
  ViconSettings vicon;
};

// The trial ends at whichever comes first (or at Ctrl-C).
struct StopCondition {
  double duration_s = 0.0;  // 0 = no time limit
  double coverage = 0.0;    // stop when coverage >= this; 0 = no coverage stop
};

// Simulated-world settings; the simulator's own SimSpec is built from these
// by BuildSimSpec (sim_spec_builder.h).
struct SimSettings {
  double time_factor = 1.0;      // sim.time_factor: trial time per real time; 0 = as fast as possible
  uint64_t seed = 1;             // world and trial seed
  std::string error_model = "default";  // "none" | "default" (thesis-like errors)
  double lux = 310.0;            // arena illuminance (camera misclassification; thesis IR gain), thesis 310 / 147
  std::string ir_profile = "webots";  // "webots" | "thesis" (sim_agents IrSpec::Profile)
  double camera_latency_s = 0.10;     // camera request to answer
  double telemetry_rate_hz = 20.0;  // sim robots' telemetry rate
  // sim.robot_errors_seed: 0 = each trial draws new robot errors from `seed`;
  // else every robot keeps its errors across trials (sim_agents OdometryErrorSpec).
  uint64_t robot_errors_seed = 0;
  // sim.remote_bodies: how the world treats `robot_agent --body sim` bodies
  // (sim_agents/README.md): "lockstep" (each tick waits for the body's
  // command; same host or fast LAN) or "realtime" (the world runs at time factor 1
  // and uses each body's newest command; remote hosts, lossy links).
  std::string remote_bodies = "lockstep";
};

// How the trial's log is analysed (docs/design.md section 9, "Analysis definitions").
struct AnalysisSettings {
  // Band along every wall left out of the coverable area: coverage, T95 and
  // stop.coverage are on the arena minus this band (the IR stand-off keeps
  // bodies about 3 cm off the walls). analysis.wall_clearance_mm, [0, 200] mm,
  // less than half the arena's smaller side.
  double wall_clearance_m = 0.03;
};

// What the trial does when a robot is lost mid-trial (liveliness lost, or 2 s
// without telemetry while running): kReplace hands its slot to a sim stand-in
// with the same id that goes on from where the robot was; kContinue goes on
// without it; kAbort ends the trial (stop reason "agent_lost").
enum class LostRobotPolicy { kReplace, kContinue, kAbort };
inline constexpr auto kLostRobotPolicyNames = MakeEnumNames<LostRobotPolicy>("replace", "continue", "abort");

struct DdsSettings {
  std::string vendor = "fastdds";  // "fastdds" | "cyclonedds"
  int domain = 0;                  // 0..232
  std::string config_file;         // optional vendor XML
  // DDS Security: the lab's KEYS_DIR (`swarm-gs keys init`), relative paths
  // from the spec's folder; empty = unsecured. The ground station joins as
  // KEYS_DIR/ground-station and starts sim_agents as KEYS_DIR/sim, issuing
  // either identity when it is missing (orchestrator/trial_runner.h).
  std::string security_dir;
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
  LostRobotPolicy on_robot_lost = LostRobotPolicy::kReplace;
  double coverage_cell_m = 0.01; // analysis grid cell
  AnalysisSettings analysis;
  // calibration: FILE (robot_agent/agent/calibration_file.h), relative to the
  // spec's folder; its entries go to every agent in TrialCommand.calibrations.
  std::string calibration_path;
  std::vector<wire::RobotCalibration> calibrations;
};

}  // namespace swarm::spec
