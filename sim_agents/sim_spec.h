// SimSpec: everything the simulated world needs for one trial, as plain data.
//
// Built from a trial spec's `arena:` / `robots:` / `sim:` sections by
// spec::BuildSimSpec (spec/sim_spec_builder.h; the sim_agents executable and
// the ground station), or in code (tests, benchmarks), validated once by
// Validate(), then handed to World / Simulation / RunBatch. Units are
// in the field names; poses are in the world (mocap) frame. Defaults are the
// calibrated e-puck model documented in sim_agents/README.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "idl/wire_types.h"
#include "sim_agents/arena.h"
#include "sim_agents/geometry.h"
#include "sim_agents/ir_model.h"

namespace swarm::sim {

// A per-robot parameter drawn once per trial from N(mean, sd) (sd = 0: fixed).
struct Normal {
  double mean = 0.0;  // in the parameter's unit
  double sd = 0.0;    // standard deviation, same unit
  bool operator==(const Normal&) const = default;
};

// Where a robot's body and brain live.
enum class BodyKind {
  kSim,     // simulated body, controller in the sim process
  kRemote,  // simulated body, controller in a `robot_agent --body sim` process (DDS)
  kReal,    // a real robot: not simulated; its pose comes from mocap (mixed trials)
};

struct RobotSpec {
  std::string id;             // robot id (Telemetry.robot_id etc.)
  std::string mocap_subject;  // subject of its MocapPose; empty = id
  wire::Pose2D start_pose_W;  // start pose in the world (mocap) frame W (ignored for kReal); "start" in messages, as in a spec
  BodyKind body = BodyKind::kSim;
  // A body resumed mid-trial where another robot's body was (a stand-in, or
  // a restarted process's robot): its start may touch walls and other bodies
  // (contacts then only let them separate), so Validate does not check it.
  bool resumed = false;
  // Id of a body this one neither senses nor collides with until the two
  // have come apart once (a stand-in and the dead body it replaces, which
  // start on top of each other); empty: none.
  std::string passes_through;
  // kReal: publish sim/virtual_ir for it. False for bodies that have no
  // hardware IR to add it to (a stand-in seen from another sim process, a
  // dead robot's body).
  bool wants_virtual_ir = true;
  // kReal: a simulated body of another process, seen through its mocap (a
  // stand-in): the real robots sense it through sim/virtual_ir like the
  // bodies simulated here.
  bool virtual_body = false;
};

// Odometry / drive error model (sim_agents/README.md, "Odometry error model").
// The robot's controller integrates its nominal model; the body moves by
// these. Self-scale error emerges from them.
struct OdometryErrorSpec {
  // Achieved / commanded common-mode wheel speed (the motor speed calibration:
  // the thesis's "600 = 10 cm/s" gives 7.7 cm/s on a 41 mm wheel). Seen by
  // the step counters.
  Normal distance_scale{0.80, 0.05};
  // Achieved / commanded differential wheel speed (turn calibration). Mean 1:
  // a systematic over- or under-turn of even 8 % rotates the believed path
  // so fast that Table 4-3's extents would double (README, "Calibration").
  // Seen by the step counters.
  Normal turn_scale{1.0, 0.02};
  // True right / left wheel diameter (mean diameter nominal). Not seen by
  // the step counters.
  Normal wheel_diameter_ratio{1.0, 0.003};
  // True / nominal wheel separation. Not seen by the step counters.
  Normal wheelbase_ratio{1.0, 0.01};
  // Fractional speed lost per minute of trial (battery fade), linear, >= 0.
  Normal battery_fade_per_min{0.004, 0.002};
  // Wheel travel noise: variance per tick = slip_variance_m * |travel|, so
  // the error's standard deviation grows with the square root of distance.
  double slip_variance_m = 5e-6;
  // Mean control-loop period / 10 ms (the wheels turn for the real period,
  // the time-based odometry counts 10 ms).
  Normal loop_period_ratio{1.0, 0.01};
  // Per-tick relative jitter of the loop period (standard deviation).
  double loop_jitter_sd = 0.05;
  // Seed of the robots' systematic errors. 0: drawn from the trial seed (a
  // new fleet every trial). Else from this seed and the robot id alone, so a
  // robot keeps its errors across trials like a physical one (what
  // calibrating a robot needs); the noise terms still follow the trial seed.
  uint64_t robot_errors_seed = 0;

  // No drive errors: the wheels do what they are told, the loop keeps its
  // period (sim.errors: none).
  static OdometryErrorSpec None() {
    OdometryErrorSpec e;
    e.distance_scale = {1.0, 0.0};
    e.turn_scale = {1.0, 0.0};
    e.wheel_diameter_ratio = {1.0, 0.0};
    e.wheelbase_ratio = {1.0, 0.0};
    e.battery_fade_per_min = {0.0, 0.0};
    e.slip_variance_m = 0.0;
    e.loop_period_ratio = {1.0, 0.0};
    e.loop_jitter_sd = 0.0;
    return e;
  }
};

struct IrSpec {
  // kWebots: one ray per sensor, docs/epuck.md's table (200 at about 3.5 cm).
  // kThesis: the thesis robot's response, beam cones, light dependence and
  // spikes (ThesisIrModel, README "IR profiles").
  enum class Profile { kWebots, kThesis };
  Profile profile = Profile::kWebots;
  double ring_radius_m = 0.035;  // sensors on the body rim
  double noise_scale = 1.0;      // multiplies the profile's relative noise; 0 = noise-free (and no spikes)
  ThesisIrParams thesis;         // kThesis only; its gain follows camera.lux (the arena's illuminance)
};

// Camera classification model (README, "Camera model").
struct CameraSpec {
  double lux = 310.0;             // arena illuminance
  double latency_s = 0.10;        // request to answer
  double range_m = 0.15;          // what is farther is "neither"
  double fov_rad = 0.84;          // PO3030K field of view
  // Misrecognition probability p(L) = 1 / (1 + (L / p50_lux)^exponent),
  // fitted to thesis Table 4-2 (pooled 29.3 % at 310 lux, 46.2 % at 147 lux).
  double p50_lux = 125.8;
  double exponent = 0.974;
  // Below this distance the target fills the image and gets darker:
  // effective lux = lux * distance / close_range_m.
  double close_range_m = 0.02;
};

struct MocapSpec {
  double rate_hz = 100.0;          // must divide the 100 Hz tick rate
  double noise_xy_m = 0.0;         // position noise sd
  double noise_yaw_rad = 0.0;      // heading noise sd
  double dropout_prob = 0.0;       // probability a frame of a subject is not sent
  double occlusion_rate_hz = 0.0;  // rate at which occlusion episodes start, per subject
  double occlusion_mean_s = 0.5;   // mean occlusion episode length (exponential)
};

struct SimSpec {
  ArenaShape arena;  // world (mocap) frame; BuildArena below makes its walls
  std::vector<RobotSpec> robots;
  OdometryErrorSpec odometry_error;
  IrSpec ir;
  CameraSpec camera;
  MocapSpec mocap;
  // Body geometry of the simulated e-puck (the body the world moves and
  // collides); the controller's nominal copies, for its odometry, are in
  // `controller`.
  double robot_radius_m = 0.035;   // m, disc radius: the thesis's 35 mm (a ~70 mm body)
  double wheel_radius_m = 0.0205;  // m, nominal: a 41 mm wheel (odometry_error's ratios vary the true ones)
  double axle_m = 0.053;           // m, nominal wheel separation (an e-puck's is 52-53 mm)
  uint32_t steps_per_rev = 1000;   // stepper steps per wheel revolution (~0.129 mm of travel each)
  // World seed: error draws, sensor noise, mocap noise. In batch mode also
  // the trial seed of the controllers (RobotSeed(seed, id)); in DDS mode the
  // controllers take TrialCommand.seed (the ground station sends the same).
  uint64_t seed = 1;
  wire::ControllerParams controller;  // batch mode; DDS mode takes TrialCommand.params
  // Odometry calibrations of the simulated robots (the spec's calibration:
  // file), applied by each robot's agent core as robot_agent applies its
  // --calibration file; in DDS mode a TrialCommand's own entries win.
  std::vector<wire::RobotCalibration> calibrations;
  double duration_s = 600.0;          // batch mode run length; DDS mode: until STOP (or duration if > 0)
  double telemetry_rate_hz = 20.0;    // as robot_agent's default
  std::string trial_id = "batch";
};

// Throws std::invalid_argument naming the first bad field, e.g.
// "robots[2].start: overlaps robots[0]" or "camera.lux = -3: must be > 0".
// Checks start poses against the arena (inside, clear of walls and of each other).
void Validate(const SimSpec& spec);

// The arena a spec describes. Throws std::invalid_argument naming the field.
Arena BuildArena(const ArenaShape& spec);

// Ticks between two samples of a rate that must divide the 100 Hz tick rate.
// Throws std::invalid_argument naming `field` otherwise.
uint64_t TicksPerSample(double rate_hz, const std::string& field);

}  // namespace swarm::sim
