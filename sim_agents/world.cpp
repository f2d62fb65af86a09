#include "sim_agents/world.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "sim_agents/camera_model.h"

namespace swarm::sim {

namespace {
// Streams of a robot's random numbers (independent, so e.g. IR noise draws
// never shift the drive noise).
enum Stream : uint64_t { kErrorsStream = 1, kMotionStream, kSensorStream, kCameraStream, kSpikeStream };

// Nearest integer, halves away from zero (as llround, without the libm call
// that ran twice per robot per tick). Step counts stay far inside int32.
int32_t RoundSteps(double steps) {
  return steps >= 0.0 ? static_cast<int32_t>(steps + 0.5) : -static_cast<int32_t>(0.5 - steps);
}
}  // namespace

World::World(const SimSpec& spec)
    : spec_((Validate(spec), spec)),
      arena_(BuildArena(spec.arena)),
      ir_(spec.ir.noise_scale),
      thesis_ir_(spec.ir.profile == IrSpec::Profile::kThesis
                     ? std::optional<ThesisIrModel>(std::in_place, spec.ir.thesis, spec.camera.lux, spec.ir.noise_scale)
                     : std::nullopt),
      radius_m_(spec.robot_radius_m),
      ir_reach_m_(spec.ir.ring_radius_m + (thesis_ir_ ? thesis_ir_->max_range_m() : ir_.max_range_m())),
      steps_per_m_(spec.steps_per_rev / (2.0 * kPi * spec.wheel_radius_m)),
      camera_latency_ticks_(std::llround(spec.camera.latency_s / kTickS)) {
  // A robot's 3 x 3 cell neighbourhood must hold everything its IR, camera
  // and contacts can reach (plus a tick of motion of the neighbours).
  const double robot_reach = std::max(ir_reach_m_, radius_m_ + spec.camera.range_m) + radius_m_;
  const double cell = robot_reach + 0.005;
  const double wall_reach = std::max(ir_reach_m_, radius_m_ + spec.camera.range_m) + 0.005;
  grid_ = UniformGrid(arena_.min(), arena_.max(), cell, arena_.walls(), wall_reach);
  // A wall farther than ir_reach_m_ from the centre, or a disc centre farther
  // than ir_reach_m_ + r, is out of every ray's range: both are a gap of
  // ir_reach_m_ - r. A robot's cell lists every wall within wall_reach of it
  // and its 3 x 3 cells hold every disc centre within `cell` of it.
  ir_gap_m_ = ir_reach_m_ - radius_m_;
  gap_horizon_m_ = std::min(wall_reach - radius_m_, cell - 2.0 * radius_m_);

  const size_t n = spec.robots.size();
  pos_.resize(n);
  yaw_.resize(n);
  cos_.resize(n);
  sin_.resize(n);
  active_.assign(n, 0);
  active_sim_.assign(n, 0);
  wall_gap_m_.assign(n, 0.0);
  move_.assign(n, Vec2{});
  move_len_.assign(n, 0.0);
  disc_gap_m_.assign(n, 0.0);
  robots_.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const RobotSpec& rs = spec.robots[i];
    const uint64_t errors_seed =
        spec.odometry_error.robot_errors_seed != 0 ? spec.odometry_error.robot_errors_seed : spec.seed;
    Rng error_rng(StreamSeed(errors_seed, rs.id, kErrorsStream));
    Robot r(DrawDriveErrors(spec.odometry_error, error_rng), spec);
    r.motion_rng = Rng(StreamSeed(spec.seed, rs.id, kMotionStream));
    r.sensor_rng = Rng(StreamSeed(spec.seed, rs.id, kSensorStream));
    r.camera_rng = Rng(StreamSeed(spec.seed, rs.id, kCameraStream));
    r.spike_rng = Rng(StreamSeed(spec.seed, rs.id, kSpikeStream));
    robots_.push_back(r);
    pos_[i] = {rs.start_pose_W.x_m, rs.start_pose_W.y_m};
    yaw_[i] = WrapToPi(rs.start_pose_W.yaw_rad);
    cos_[i] = std::cos(yaw_[i]);
    sin_[i] = std::sin(yaw_[i]);
    if (rs.body != BodyKind::kReal) {
      active_[i] = 1;
      active_sim_[i] = 1;
    }
  }
  virtual_ = active_sim_;
  for (size_t i = 0; i < n; ++i) virtual_[i] |= spec.robots[i].virtual_body ? 1 : 0;
  ghost_.assign(n, -1);
  for (size_t i = 0; i < n; ++i) {
    if (spec.robots[i].passes_through.empty()) continue;
    for (size_t j = 0; j < n; ++j) {
      if (spec.robots[j].id == spec.robots[i].passes_through) ghost_[i] = static_cast<int64_t>(j);
    }
    any_ghost_ = any_ghost_ || ghost_[i] >= 0;
  }
  for (size_t k = 0; k < 8; ++k) ir_dir_body_[k] = {std::cos(kIrBearingRad[k]), std::sin(kIrBearingRad[k])};
  if (thesis_ir_) {
    for (size_t k = 0; k < 8; ++k) {
      for (const double offset : thesis_ir_->ray_offsets_rad()) {
        cone_dir_body_.push_back({std::cos(kIrBearingRad[k] + offset), std::sin(kIrBearingRad[k] + offset)});
      }
    }
  }
}

void World::SeparateGhosts() {
  any_ghost_ = false;
  for (size_t i = 0; i < ghost_.size(); ++i) {
    if (ghost_[i] < 0) continue;
    const size_t j = static_cast<size_t>(ghost_[i]);
    // A real disc not seen yet has no position: nothing to come apart from.
    if (active_[i] && active_[j] && Norm2(pos_[i] - pos_[j]) >= 4.0 * radius_m_ * radius_m_) {
      ghost_[i] = -1;
      disc_gap_m_[i] = 0.0;  // the gaps skipped the other body: rescan both
      disc_gap_m_[j] = 0.0;
      continue;
    }
    any_ghost_ = true;
  }
}

void World::EnsureGrid() {
  if (!grid_dirty_) return;
  grid_.BinRobots(pos_, active_);
  grid_dirty_ = false;
  if (external_move_m_ > 0.0) {  // real discs moved (or appeared): every disc gap shrinks
    for (double& g : disc_gap_m_) g -= external_move_m_;
    external_move_m_ = 0.0;
  }
}

World::Gaps World::CastIr(size_t i, const IrTargets& targets, std::array<uint16_t, 8>& ir) {
  ir.fill(0);
  IrCandidates c;
  const Gaps gaps = FindIrCandidates(i, targets, c);
  if (c.nw == 0 && c.nd == 0) return gaps;  // nothing in range
  if (thesis_ir_) {
    CastThesisCones(i, c, ir);
  } else {
    CastRays(i, c, ir);
  }
  return gaps;
}

World::Gaps World::FindIrCandidates(size_t i, const IrTargets& targets, IrCandidates& out) {
  const Vec2 p = pos_[i];
  const double reach2 = ir_reach_m_ * ir_reach_m_;
  const double horizon_wall = gap_horizon_m_ + radius_m_;
  const double horizon_disc = gap_horizon_m_ + 2.0 * radius_m_;
  double wall_min2 = horizon_wall * horizon_wall;  // nearest wall (squared), capped
  double disc_min2 = horizon_disc * horizon_disc;  // nearest disc centre (squared), capped
  bool walls_capped = false;
  bool discs_capped = false;
  if (targets.walls) {
    const Segment* wall_data = arena_.walls().data();
    const int c = grid_.Cell(p);
    for (const uint32_t* w = grid_.WallsBegin(c); w != grid_.WallsEnd(c); ++w) {
      const double d2 = DistanceToSegment2(wall_data[*w], p);
      wall_min2 = std::min(wall_min2, d2);
      if (d2 > reach2) continue;
      if (out.nw < IrCandidates::kMax) {
        out.walls[out.nw++] = *w;
      } else {
        walls_capped = true;
      }
    }
  }
  const double disc_reach = ir_reach_m_ + radius_m_;
  const double disc_reach2 = disc_reach * disc_reach;
  if (targets.discs) {
    grid_.ForEachRobotNear(p, [&](size_t j) {
      if (j == i || (!targets.real_discs && !virtual_[j]) || (any_ghost_ && Ghosts(i, j))) return true;
      const double d2 = Norm2(pos_[j] - p);
      disc_min2 = std::min(disc_min2, d2);
      if (d2 > disc_reach2) return true;
      if (out.nd < IrCandidates::kMax) {
        out.discs[out.nd++] = static_cast<uint32_t>(j);
      } else {
        discs_capped = true;
      }
      return true;
    });
  }
  // Everything within the horizon was seen, so the gaps are exact up to it.
  return Gaps{walls_capped ? 0.0 : std::sqrt(wall_min2) - radius_m_,
              discs_capped ? 0.0 : std::sqrt(disc_min2) - 2.0 * radius_m_};
}

void World::CastRays(size_t i, const IrCandidates& cand, std::array<uint16_t, 8>& ir) {
  // The 8 rays side by side, candidates outer: the inner loops are
  // branch-free and run as vector code.
  const Vec2 p = pos_[i];
  const double c = cos_[i];
  const double s = sin_[i];
  const double ring = spec_.ir.ring_radius_m;
  double dx[8], dy[8], ox[8], oy[8], best[8];
  for (size_t k = 0; k < 8; ++k) {
    const Vec2 b = ir_dir_body_[k];
    dx[k] = c * b.x - s * b.y;
    dy[k] = s * b.x + c * b.y;
    ox[k] = p.x + ring * dx[k];
    oy[k] = p.y + ring * dy[k];
    best[k] = kNoHit;
  }
  const Segment* wall_data = arena_.walls().data();
  for (int w = 0; w < cand.nw; ++w) {
    const Segment seg = wall_data[cand.walls[w]];
    for (size_t k = 0; k < 8; ++k) best[k] = std::min(best[k], RaySegment({ox[k], oy[k]}, {dx[k], dy[k]}, seg));
  }
  for (int j = 0; j < cand.nd; ++j) {
    const Vec2 q = pos_[cand.discs[j]];
    for (size_t k = 0; k < 8; ++k) {
      best[k] = std::min(best[k], RayCircle({ox[k], oy[k]}, {dx[k], dy[k]}, q, radius_m_));
    }
  }
  // Noisy readings for the rays that hit within range (the others read 0),
  // in ray order: an index list built without branches, then one draw each.
  int hits[8];
  int nh = 0;
  for (int k = 0; k < 8; ++k) {
    hits[nh] = k;
    nh += best[k] < ir_.max_range_m() ? 1 : 0;
  }
  Rng& rng = robots_[i].sensor_rng;
  for (int h = 0; h < nh; ++h) ir[hits[h]] = ir_.SampleInRange(best[hits[h]], rng);
}

void World::CastThesisCones(size_t i, const IrCandidates& cand, std::array<uint16_t, 8>& ir) {
  const Vec2 p = pos_[i];
  const double c = cos_[i];
  const double s = sin_[i];
  const double ring = spec_.ir.ring_radius_m;
  const size_t rays = thesis_ir_->ray_offsets_rad().size();
  const Segment* wall_data = arena_.walls().data();
  Rng& rng = robots_[i].sensor_rng;
  double best[15];
  for (size_t k = 0; k < 8; ++k) {
    const Vec2 b = ir_dir_body_[k];
    const Vec2 origin{p.x + ring * (c * b.x - s * b.y), p.y + ring * (s * b.x + c * b.y)};
    bool any = false;
    for (size_t j = 0; j < rays; ++j) {
      const Vec2 rb = cone_dir_body_[k * rays + j];
      const Vec2 d{c * rb.x - s * rb.y, s * rb.x + c * rb.y};
      double nearest = kNoHit;
      for (int w = 0; w < cand.nw; ++w) nearest = std::min(nearest, RaySegment(origin, d, wall_data[cand.walls[w]]));
      for (int q = 0; q < cand.nd; ++q) {
        nearest = std::min(nearest, RayCircle(origin, d, pos_[cand.discs[q]], radius_m_));
      }
      best[j] = nearest;
      any = any || nearest < thesis_ir_->max_range_m();
    }
    if (any) ir[k] = thesis_ir_->Sample(best, rng);  // a sensor that sees nothing reads 0, no draw
  }
}

void World::Sense(size_t i, controller::SensorFrame& frame) {
  EnsureGrid();
  // Scan only for what may be within IR range; nothing: what CastIr would
  // find, without the scan.
  const bool walls = wall_gap_m_[i] <= ir_gap_m_;
  const bool discs = disc_gap_m_[i] <= ir_gap_m_;
  if (walls || discs) {
    const Gaps g = CastIr(i, {.walls = walls, .discs = discs, .real_discs = true}, frame.ir);
    if (walls) wall_gap_m_[i] = g.wall_m;
    if (discs) disc_gap_m_[i] = g.disc_m;
  } else {
    frame.ir.fill(0);
  }
  Robot& r = robots_[i];
  if (thesis_ir_ && spec_.ir.noise_scale > 0.0) thesis_ir_->AddSpikes(frame.ir, r.spike_rng);
  frame.camera = wire::CameraClass::kNone;
  if (r.camera_pending && tick_ >= r.camera_due_tick) {
    frame.camera = r.pending_shot.answer;
    r.last_shot = r.pending_shot;
    r.camera_pending = false;
  }
  frame.steps = std::array<int32_t, 2>{RoundSteps(r.steps_left), RoundSteps(r.steps_right)};
}

std::array<uint16_t, 8> World::VirtualIr(size_t i) {
  EnsureGrid();
  std::array<uint16_t, 8> ir{};
  if (active_[i]) CastIr(i, {.walls = false, .discs = true, .real_discs = false}, ir);
  return ir;
}

CameraShot World::TakeShot(size_t i) {
  CameraShot shot;
  shot.request_tick = tick_;
  const Vec2 p = pos_[i];
  const Vec2 f{cos_[i], sin_[i]};
  const Vec2 o = p + radius_m_ * f;
  const double half_fov = 0.5 * spec_.camera.fov_rad;
  const double range = spec_.camera.range_m;
  // Nearest wall along the centre and the two edge rays of the view.
  double wall = kNoHit;
  const int c = grid_.Cell(p);
  for (double a : {0.0, -half_fov, half_fov}) {
    const Vec2 d{f.x * std::cos(a) - f.y * std::sin(a), f.x * std::sin(a) + f.y * std::cos(a)};
    for (const uint32_t* w = grid_.WallsBegin(c); w != grid_.WallsEnd(c); ++w) {
      wall = std::min(wall, RaySegment(o, d, arena_.walls()[*w]));
    }
  }
  // Nearest robot disc (any part of it) inside the view.
  double robot = kNoHit;
  grid_.ForEachRobotNear(p, [&](size_t j) {
    if (j == i || (any_ghost_ && Ghosts(i, j))) return true;
    const Vec2 d = pos_[j] - p;
    const double dist = Norm(d);
    const double surface = dist - 2.0 * radius_m_;
    if (surface > range) return true;
    const double bearing = std::atan2(Cross(f, d), Dot(f, d));
    const double half_size = dist > radius_m_ ? std::asin(std::min(1.0, radius_m_ / dist)) : kPi;
    if (std::fabs(bearing) - half_size <= half_fov) robot = std::min(robot, std::max(0.0, surface));
    return true;
  });
  if (robot <= range && robot <= wall) {
    shot.truth = wire::CameraClass::kRobot;
    shot.distance_m = robot;
  } else if (wall <= range) {
    shot.truth = wire::CameraClass::kBoundary;
    shot.distance_m = wall;
  } else {
    shot.truth = wire::CameraClass::kNeither;
    shot.distance_m = range;
  }
  shot.answer = CameraAnswer(spec_.camera, shot.truth, shot.distance_m, robots_[i].camera_rng);
  return shot;
}

bool World::TryMove(size_t i, Vec2 target) {
  const Vec2 p = pos_[i];
  const double r2 = radius_m_ * radius_m_;
  const int c = grid_.Cell(p);
  const Segment* wall_data = arena_.walls().data();
  for (const uint32_t* w = grid_.WallsBegin(c); w != grid_.WallsEnd(c); ++w) {
    const double d2 = DistanceToSegment2(wall_data[*w], target);
    // Blocked if it would overlap, unless it is already overlapping (a real
    // robot's disc moved into it) and this move reduces the overlap.
    if (d2 < r2 && d2 < DistanceToSegment2(wall_data[*w], p)) return false;
  }
  const double contact2 = 4.0 * r2;
  const bool free = grid_.ForEachRobotNear(p, [&](size_t j) {
    if (j == i || (any_ghost_ && Ghosts(i, j))) return true;
    const double d2 = Norm2(target - pos_[j]);
    return !(d2 < contact2 && d2 < Norm2(p - pos_[j]));  // overlaps j: stop
  });
  if (!free) return false;
  pos_[i] = target;
  return true;
}

double World::MoveWithContacts(size_t i, Vec2 delta) {
  if (delta.x == 0.0 && delta.y == 0.0) return 0.0;
  double len2 = Norm2(delta);
  if (len2 > kMaxStepM * kMaxStepM) {
    delta = (kMaxStepM / std::sqrt(len2)) * delta;
    len2 = kMaxStepM * kMaxStepM;
  }
  const Vec2 p = pos_[i];
  Robot& r = robots_[i];
  if (TryMove(i, p + delta)) {
    const double len = Norm(delta);
    r.true_distance_m += len;
    return len;
  }
  ++r.blocked_ticks;
  // Slide: drop the motion component into the nearest obstacle and retry once.
  const double r2 = radius_m_ * radius_m_;
  const Vec2 target = p + delta;
  Vec2 normal{0.0, 0.0};
  double deepest = 0.0;  // overlap depth of the candidate target
  const int c = grid_.Cell(p);
  for (const uint32_t* w = grid_.WallsBegin(c); w != grid_.WallsEnd(c); ++w) {
    const Segment& s = arena_.walls()[*w];
    const double d2 = DistanceToSegment2(s, target);
    if (d2 < r2 && radius_m_ - std::sqrt(d2) > deepest) {
      deepest = radius_m_ - std::sqrt(d2);
      normal = p - ClosestPointOnSegment(s, p);
    }
  }
  grid_.ForEachRobotNear(p, [&](size_t j) {
    if (j == i || (any_ghost_ && Ghosts(i, j))) return true;
    const double d2 = Norm2(target - pos_[j]);
    if (d2 < 4.0 * r2 && 2.0 * radius_m_ - std::sqrt(d2) > deepest) {
      deepest = 2.0 * radius_m_ - std::sqrt(d2);
      normal = p - pos_[j];
    }
    return true;
  });
  const double len = Norm(normal);
  if (len <= 0.0) return 0.0;
  normal = (1.0 / len) * normal;
  const double into = Dot(delta, normal);
  if (into >= 0.0) return 0.0;
  const Vec2 slide = delta - into * normal;
  if (!TryMove(i, p + slide)) return 0.0;
  const double slid = Norm(slide);
  r.true_distance_m += slid;
  return slid;
}

void World::Step(const std::vector<controller::WheelCommand>& commands) {
  EnsureGrid();
  const double t_s = static_cast<double>(tick_) * kTickS;
  const size_t n = robots_.size();
  // Pass 1, each robot on its own (the camera sees the poses of the start of
  // the tick): drive, heading, and the move it asks for. Independent
  // iterations, so the CPU overlaps robots.
  for (size_t i = 0; i < n; ++i) {
    if (!active_sim_[i]) continue;
    Robot& r = robots_[i];
    const controller::WheelCommand& cmd = commands[i];
    if (cmd.camera_request && !r.camera_pending) {
      r.pending_shot = TakeShot(i);
      r.camera_pending = true;
      r.camera_due_tick = tick_ + static_cast<uint64_t>(std::max<int64_t>(1, camera_latency_ticks_));
    }
    const WheelTravel w = DriveTick(r.drive, cmd.left_m_s, cmd.right_m_s, t_s, kTickS, r.motion_rng);
    r.steps_left += w.steps_left_m * steps_per_m_;
    r.steps_right += w.steps_right_m * steps_per_m_;
    const double d = 0.5 * (w.ground_left_m + w.ground_right_m);
    const double dyaw = (w.ground_right_m - w.ground_left_m) * r.inv_track_m;
    // Rotate (cos, sin) by dyaw / 2 to the midpoint heading, move along it,
    // rotate by dyaw / 2 again. |dyaw| is about 0.017 rad at most per tick:
    // for |h| < 0.01 the series below are exact to < 1.5e-15 (the first
    // terms left out are h^6 / 720 and h^7 / 5040).
    const double h = 0.5 * dyaw;
    double ch, sh;
    if (std::fabs(h) < 0.01) {
      const double h2 = h * h;
      ch = 1.0 - h2 * (0.5 - h2 * (1.0 / 24.0));
      sh = h * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0)));
    } else {
      ch = std::cos(h);
      sh = std::sin(h);
    }
    const double cm = cos_[i] * ch - sin_[i] * sh;
    const double sm = sin_[i] * ch + cos_[i] * sh;
    double c = cm * ch - sm * sh;
    double s = sm * ch + cm * sh;
    const double renorm = 1.5 - 0.5 * (c * c + s * s);  // one Newton step back to |(c, s)| = 1
    cos_[i] = c * renorm;
    sin_[i] = s * renorm;
    double yaw = yaw_[i] + dyaw;  // |dyaw| is tiny: one wrap suffices
    if (yaw > kPi) yaw -= 2.0 * kPi;
    if (yaw < -kPi) yaw += 2.0 * kPi;
    yaw_[i] = yaw;
    move_[i] = {d * cm, d * sm};
    // |move| <= |d| (1 + 1e-12), as |(cm, sm)| = 1 up to rounding: a bound
    // without a square root.
    move_len_[i] = std::fabs(d);
  }
  // Pass 2, in robot order: the moves. The robots that moved before this one
  // in this tick moved at most max_move each, so a move shorter than its
  // gaps (less max_move for the discs) is free (nearly every move); others go
  // through the contact checks.
  double max_move = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (!active_sim_[i]) continue;
    const double bound = move_len_[i] * (1.0 + 1e-12);
    double moved;
    if (bound < std::min(wall_gap_m_[i], disc_gap_m_[i] - max_move) && bound <= kMaxStepM) {
      pos_[i] = pos_[i] + move_[i];
      robots_[i].true_distance_m += move_len_[i];  // = |move| to rounding
      moved = bound;
    } else {
      moved = MoveWithContacts(i, move_[i]);
    }
    wall_gap_m_[i] -= moved;
    disc_gap_m_[i] -= moved;
    max_move = std::max(max_move, moved);
    // The bins hold cells, not positions: re-bin only when a robot changed cell.
    if (grid_.Cell(pos_[i]) != grid_.BinnedCell(i)) grid_dirty_ = true;
  }
  // Every other body came closer by at most max_move (walls stay put).
  for (double& g : disc_gap_m_) g -= max_move;
  if (any_ghost_) SeparateGhosts();
  ++tick_;
}

void World::SetExternalPose(size_t i, const wire::Pose2D& pose_W) {
  if (active_sim_[i]) return;
  const Vec2 p{pose_W.x_m, pose_W.y_m};
  external_move_m_ = std::max(external_move_m_, active_[i] ? Norm(p - pos_[i]) : kNoHit);
  pos_[i] = p;
  yaw_[i] = WrapToPi(pose_W.yaw_rad);
  cos_[i] = std::cos(yaw_[i]);
  sin_[i] = std::sin(yaw_[i]);
  active_[i] = 1;
  grid_dirty_ = true;
}

size_t World::bytes_per_robot() const {
  const size_t n = std::max<size_t>(1, robots_.size());
  return sizeof(Robot) + 2 * sizeof(Vec2) + 6 * sizeof(double) + 2 * sizeof(uint8_t) + sizeof(RobotSpec) +
         grid_.bytes() / n;
}

}  // namespace swarm::sim
