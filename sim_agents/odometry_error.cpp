#include "sim_agents/odometry_error.h"

#include <algorithm>

namespace swarm::sim {

namespace {
double Draw(const Normal& n, Rng& rng, double lo, double hi) {
  return std::clamp(n.mean + n.sd * rng.Gaussian(), lo, hi);
}
}  // namespace

DriveErrors DrawDriveErrors(const OdometryErrorSpec& spec, Rng& rng) {
  DriveErrors e;
  e.distance_scale = Draw(spec.distance_scale, rng, 0.2, 5.0);
  e.turn_scale = Draw(spec.turn_scale, rng, 0.2, 5.0);
  e.wheel_diameter_ratio = Draw(spec.wheel_diameter_ratio, rng, 0.2, 5.0);
  e.wheelbase_ratio = Draw(spec.wheelbase_ratio, rng, 0.2, 5.0);
  e.battery_fade_per_min = Draw(spec.battery_fade_per_min, rng, 0.0, 1.0);
  e.loop_period_ratio = Draw(spec.loop_period_ratio, rng, 0.2, 5.0);
  return e;
}

}  // namespace swarm::sim
