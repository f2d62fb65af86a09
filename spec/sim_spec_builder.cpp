#include "spec/sim_spec_builder.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sim_agents/arena.h"

namespace swarm::spec {

void PlaceRobots(TrialSpec* spec) {
  const sim::Arena arena = sim::BuildArena(spec->arena);
  const double r = sim::SimSpec{}.robot_radius_m;
  const double wall_clear_m = r + 0.01;
  const double robot_clear_m = 2.0 * r + 0.02;
  std::mt19937_64 rng(spec->sim.seed);
  std::uniform_real_distribution<double> ux(arena.min().x, arena.max().x);
  std::uniform_real_distribution<double> uy(arena.min().y, arena.max().y);
  std::uniform_real_distribution<double> uyaw(-M_PI, M_PI);
  auto clear = [&](double x, double y, size_t self) {
    for (size_t j = 0; j < spec->robots.size(); ++j) {
      const RobotSlot& o = spec->robots[j];
      if (j == self || !(o.has_start_pose || j < self)) continue;
      if (std::hypot(o.start_pose_W.x_m - x, o.start_pose_W.y_m - y) < robot_clear_m) return false;
    }
    return true;
  };
  for (size_t i = 0; i < spec->robots.size(); ++i) {
    RobotSlot& slot = spec->robots[i];
    if (slot.has_start_pose) continue;
    bool placed = false;
    for (int attempt = 0; attempt < 20000 && !placed; ++attempt) {
      const double x = ux(rng), y = uy(rng);
      if (!arena.Contains({x, y}) || arena.WallDistance({x, y}) < wall_clear_m || !clear(x, y, i)) continue;
      slot.start_pose_W = {x, y, uyaw(rng)};
      placed = true;
    }
    if (!placed) {
      throw std::invalid_argument("robots[" + std::to_string(i) + "]: no room to place robot '" + slot.id +
                                  "' in the arena (give start poses or a bigger arena)");
    }
  }
}

sim::SimSpec BuildSimSpec(const TrialSpec& spec, const std::vector<std::string>& robot_ids,
                          const std::string& trial_id) {
  sim::SimSpec out;
  out.arena = spec.arena;  // its shape; the bounding box stays behind
  for (const std::string& id : robot_ids) {
    if (std::none_of(spec.robots.begin(), spec.robots.end(), [&](const RobotSlot& s) { return s.id == id; })) {
      throw std::invalid_argument("robots: '" + id + "' is not a slot of the spec");
    }
  }
  for (const RobotSlot& slot : spec.robots) {
    if (std::find(robot_ids.begin(), robot_ids.end(), slot.id) == robot_ids.end()) continue;
    sim::RobotSpec r;
    r.id = slot.id;
    r.mocap_subject = slot.mocap_subject;
    r.start_pose_W = slot.start_pose_W;
    r.body = sim::BodyKind::kSim;
    out.robots.push_back(r);
  }
  if (spec.sim.error_model == "none") {
    // An ideal world: wheels do what they are told, sensors are noise-free,
    // the camera never errs.
    out.odometry_error = sim::OdometryErrorSpec::None();
    out.ir.noise_scale = 0.0;
    out.camera.p50_lux = 1e-6;
  }
  out.camera.lux = spec.sim.lux;
  out.camera.latency_s = spec.sim.camera_latency_s;
  out.ir.profile = spec.sim.ir_profile == "thesis" ? sim::IrSpec::Profile::kThesis : sim::IrSpec::Profile::kWebots;
  out.mocap.rate_hz = spec.mocap.rate_hz;
  out.mocap.noise_xy_m = spec.mocap.noise_xy_m;
  out.mocap.noise_yaw_rad = spec.mocap.noise_yaw_rad;
  out.mocap.dropout_prob = spec.mocap.dropout_prob;
  out.mocap.occlusion_rate_hz = spec.mocap.occlusion_rate_hz;
  out.mocap.occlusion_mean_s = spec.mocap.occlusion_mean_s;
  out.seed = spec.sim.seed;
  out.controller = spec.controller;
  out.calibrations = spec.calibrations;
  out.odometry_error.robot_errors_seed = spec.sim.robot_errors_seed;
  out.duration_s = spec.stop.duration_s > 0 ? spec.stop.duration_s : out.duration_s;
  out.telemetry_rate_hz = spec.sim.telemetry_rate_hz;
  out.trial_id = trial_id;
  return out;
}

}  // namespace swarm::spec
