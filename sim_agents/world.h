// The simulated world: e-puck discs in a polygon arena, stepped by 10 ms
// ticks. Pure (no DDS, no clock, no threads): given the same spec and the
// same wheel commands it produces the same trajectory, bit for bit.
//
// Each tick the caller first reads every robot's sensor frame (Sense), then
// applies one wheel command per robot (Step). Bodies move with their drawn
// drive errors (odometry_error.h); contacts never let two bodies, or a body
// and a wall, overlap: a body pushing an obstacle slips along it or stalls,
// while its motors (and step counters) keep turning.
//
// A body moves at most kMaxStepM per tick (0.5 m/s; the e-puck's top speed
// is 0.13 m/s): longer commanded moves are cut to it.
//
// Robots of BodyKind::kReal are not simulated: their discs follow poses set
// by SetExternalPose (from mocap) and act as moving obstacles.
//
// Frames: poses are in the world (mocap) frame, metres and radians.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "idl/wire_types.h"
#include "robot_agent/controller/controller.h"
#include "sim_agents/arena.h"
#include "sim_agents/broad_phase.h"
#include "sim_agents/ir_model.h"
#include "sim_agents/odometry_error.h"
#include "sim_agents/rng.h"
#include "sim_agents/sim_spec.h"

namespace swarm::sim {

// The controller's 10 ms tick is the world's tick.
using controller::kTickNs;
using controller::kTickS;

// What the camera saw when asked (ground truth of a classification).
struct CameraShot {
  wire::CameraClass truth = wire::CameraClass::kNone;
  wire::CameraClass answer = wire::CameraClass::kNone;
  double distance_m = 0.0;
  uint64_t request_tick = 0;
};

inline constexpr double kMaxStepM = 0.005;

class World {
 public:
  // Validates the spec (throws std::invalid_argument naming the field).
  explicit World(const SimSpec& spec);

  size_t size() const { return robots_.size(); }
  const SimSpec& spec() const { return spec_; }
  const Arena& arena() const { return arena_; }
  const RobotSpec& robot(size_t i) const { return spec_.robots[i]; }
  bool simulated(size_t i) const { return active_sim_[i] != 0; }
  uint64_t tick() const { return tick_; }
  int64_t t_ns() const { return static_cast<int64_t>(tick_) * kTickNs; }

  // True pose, world frame.
  wire::Pose2D pose(size_t i) const { return {pos_[i].x, pos_[i].y, yaw_[i]}; }
  const DriveErrors& errors(size_t i) const { return robots_[i].errors; }
  // Distance the body really travelled (ground, after contacts), metres.
  double true_distance_m(size_t i) const { return robots_[i].true_distance_m; }
  // Ticks in which a contact blocked part of the commanded motion.
  uint64_t blocked_ticks(size_t i) const { return robots_[i].blocked_ticks; }
  // The last camera shot of robot i (for tests and misrecognition truth).
  const CameraShot& last_camera(size_t i) const { return robots_[i].last_shot; }

  // Sensor frame of simulated robot i at the current tick: 8 IR readings,
  // the camera answer that falls due this tick (else kNone) and the wheel
  // step counters.
  void Sense(size_t i, controller::SensorFrame& frame);
  // IR readings that the simulated bodies cause on real robot i's sensors
  // (walls are real for it, so they are not included).
  std::array<uint16_t, 8> VirtualIr(size_t i);

  // Applies one command per robot (entries of kReal robots are ignored) for
  // one tick, resolves contacts and advances the clock by 10 ms.
  void Step(const std::vector<controller::WheelCommand>& commands);

  // Moves real robot i's disc (from mocap). No effect on simulated robots.
  void SetExternalPose(size_t i, const wire::Pose2D& pose_W);

  // Whether robot i has a disc (simulated, or a real one seen in mocap).
  bool present(size_t i) const { return active_[i] != 0; }
  // Whether robot i still passes through the body RobotSpec.passes_through
  // names (false once the two have come apart).
  bool passing_through(size_t i) const { return ghost_[i] >= 0; }

  // Heap bytes held per robot by the world (state, streams, broad phase).
  size_t bytes_per_robot() const;

 private:
  struct Robot {
    Robot(const DriveErrors& e, const SimSpec& spec)
        : errors(e), drive(e, spec.odometry_error), inv_track_m(1.0 / (spec.axle_m * e.wheelbase_ratio)) {}
    DriveErrors errors;
    DriveModel drive;
    double inv_track_m;  // 1 / true wheel separation
    Rng motion_rng;
    Rng sensor_rng;
    Rng camera_rng;
    Rng spike_rng;  // thesis IR spikes, drawn every tick
    double steps_left = 0.0;  // cumulative motor steps
    double steps_right = 0.0;
    double true_distance_m = 0.0;
    uint64_t blocked_ticks = 0;
    bool camera_pending = false;
    uint64_t camera_due_tick = 0;
    CameraShot pending_shot;
    CameraShot last_shot;
  };

  void EnsureGrid();
  // i and j pass through each other (RobotSpec.passes_through, until apart).
  bool Ghosts(size_t i, size_t j) const {
    return ghost_[i] == static_cast<int64_t>(j) || ghost_[j] == static_cast<int64_t>(i);
  }
  // Ends the pass-through of bodies that have come apart.
  void SeparateGhosts();
  // Free distances from a robot's body to the nearest wall and to the
  // nearest other disc, metres (see wall_gap_m_).
  struct Gaps {
    double wall_m;
    double disc_m;
  };
  // What an IR scan (CastIr) looks at.
  struct IrTargets {
    bool walls = true;        // the arena's walls and obstacles
    bool discs = true;        // other robots' bodies
    bool real_discs = true;   // with discs: real robots' too (false: only simulated ones)
  };
  // What may be within IR reach of one robot: indices into the arena's walls
  // and into the robots, at most kMax of each (more: the gaps are not exact).
  struct IrCandidates {
    static constexpr int kMax = 32;
    uint32_t walls[kMax];
    uint32_t discs[kMax];
    int nw = 0;
    int nd = 0;
  };
  // IR of robot i against `targets`. Returns the gaps found on the way,
  // exact up to gap_horizon_m_ for the kinds scanned.
  Gaps CastIr(size_t i, const IrTargets& targets, std::array<uint16_t, 8>& ir);
  // Fills `out` with robot i's candidates; returns the gaps.
  Gaps FindIrCandidates(size_t i, const IrTargets& targets, IrCandidates& out);
  // The `ideal`/`epuck` profiles: the 8 rays against the candidates.
  void CastRays(size_t i, const IrCandidates& c, std::array<uint16_t, 8>& ir);
  // The `thesis` profile's cones for the candidates.
  void CastThesisCones(size_t i, const IrCandidates& c, std::array<uint16_t, 8>& ir);
  CameraShot TakeShot(size_t i);
  // Moves robot i to `target` if that overlaps nothing (or reduces an
  // existing overlap); returns whether it moved.
  bool TryMove(size_t i, Vec2 target);
  // Moves robot i by `delta` (cut to kMaxStepM), sliding along or stopping
  // at what it touches. Returns the distance moved, metres. (Step moves a
  // robot whose gap makes contact impossible without calling this.)
  double MoveWithContacts(size_t i, Vec2 delta);

  SimSpec spec_;
  Arena arena_;
  IrModel ir_;
  std::optional<ThesisIrModel> thesis_ir_;  // the `thesis` profile, else empty
  std::vector<Vec2> cone_dir_body_;         // thesis: 8 x cone_rays unit ray directions, body frame
  UniformGrid grid_;
  bool grid_dirty_ = true;
  double radius_m_;
  double ir_reach_m_;     // from the centre: ring radius + IR range
  double steps_per_m_;    // motor steps per nominal metre of wheel surface
  int64_t camera_latency_ticks_;
  uint64_t tick_ = 0;
  std::vector<Vec2> pos_;
  std::vector<double> yaw_;
  // cos / sin of yaw_, carried along by small rotations each tick (a sin/cos
  // call per robot per tick was the world's largest cost).
  std::vector<double> cos_;
  std::vector<double> sin_;
  std::vector<uint8_t> active_;      // has a disc (all robots; real ones once seen)
  std::vector<uint8_t> active_sim_;  // simulated body
  std::vector<uint8_t> virtual_;     // simulated here or elsewhere (RobotSpec::virtual_body): real robots get its IR
  std::vector<int64_t> ghost_;       // index of the body robot i passes through, -1 none
  bool any_ghost_ = false;
  std::vector<Robot> robots_;
  std::array<Vec2, 8> ir_dir_body_;  // unit ray directions in the body frame
  // Step's scratch: each robot's move this tick and |move| (no square root).
  std::vector<Vec2> move_;
  std::vector<double> move_len_;
  // Gaps: lower bounds on the free distance between robot i's body and the
  // nearest wall, and the nearest other disc, metres. A scan (CastIr from
  // Sense) sets them exactly, up to gap_horizon_m_; every Step lowers both by
  // the robot's own move, and the disc gaps also by the largest move of any
  // robot (so they stay lower bounds without rescanning); moved real discs
  // lower every disc gap.
  //  - While a gap is > ir_gap_m_ no wall (disc) is within IR range: Sense
  //    skips that scan, and the ray casts if both are (the readings would be
  //    0, with no noise drawn): most ticks of a robot in the open.
  //  - A move shorter than both gaps, less what the others moved earlier in
  //    the tick for the disc gap, needs no contact check.
  std::vector<double> wall_gap_m_;
  std::vector<double> disc_gap_m_;
  double ir_gap_m_;        // largest gap at which an IR ray can hit anything
  double gap_horizon_m_;   // what the broad-phase neighbourhood sees
  double external_move_m_ = 0.0;  // largest real-disc move since the last re-binning
};

}  // namespace swarm::sim
