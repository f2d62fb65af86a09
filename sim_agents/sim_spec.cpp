#include "sim_agents/sim_spec.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/angles.h"
#include "robot_agent/controller/controller.h"

namespace swarm::sim {

namespace {

[[noreturn]] void Fail(const std::string& field, double value, const std::string& why) {
  std::ostringstream os;
  os << field << " = " << value << ": " << why;
  throw std::invalid_argument(os.str());
}

void Positive(const std::string& field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) Fail(field, v, "must be > 0");
}
void NonNegative(const std::string& field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) Fail(field, v, "must be >= 0");
}
void InRange(const std::string& field, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "]";
    Fail(field, v, os.str());
  }
}
void CheckNormal(const std::string& field, const Normal& n, double lo, double hi) {
  InRange(field + ".mean", n.mean, lo, hi);
  NonNegative(field + ".sd", n.sd);
}

}  // namespace

uint64_t TicksPerSample(double rate_hz, const std::string& field) {
  if (!(rate_hz > 0.0) || rate_hz > 100.0) Fail(field, rate_hz, "must be in (0, 100]");
  const double ticks = 100.0 / rate_hz;
  const double rounded = std::round(ticks);
  if (std::fabs(ticks - rounded) > 1e-9) Fail(field, rate_hz, "must divide the 100 Hz tick rate (100, 50, 25, 20, 10, ...)");
  return static_cast<uint64_t>(rounded);
}

Arena BuildArena(const ArenaShape& spec) {
  std::vector<Polygon> obstacles;
  for (const std::vector<Point2>& o : spec.obstacles) obstacles.push_back(ToPolygon(o));
  switch (spec.kind) {
    case ArenaShape::Kind::kRectangle: {
      Positive("arena.width_m", spec.width_m);
      Positive("arena.height_m", spec.height_m);
      const Arena box = Arena::Rectangle(spec.width_m, spec.height_m);
      return Arena(box.outer(), std::move(obstacles), "arena");
    }
    case ArenaShape::Kind::kDeadEnd: {
      if (!spec.dead_end_wedge) {
        if (!(spec.theta_rad >= 0.0 && spec.theta_rad < kPi / 2.0)) {
          Fail("arena.theta_deg", RadToDeg(spec.theta_rad), "must be in [0, 90)");
        }
        Positive("arena.wall_length_m", spec.wall_length_m);
        Positive("arena.back_m", spec.back_m);
        const Arena de = Arena::DeadEndCorner(spec.theta_rad, spec.wall_length_m, spec.back_m);
        return Arena(de.outer(), std::move(obstacles), "arena");
      }
      if (!(spec.theta_rad >= 0.0 && spec.theta_rad < kPi)) {
        Fail("arena.theta_deg", RadToDeg(spec.theta_rad), "must be in [0, 180)");
      }
      Positive("arena.mouth_width_m", spec.mouth_width_m);
      Positive("arena.depth_m", spec.depth_m);
      Positive("arena.entry_length_m", spec.entry_length_m);
      const Arena de = Arena::DeadEnd(spec.theta_rad, spec.mouth_width_m, spec.depth_m, spec.entry_length_m);
      return Arena(de.outer(), std::move(obstacles), "arena");
    }
    case ArenaShape::Kind::kPolygon:
      return Arena(ToPolygon(spec.outer), std::move(obstacles), "arena");
  }
  throw std::invalid_argument("arena.kind: unknown kind");
}

namespace {

// The robot model and its odometry errors.
void ValidateRobotModel(const SimSpec& spec) {
  Positive("robot_radius_m", spec.robot_radius_m);
  Positive("wheel_radius_m", spec.wheel_radius_m);
  Positive("axle_m", spec.axle_m);
  if (spec.steps_per_rev == 0) Fail("steps_per_rev", 0, "must be > 0");
  Positive("duration_s", spec.duration_s);
  TicksPerSample(spec.telemetry_rate_hz, "telemetry_rate_hz");

  const OdometryErrorSpec& o = spec.odometry_error;
  CheckNormal("odometry_error.distance_scale", o.distance_scale, 0.2, 5.0);
  CheckNormal("odometry_error.turn_scale", o.turn_scale, 0.2, 5.0);
  CheckNormal("odometry_error.wheel_diameter_ratio", o.wheel_diameter_ratio, 0.5, 2.0);
  CheckNormal("odometry_error.wheelbase_ratio", o.wheelbase_ratio, 0.5, 2.0);
  CheckNormal("odometry_error.battery_fade_per_min", o.battery_fade_per_min, 0.0, 1.0);
  CheckNormal("odometry_error.loop_period_ratio", o.loop_period_ratio, 0.2, 5.0);
  NonNegative("odometry_error.slip_variance_m", o.slip_variance_m);
  InRange("odometry_error.loop_jitter_sd", o.loop_jitter_sd, 0.0, 0.5);
}

// The IR, camera and mocap models.
void ValidateSensorModels(const SimSpec& spec) {
  Positive("ir.ring_radius_m", spec.ir.ring_radius_m);
  NonNegative("ir.noise_scale", spec.ir.noise_scale);
  const ThesisIrParams& t = spec.ir.thesis;
  InRange("ir.thesis.value_at_3cm", t.value_at_3cm, 20.0, 4095.0);
  InRange("ir.thesis.decay_m", t.decay_m, 1e-4, 0.1);
  Positive("ir.thesis.lux_ref", t.lux_ref);
  NonNegative("ir.thesis.lux_exponent", t.lux_exponent);
  if (t.cone_rays < 1 || t.cone_rays > 15 || t.cone_rays % 2 == 0) {
    throw std::invalid_argument("ir.thesis.cone_rays = " + std::to_string(t.cone_rays) + ": must be odd, 1-15");
  }
  InRange("ir.thesis.cone_half_angle_rad", t.cone_half_angle_rad, 0.0, 1.2);
  NonNegative("ir.thesis.noise_rel", t.noise_rel);
  InRange("ir.thesis.spike_prob", t.spike_prob, 0.0, 1.0);
  InRange("ir.thesis.spike_min", t.spike_min, 0.0, 4095.0);
  InRange("ir.thesis.spike_max", t.spike_max, t.spike_min, 4095.0);

  const CameraSpec& c = spec.camera;
  NonNegative("camera.lux", c.lux);
  NonNegative("camera.latency_s", c.latency_s);
  Positive("camera.range_m", c.range_m);
  InRange("camera.fov_rad", c.fov_rad, 1e-3, 3.1);
  Positive("camera.p50_lux", c.p50_lux);
  Positive("camera.exponent", c.exponent);
  NonNegative("camera.close_range_m", c.close_range_m);

  const MocapSpec& m = spec.mocap;
  TicksPerSample(m.rate_hz, "mocap.rate_hz");
  NonNegative("mocap.noise_xy_m", m.noise_xy_m);
  NonNegative("mocap.noise_yaw_rad", m.noise_yaw_rad);
  InRange("mocap.dropout_prob", m.dropout_prob, 0.0, 1.0);
  NonNegative("mocap.occlusion_rate_hz", m.occlusion_rate_hz);
  Positive("mocap.occlusion_mean_s", m.occlusion_mean_s);
}

// Ids, subjects and start poses in `arena`, one robot at a time.
void ValidateRobots(const SimSpec& spec, const Arena& arena) {
  if (spec.robots.empty()) throw std::invalid_argument("robots: at least one robot is needed");
  std::set<std::string> ids, subjects;
  const double r = spec.robot_radius_m;
  for (size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& rb = spec.robots[i];
    const std::string f = "robots[" + std::to_string(i) + "]";
    if (rb.id.empty()) throw std::invalid_argument(f + ".id: must not be empty");
    if (!ids.insert(rb.id).second) throw std::invalid_argument(f + ".id: duplicate id '" + rb.id + "'");
    const std::string subject = rb.mocap_subject.empty() ? rb.id : rb.mocap_subject;
    if (!subjects.insert(subject).second) {
      throw std::invalid_argument(f + ".mocap_subject: duplicate subject '" + subject + "'");
    }
    if (!rb.passes_through.empty() && rb.passes_through == rb.id) {
      throw std::invalid_argument(f + ".passes_through: a body cannot pass through itself");
    }
    if (rb.body == BodyKind::kReal) continue;
    const Vec2 p{rb.start_pose_W.x_m, rb.start_pose_W.y_m};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(rb.start_pose_W.yaw_rad)) {
      throw std::invalid_argument(f + ".start: pose must be finite");
    }
    if (!arena.Contains(p)) {
      std::ostringstream os;
      os << f << ".start: (" << p.x << ", " << p.y << ") is outside the arena's free space";
      throw std::invalid_argument(os.str());
    }
    if (rb.resumed) continue;  // where a body was: it may touch a wall
    if (arena.WallDistance(p) < r) {
      std::ostringstream os;
      os << f << ".start: (" << p.x << ", " << p.y << ") is closer than robot_radius_m = " << r << " to a wall";
      throw std::invalid_argument(os.str());
    }
  }
  for (size_t i = 0; i < spec.robots.size(); ++i) {
    const std::string& other = spec.robots[i].passes_through;
    if (!other.empty() && !ids.count(other)) {
      throw std::invalid_argument("robots[" + std::to_string(i) + "].passes_through: no robot '" + other + "'");
    }
  }
}

// Pairwise start clearance on a hash grid (specs with thousands of robots).
void ValidateStartClearance(const SimSpec& spec) {
  const double r = spec.robot_radius_m;
  const double cell = 2.0 * r;
  auto key = [&](Vec2 p, int dx, int dy) {
    const int64_t cx = static_cast<int64_t>(std::floor(p.x / cell)) + dx;
    const int64_t cy = static_cast<int64_t>(std::floor(p.y / cell)) + dy;
    return cx * 1000003 + cy;
  };
  std::multimap<int64_t, size_t> bins;
  for (size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& a = spec.robots[i];
    if (a.body == BodyKind::kReal || a.resumed) continue;
    const Vec2 pa{a.start_pose_W.x_m, a.start_pose_W.y_m};
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        auto range = bins.equal_range(key(pa, dx, dy));
        for (auto it = range.first; it != range.second; ++it) {
          const RobotSpec& b = spec.robots[it->second];
          if (Norm2(pa - Vec2{b.start_pose_W.x_m, b.start_pose_W.y_m}) < 4.0 * r * r) {
            throw std::invalid_argument("robots[" + std::to_string(i) + "].start: overlaps robots[" +
                                        std::to_string(it->second) + "] (centres closer than 2 * robot_radius_m)");
          }
        }
      }
    }
    bins.emplace(key(pa, 0, 0), i);
  }
}

}  // namespace

void Validate(const SimSpec& spec) {
  ValidateRobotModel(spec);
  ValidateSensorModels(spec);
  controller::Validate(spec.controller);
  ValidateRobots(spec, BuildArena(spec.arena));
  ValidateStartClearance(spec);
}

}  // namespace swarm::sim
