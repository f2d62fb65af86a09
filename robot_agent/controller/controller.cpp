#include "robot_agent/controller/controller.h"

#include <cmath>
#include <stdexcept>

#include "common/angles.h"
#include "common/hash.h"
#include "robot_agent/controller/random_walk.h"
#include "robot_agent/controller/repel.h"

namespace swarm::controller {
namespace {

using wire::CameraClass;
using wire::EventKind;
using wire::FsmState;
using wire::ObstacleKind;

// Ticks for a duration given in tick units; non-negative, bounded so that no
// parameter combination overflows the counters.
int64_t RoundTicks(double ticks) {
  if (!(ticks > 0.0)) return 0;
  return ticks > 1e12 ? static_cast<int64_t>(1e12) : std::llround(ticks);
}

const Params& Validated(const Params& params) {
  Validate(params);
  return params;
}

// Thesis §3.2 State 3.b: "if the condition is either 'not boundary not robot'
// or 'robot', the obstacle is a robot; if neither of the two conditions has
// been fulfilled, it is the boundary": no answer (kNone after
// camera_timeout_ticks) is the boundary, unless camera_none_robot (then a
// wrong point is forgotten after memory_time_s instead of kept).
ObstacleKind Classify(CameraClass camera, bool none_robot) {
  if (camera == CameraClass::kRobot || camera == CameraClass::kNeither) return ObstacleKind::kRobot;
  if (camera == CameraClass::kNone && none_robot) return ObstacleKind::kRobot;
  return ObstacleKind::kBoundary;
}

// Radius of a boundary point: the text's one range, or the appendix's
// BOUNDARYDISTANCE (boundary_distance_m) + radius.
double BoundaryRangeM(const Params& p) {
  return (p.boundary_distance_m > 0.0 ? p.boundary_distance_m : p.impact_range_m) + p.robot_radius_m;
}

}  // namespace

// Scratch of one Step(): the pose the tick's decisions are made at and the
// events collected so far.
struct Controller::Tick {
  wire::Pose2D pose_odom;
  std::vector<Event>* events;
  const CollisionMemory* memory;  // every event carries its size when added
  // At most one banned-area repel per tick (RepelBanned).
  bool banned_repelled = false;
  Event& Add(EventKind kind) {
    Event& e = events->emplace_back();
    e.kind = kind;
    e.pose_odom = pose_odom;
    e.memory_size = static_cast<uint32_t>(memory->points().size());
    return e;
  }
  // An event about a collision point (odom frame).
  Event& AddPoint(EventKind kind, double x_m, double y_m, ObstacleKind obstacle_kind) {
    Event& e = Add(kind);
    e.point_x_m = x_m;
    e.point_y_m = y_m;
    e.obstacle_kind = obstacle_kind;
    return e;
  }
};

Controller::Controller(const Params& params, uint64_t seed, const wire::OdometryCalibration& calibration)
    : params_(Validated(params)),
      rng_(seed),
      odometry_(params.axle_m, params.wheel_radius_m, params.steps_per_rev, ValidatedCalibration(calibration)),
      memory_(params.impact_range_m + params.robot_radius_m, BoundaryRangeM(params),
              RoundTicks(params.memory_time_s / kTickS)),
      debouncer_(params.ir_threshold, params.debounce_ticks, params.debounce_mode) {}

StepOutput Controller::Step(const SensorFrame& frame) {
  ++tick_;
  StepOutput out;
  if (params_.odometry == wire::OdometryMode::kEncoder) {
    if (!frame.steps) {
      throw std::runtime_error("controller: encoder odometry selected but the sensor frame has no wheel step counters");
    }
    odometry_.IntegrateSteps(*frame.steps);
  }
  Tick tick{odometry_.pose(), &out.events, &memory_};

  // State 4 (appendix updatememory): escape flags, countdowns, forgetting.
  for (const MemoryChange& change : memory_.Update(tick.pose_odom.x_m, tick.pose_odom.y_m)) {
    tick.AddPoint(change.kind == MemoryChange::Kind::kEscaped ? EventKind::kPointEscaped : EventKind::kPointForgotten,
                  change.point.x_m, change.point.y_m, change.point.kind);
  }

  out.command = Decide(frame, tick);
  out.state = state_;
  if (params_.odometry == wire::OdometryMode::kTime) {
    odometry_.IntegrateCommand(out.command.left_m_s, out.command.right_m_s, kTickS);
  }
  out.pose_odom = odometry_.pose();
  return out;
}

WheelCommand Controller::Forward() const { return {params_.speed_m_s, params_.speed_m_s, false}; }

WheelCommand Controller::TurnCommand() const {
  const double wheel_m_s = params_.turn_rate_rad_s * params_.axle_m / 2.0;
  return {-turn_direction_ * wheel_m_s, turn_direction_ * wheel_m_s, false};
}

void Controller::StartTurn(double angle_rad, FsmState turn_state) {
  state_ = turn_state;
  turn_direction_ = angle_rad >= 0.0 ? 1 : -1;
  ticks_left_ = RoundTicks(std::abs(angle_rad) / (params_.turn_rate_rad_s * kTickS));
}

void Controller::StartRepelTurn(double angle_rad, double move_m) {
  StartTurn(angle_rad, FsmState::kRepelTurn);
  repel_move_m_ = move_m;
}

// Text 3.c / 5.b: the impact range; appendix state 4: BOUNDARYDISTANCE.
double Controller::RepelDistanceM() const {
  return params_.repel_distance_m > 0.0 ? params_.repel_distance_m : params_.impact_range_m;
}

void Controller::StartMove(double distance_m, bool repel) {
  state_ = repel ? FsmState::kRepelMove : FsmState::kMoving;
  move_is_repel_ = repel;
  ticks_left_ = std::max<int64_t>(1, RoundTicks(distance_m / (params_.speed_m_s * kTickS)));
  debouncer_.Reset();
}

// The FSM's instantaneous states (choose angle, choose step, a finished
// move) chain within the tick: each phase below either returns the tick's
// command or moves to another state and returns nullopt, and a handful of
// passes always suffices.
WheelCommand Controller::Decide(const SensorFrame& frame, Tick& tick) {
  for (int pass = 0; pass < 8; ++pass) {
    if (const std::optional<WheelCommand> command = DecideIn(state_, frame, tick)) return *command;
  }
  return {};  // unreachable with a consistent FSM; stopping is the safe answer
}

std::optional<WheelCommand> Controller::DecideIn(FsmState state, const SensorFrame& frame, Tick& tick) {
  switch (state) {
    case FsmState::kChooseAngle:  // 1.a
      StartTurn(SampleWrappedCauchyRad(params_.rho, params_.dead_band_rad, rng_), FsmState::kTurning);
      return std::nullopt;
    case FsmState::kTurning:  // 1.b
      return TurnThen(FsmState::kChooseStep);
    case FsmState::kChooseStep:  // 2.a
      StartMove(SampleStepLengthM(params_.step_lambda_m, params_.step_min_m, params_.step_max_m, rng_),
                /*repel=*/false);
      return std::nullopt;
    case FsmState::kMoving:  // 2.b, and 3.c / 5.b
    case FsmState::kRepelMove:
    case FsmState::kDebounce:
      return MovePhase(frame, tick);
    case FsmState::kFaceObstacle:  // 3.b, Table 3-1
      return FaceObstaclePhase();
    case FsmState::kCameraWait:
      return CameraWaitPhase(frame, tick);
    case FsmState::kRepelTurn:  // 3.b / 5.a
      return RepelTurnPhase(frame);
    case FsmState::kStopped:
      return WheelCommand{};
  }
  return WheelCommand{};  // an FSM state outside the enum: stop
}

// A timed turn in place: one tick of it, or, once done, the next state.
std::optional<WheelCommand> Controller::TurnThen(FsmState next) {
  if (ticks_left_ > 0) {
    --ticks_left_;
    return TurnCommand();
  }
  state_ = next;
  return std::nullopt;
}

// One tick of driving forward in the current move (random step or repel move).
WheelCommand Controller::MoveOn(FsmState state) {
  state_ = state;
  --ticks_left_;
  return Forward();
}

// kMoving / kRepelMove / kDebounce: 2.b and 3.c / 5.b.
std::optional<WheelCommand> Controller::MovePhase(const SensorFrame& frame, Tick& tick) {
  const FsmState moving = move_is_repel_ ? FsmState::kRepelMove : FsmState::kMoving;
  if (ticks_left_ == 0) {  // moved the whole distance
    debouncer_.Reset();
    state_ = FsmState::kChooseAngle;
    return std::nullopt;
  }
  // 3.a: IR only while moving forward; obstacles come first.
  const std::optional<int> sensor = debouncer_.Update(frame.ir);
  if (sensor && !RepelsObstacleAt(params_, *sensor)) {
    // Heading-concerning, obstacle at >= 90 deg: not in the way, no repel.
    return MoveOn(moving);
  }
  if (sensor) {
    sensor_ = *sensor;
    Event& e = tick.Add(EventKind::kObstacleConfirmed);
    e.sensor = static_cast<int16_t>(sensor_);
    StartTurn(FaceTurnRad(sensor_), FsmState::kFaceObstacle);
    return std::nullopt;
  }
  if (debouncer_.confirming()) return MoveOn(FsmState::kDebounce);
  // 5.a: nothing sensed; an escaped remembered point ahead is repelled.
  if (RepelBanned(tick)) return std::nullopt;
  return MoveOn(moving);
}

// 5.a: starts the repel turn away from an escaped remembered point ahead, at
// most once a tick (a repel turn that rounds to zero ticks, a point at almost
// 90 deg, must not re-trigger within the same tick). Returns whether it did.
bool Controller::RepelBanned(Tick& tick) {
  if (tick.banned_repelled) return false;
  const BannedBearing bearing =
      params_.banned_turn == wire::BannedTurn::kAppendix ? BannedBearing::kAppendix : BannedBearing::kRelative;
  const std::optional<BannedHit> hit = memory_.FindBanned(tick.pose_odom, params_.banned_repel_boundary, bearing);
  if (!hit) return false;
  tick.banned_repelled = true;
  const MemoryPoint& p = memory_.points()[hit->index];
  const double angle = BannedRepelTurnRad(params_.banned_turn, hit->bearing_rad);
  Event& e = tick.AddPoint(EventKind::kRepelBanned, p.x_m, p.y_m, p.kind);
  e.angle_rad = angle;
  braitenberg_active_ = false;
  StartRepelTurn(angle, RepelDistanceM());
  return true;
}

// kFaceObstacle (3.b, Table 3-1): turning to face the obstacle, then a
// camera request.
std::optional<WheelCommand> Controller::FaceObstaclePhase() {
  if (ticks_left_ > 0) {
    --ticks_left_;
    return TurnCommand();
  }
  state_ = FsmState::kCameraWait;
  camera_wait_ticks_ = 0;
  return WheelCommand{0.0, 0.0, /*camera_request=*/true};
}

// kCameraWait: stopped until the camera answers or camera_timeout_ticks pass
// (no answer is classified as kNone).
std::optional<WheelCommand> Controller::CameraWaitPhase(const SensorFrame& frame, Tick& tick) {
  if (frame.camera != CameraClass::kNone) {
    ClassifyAndRepel(frame.camera, tick);
    return std::nullopt;
  }
  if (++camera_wait_ticks_ >= params_.camera_timeout_ticks) {
    ClassifyAndRepel(CameraClass::kNone, tick);
    return std::nullopt;
  }
  return WheelCommand{0.0, 0.0, false};
}

// kRepelTurn (3.b / 5.a): the timed repel turn, or the Braitenberg drive;
// then the repel move (3.c / 5.b: leave the impact range).
std::optional<WheelCommand> Controller::RepelTurnPhase(const SensorFrame& frame) {
  if (braitenberg_active_) return BraitenbergPhase(frame);
  if (ticks_left_ > 0) {
    --ticks_left_;
    return TurnCommand();
  }
  StartMove(repel_move_m_, /*repel=*/true);
  return std::nullopt;
}

// Driven by the IR until the front is clear and the robot has turned at least
// 90 deg, or a full half turn's worth of time at most twice.
std::optional<WheelCommand> Controller::BraitenbergPhase(const SensorFrame& frame) {
  const double turn_wheel_m_s = params_.turn_rate_rad_s * params_.axle_m / 2.0;
  const bool clear = !WinningSensor(frame.ir, params_.ir_threshold).has_value();
  const int64_t max_ticks = 2 * RoundTicks(kPi / (params_.turn_rate_rad_s * kTickS));
  if ((clear && std::abs(braitenberg_turned_rad_) >= kPi / 2.0) || std::abs(braitenberg_turned_rad_) >= kPi ||
      braitenberg_ticks_ >= max_ticks) {
    braitenberg_active_ = false;
    StartMove(repel_move_m_, /*repel=*/true);
    return std::nullopt;
  }
  const WheelSpeeds w = BraitenbergWheels(frame.ir, params_.braitenberg_gain, turn_wheel_m_s);
  braitenberg_turned_rad_ += (w.right_m_s - w.left_m_s) / params_.axle_m * kTickS;
  ++braitenberg_ticks_;
  return WheelCommand{w.left_m_s, w.right_m_s, false};
}

void Controller::ClassifyAndRepel(CameraClass camera, Tick& tick) {
  const ObstacleKind kind = Classify(camera, params_.camera_none_robot);
  {
    Event& e = tick.Add(EventKind::kCameraResult);
    e.camera_class = camera;
    e.obstacle_kind = kind;
    e.sensor = static_cast<int16_t>(sensor_);
  }
  // State 4: the collision point, ahead of the robot (it now faces the obstacle).
  // Text: centre + (detect range + radius). Appendix: robots at
  // 2 radius + detect range, boundaries at detect range + impact range.
  double offset_m = params_.detect_range_m + params_.robot_radius_m;
  if (params_.collision_offset == wire::CollisionOffset::kAppendix) {
    offset_m = kind == ObstacleKind::kRobot ? 2.0 * params_.robot_radius_m + params_.detect_range_m
                                            : params_.detect_range_m + params_.impact_range_m;
  }
  const double px = tick.pose_odom.x_m + offset_m * std::cos(tick.pose_odom.yaw_rad);
  const double py = tick.pose_odom.y_m + offset_m * std::sin(tick.pose_odom.yaw_rad);
  const bool stored = memory_.Add(px, py, kind);
  tick.AddPoint(stored ? EventKind::kPointStored : EventKind::kPointDuplicate, px, py, kind).sensor =
      static_cast<int16_t>(sensor_);
  // State 3.b: repel angle (or the Braitenberg drive); a dead end, if the
  // escape rule sees one, instead turns the robot out of it.
  const std::optional<double> escape = DeadEndEscapeTurnRad(px, py, tick.pose_odom.yaw_rad);
  const bool braitenberg = !escape && params_.repel_method == wire::RepelMethod::kBraitenberg;
  const double angle = escape ? *escape : braitenberg ? 0.0 : ObstacleRepelTurnRad(params_, sensor_, rng_);
  {
    Event& e = tick.AddPoint(EventKind::kRepelObstacle, px, py, kind);
    e.sensor = static_cast<int16_t>(sensor_);
    e.angle_rad = angle;
  }
  StartRepelTurn(angle, escape ? params_.escape_step_m : RepelDistanceM());
  braitenberg_active_ = braitenberg;
  braitenberg_ticks_ = 0;
  braitenberg_turned_rad_ = 0.0;
}

// kRetreat: a dead end is escape_repels obstacle repels within
// escape_window_s whose collision points all lie within escape_radius_m of
// the newest one. Each point was placed ahead of the robot facing it, so the
// way out of their corner is the mean of the facing headings, reversed; the
// robot turns to it and steps escape_step_m (IR on, as in every move).
// Returns the turn from the current heading, or nullopt (the usual repel).
std::optional<double> Controller::DeadEndEscapeTurnRad(double px, double py, double yaw_rad) {
  if (params_.dead_end_escape != wire::DeadEndEscape::kRetreat) return std::nullopt;
  const uint64_t window_ticks = static_cast<uint64_t>(RoundTicks(params_.escape_window_s / kTickS));
  recent_repels_.push_back({tick_, px, py, yaw_rad});
  while (recent_repels_.front().tick + window_ticks < tick_) recent_repels_.pop_front();
  double sx = 0.0, sy = 0.0;
  size_t near = 0;
  for (const RecentRepel& r : recent_repels_) {
    if (std::hypot(r.x_m - px, r.y_m - py) > params_.escape_radius_m) continue;
    sx += std::cos(r.yaw_rad);
    sy += std::sin(r.yaw_rad);
    ++near;
  }
  if (near < params_.escape_repels) return std::nullopt;
  recent_repels_.clear();
  if (std::hypot(sx, sy) < 1e-9) return WrapToPi(kPi);  // facings cancel: straight back
  return WrapToPi(std::atan2(-sy, -sx) - yaw_rad);
}

uint64_t RobotSeed(uint64_t trial_seed, const std::string& robot_id) {
  // FNV-1a over the id's bytes, then splitmix64 of (trial seed xor hash):
  // fixed arithmetic, so every platform and vendor derives the same seed.
  uint64_t state = trial_seed ^ Fnv1a64(robot_id);
  return SplitMix64(state);
}

}  // namespace swarm::controller
