// Per-robot drive errors, drawn once per trial from OdometryErrorSpec, and
// the body motion they produce from a wheel command. The controller never
// sees these: it integrates its nominal model, so its self-scale error
// emerges from the gap (sim_agents/README.md, "Odometry error model").
#pragma once

#include <cmath>

#include "sim_agents/rng.h"
#include "sim_agents/sim_spec.h"

namespace swarm::sim {

struct DriveErrors {
  double distance_scale = 1.0;        // achieved / commanded common-mode wheel speed
  double turn_scale = 1.0;            // achieved / commanded differential wheel speed
  double wheel_diameter_ratio = 1.0;  // true right / left wheel diameter
  double wheelbase_ratio = 1.0;       // true / nominal wheel separation
  double battery_fade_per_min = 0.0;  // fractional speed loss per minute
  double loop_period_ratio = 1.0;     // mean loop period / 10 ms
};

// Draws one robot's errors. Draws are clamped to physical ranges (scales and
// ratios in [0.2, 5], fade >= 0).
DriveErrors DrawDriveErrors(const OdometryErrorSpec& spec, Rng& rng);

// One tick of a body's drive: from the commanded wheel speeds to the step
// counts the motors make and the travel of each wheel on the ground.
struct WheelTravel {
  double steps_left_m = 0.0;   // motor steps made this tick, as nominal metres of wheel surface
  double steps_right_m = 0.0;
  double ground_left_m = 0.0;  // true wheel travel on the ground (before contacts)
  double ground_right_m = 0.0;
};

// `t_s` is the trial time (battery fade), `dt_s` the nominal tick. Draws the
// loop jitter and the wheel noise from `rng` (always the same number of
// draws; Rng::FastGaussian, an Irwin-Hall approximation of the normal).
inline WheelTravel DriveTick(const DriveErrors& e, const OdometryErrorSpec& spec, double left_m_s,
                             double right_m_s, double t_s, double dt_s, Rng& rng) {
  const double jitter = spec.loop_jitter_sd * rng.FastGaussian();
  const double dt = dt_s * e.loop_period_ratio * (jitter > -0.9 ? 1.0 + jitter : 0.1);
  double battery = 1.0 - e.battery_fade_per_min * (t_s / 60.0);
  battery = battery < 0.1 ? 0.1 : battery;
  const double common = 0.5 * (left_m_s + right_m_s) * e.distance_scale;
  const double diff = 0.5 * (right_m_s - left_m_s) * e.turn_scale;
  WheelTravel w;
  w.steps_left_m = (common - diff) * battery * dt;
  w.steps_right_m = (common + diff) * battery * dt;
  // Mean diameter nominal: left = 2 / (1 + r), right = 2 r / (1 + r).
  const double r = e.wheel_diameter_ratio;
  const double gl = w.steps_left_m * (2.0 / (1.0 + r));
  const double gr = w.steps_right_m * (2.0 * r / (1.0 + r));
  const double nl = rng.FastGaussian();
  const double nr = rng.FastGaussian();
  w.ground_left_m = gl + std::sqrt(spec.slip_variance_m * std::fabs(gl)) * nl;
  w.ground_right_m = gr + std::sqrt(spec.slip_variance_m * std::fabs(gr)) * nr;
  return w;
}

}  // namespace swarm::sim
