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
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "idl/wire_types.h"
#include "robot_agent/controller/collision_memory.h"
#include "robot_agent/controller/controller_snapshot.h"
#include "robot_agent/controller/ir_debouncer.h"
#include "robot_agent/controller/odometry.h"
#include "robot_agent/controller/rng.h"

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
  std::vector<Event> events;       // in the order they happened this tick
  wire::Pose2D pose_odom;          // dead-reckoned pose after this tick
  wire::FsmState state = wire::FsmState::kChooseAngle;  // state the command belongs to
};

// Tick length: the thesis's 10 ms control loop.
inline constexpr int64_t kTickNs = 10'000'000;
inline constexpr double kTickS = 0.01;

// The thesis FSM (Figures 3-1, 3-4, 3-7). The instantaneous states
// (choose angle, choose step) are passed through within a Step, so every
// tick's command moves, turns or waits:
//   kTurning       1.b  random turn, turn_rate per tick (dead band: no turn)
//   kMoving        2.b  random step at speed_m_s, IR on, banned area checked
//   kDebounce      3.a  still moving while a detection is being confirmed
//   kFaceObstacle  3.b  turning to face it (Table 3-1)
//   kCameraWait    3.b  stopped; camera requested, answer awaited up to
//                       camera_timeout_ticks, then no answer = boundary
//   kRepelTurn     3.b/5.a  turning to the repel angle (or Braitenberg)
//   kRepelMove     3.c/5.b  moving the repel distance (the impact range), IR
//                       and banned area on
// Wheel commands: forward = speed_m_s on both wheels; a turn in place =
// -/+ turn_rate_rad_s * axle_m / 2 (left / right wheel for a left turn), so
// the yaw rate is exactly turn_rate_rad_s.
class Controller {
 public:
  // Throws std::invalid_argument if params are invalid (see Validate) or the
  // calibration's scales are not in (0, 10) or its curvature not finite.
  // `calibration` is this robot's odometry correction (neutral: nominal).
  Controller(const Params& params, uint64_t seed, const wire::OdometryCalibration& calibration = {});

  // One 10 ms tick: `frame` is what the body sensed since the previous
  // command; the output command is to be applied for the next tick. In time
  // odometry the returned pose already includes that command's motion (the
  // thesis's "as commanded"); in encoder odometry it is the pose measured by
  // this frame's step counters. Throws std::runtime_error if encoder
  // odometry is selected and the frame carries no step counters.
  StepOutput Step(const SensorFrame& frame);

  const Params& params() const { return params_; }
  const std::vector<MemoryPoint>& memory() const { return memory_.points(); }
  const CollisionMemory& collision_memory() const { return memory_; }
  uint64_t tick() const { return tick_; }                           // Steps done
  double odom_distance_m() const { return odometry_.distance_m(); }  // path length integrated by the odometry
  wire::Pose2D pose_odom() const { return odometry_.pose(); }
  wire::FsmState state() const { return state_; }

  // Everything Step() carries to the next tick (controller_snapshot.h).
  ControllerSnapshot Snapshot() const;
  // Takes over a snapshot: from here on this controller steps as the one
  // the snapshot came from (same params and calibration assumed). Memory
  // points keep their order, kinds, escape flags and countdowns. Throws
  // std::invalid_argument for a snapshot that cannot be one (a bad random
  // state, a point of unknown kind, an unknown FSM state).
  void Restore(const ControllerSnapshot& snapshot);

 private:
  struct Tick;  // the per-tick scratch of Step()
  // Decide chains the FSM's phases until one returns the tick's command; a
  // phase returns nullopt when it moved to a state that decides in the same tick.
  WheelCommand Decide(const SensorFrame& frame, Tick& tick);
  std::optional<WheelCommand> DecideIn(wire::FsmState state, const SensorFrame& frame, Tick& tick);
  std::optional<WheelCommand> TurnThen(wire::FsmState next);
  WheelCommand MoveOn(wire::FsmState state);
  std::optional<WheelCommand> MovePhase(const SensorFrame& frame, Tick& tick);
  bool RepelBanned(Tick& tick);
  std::optional<WheelCommand> FaceObstaclePhase();
  std::optional<WheelCommand> CameraWaitPhase(const SensorFrame& frame, Tick& tick);
  std::optional<WheelCommand> RepelTurnPhase(const SensorFrame& frame);
  std::optional<WheelCommand> BraitenbergPhase(const SensorFrame& frame);
  void StartTurn(double angle_rad, wire::FsmState turn_state);
  void StartRepelTurn(double angle_rad, double move_m);
  void StartMove(double distance_m, bool repel);
  void ClassifyAndRepel(wire::CameraClass camera, Tick& tick);
  std::optional<double> DeadEndEscapeTurnRad(double px, double py, double yaw_rad);
  double RepelDistanceM() const;
  WheelCommand Forward() const;
  WheelCommand TurnCommand() const;

  Params params_;
  Rng rng_;
  Odometry odometry_;
  CollisionMemory memory_;
  IrDebouncer debouncer_;
  uint64_t tick_ = 0;
  wire::FsmState state_ = wire::FsmState::kChooseAngle;
  int64_t ticks_left_ = 0;      // of the current turn or move
  int turn_direction_ = 0;      // +1 left (CCW), -1 right
  bool move_is_repel_ = false;  // the current move is a repel move (3.c / 5.b)
  double repel_move_m_ = 0.0;   // the move after the current repel turn
  int sensor_ = -1;             // confirmed sensor of the obstacle being handled
  int64_t camera_wait_ticks_ = 0;
  bool braitenberg_active_ = false;  // the repel turn is driven by the IR (kBraitenberg)
  int64_t braitenberg_ticks_ = 0;
  double braitenberg_turned_rad_ = 0.0;
  std::deque<RecentRepel> recent_repels_;  // dead-end escape (kRetreat), oldest first
};

// Per-robot seed from the trial seed and the robot id (stable across runs,
// platforms and vendors), so every agent derives the same one.
uint64_t RobotSeed(uint64_t trial_seed, const std::string& robot_id);

}  // namespace swarm::controller
