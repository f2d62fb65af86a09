// The territorial-coverage controller of the thesis (chapter 3, appendix 8.1)
// as a pure library: no I/O, no clock, no DDS, no globals.
//
// One Step() per 10 ms control tick: it takes the tick's sensor frame and
// returns the wheel command, the events of that tick and the dead-reckoned
// pose. Everything is in the robot's own odometry frame ("odom": origin and
// zero heading where the robot stood when the controller was created / reset).
// Deterministic: the same params, seed and sensor frames give the same outputs.
//
// robot_agent (real robots) and sim_agents (simulated ones) both drive this
// same class; neither holds a copy of any controller rule.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "idl/wire_types.h"

namespace swarm::controller {

// All parameters; defaults are the thesis's values. Same struct as on the wire
// (TrialCommand.params), so a trial's parameters reach the controller unchanged.
using Params = wire::ControllerParams;

// Throws std::invalid_argument naming the first invalid field and its value,
// e.g. "ControllerParams.rho = 1.2: must be in (0, 1)".
void Validate(const Params& params);

// What the robot senses in one tick.
struct SensorFrame {
  std::array<uint16_t, 8> ir{};  // raw proximity, index = e-puck IR number
  // Answer to an earlier camera request; kNone while no answer has arrived.
  wire::CameraClass camera = wire::CameraClass::kNone;
  // Cumulative wheel step counters, when the body reports them (encoder odometry).
  std::optional<std::array<int32_t, 2>> steps;  // {left, right}
};

// What the controller wants the body to do this tick.
struct WheelCommand {
  double left_m_s = 0.0;   // wheel surface speed, m/s, + = forward
  double right_m_s = 0.0;
  bool camera_request = false;  // ask the camera for one classification
};

// One controller event (the agent adds robot id, trial id, seq and time).
struct Event {
  wire::EventKind kind = wire::EventKind::kObstacleConfirmed;
  wire::Pose2D pose_odom;          // robot pose at the event
  double point_x_m = 0.0;          // collision point, odom frame (point events)
  double point_y_m = 0.0;
  wire::ObstacleKind obstacle_kind = wire::ObstacleKind::kUnknown;
  wire::CameraClass camera_class = wire::CameraClass::kNone;
  int16_t sensor = -1;
  double angle_rad = 0.0;          // repel turn, counter-clockwise positive
  uint32_t memory_size = 0;
  bool operator==(const Event&) const = default;
};

struct StepOutput {
  WheelCommand command;
  std::vector<Event> events;
  wire::Pose2D pose_odom;          // dead-reckoned pose after this tick
  wire::FsmState state = wire::FsmState::kChooseAngle;
};

// A remembered collision point (thesis §3.3).
struct MemoryPoint {
  double x_m = 0.0;  // odom frame
  double y_m = 0.0;
  wire::ObstacleKind kind = wire::ObstacleKind::kUnknown;
  bool escaped = false;          // robot has left the impact range once
  int64_t countdown_ticks = -1;  // ticks left before forgetting; -1 = not counting / never (boundary)
};

class Controller {
 public:
  // Throws std::invalid_argument if params are invalid (see Validate).
  Controller(const Params& params, uint64_t seed);

  StepOutput Step(const SensorFrame& frame);

  const Params& params() const;
  const std::vector<MemoryPoint>& memory() const;
  uint64_t tick() const;
  double odom_distance_m() const;  // path length integrated by the odometry
  wire::Pose2D pose_odom() const;
  wire::FsmState state() const;
  // ... implementation-defined private members
};

// Tick length: the thesis's 10 ms control loop.
inline constexpr int64_t kTickNs = 10'000'000;

// Per-robot seed from the trial seed and the robot id (stable across runs,
// platforms and vendors), so every agent derives the same one.
uint64_t RobotSeed(uint64_t trial_seed, const std::string& robot_id);

}  // namespace swarm::controller
