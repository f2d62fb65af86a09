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

// A robot's drive errors with the spec's noise terms, in the form one tick
// uses (the ratios and square roots worked out once per trial, not per tick).
struct DriveModel {
  DriveModel(const DriveErrors& e, const OdometryErrorSpec& spec)
      : distance_scale(e.distance_scale),
        turn_scale(e.turn_scale),
        // Mean diameter nominal: left = 2 / (1 + r), right = 2 r / (1 + r).
        left_gain(2.0 / (1.0 + e.wheel_diameter_ratio)),
        right_gain(2.0 * e.wheel_diameter_ratio / (1.0 + e.wheel_diameter_ratio)),
        fade_per_s(e.battery_fade_per_min / 60.0),
        loop_period_ratio(e.loop_period_ratio),
        loop_jitter_sd(spec.loop_jitter_sd),
        slip_sd_per_sqrt_m(std::sqrt(spec.slip_variance_m)) {}
  double distance_scale;
  double turn_scale;
  double left_gain;   // true / nominal left wheel diameter
  double right_gain;  // true / nominal right wheel diameter
  double fade_per_s;
  double loop_period_ratio;
  double loop_jitter_sd;
  double slip_sd_per_sqrt_m;  // wheel noise sd = this * sqrt(|travel|)
};

// `t_s` is the trial time (battery fade), `dt_s` the nominal tick. Draws the
// loop jitter and the wheel noise from `rng` (always the same number of
// draws; Rng::FastGaussian, an Irwin-Hall approximation of the normal).
inline WheelTravel DriveTick(const DriveModel& m, double left_m_s, double right_m_s, double t_s, double dt_s,
                             Rng& rng) {
  const double jitter = m.loop_jitter_sd * rng.FastGaussian();
  const double dt = dt_s * m.loop_period_ratio * (jitter > -0.9 ? 1.0 + jitter : 0.1);
  double battery = 1.0 - m.fade_per_s * t_s;
  battery = battery < 0.1 ? 0.1 : battery;
  const double common = 0.5 * (left_m_s + right_m_s) * m.distance_scale;
  const double diff = 0.5 * (right_m_s - left_m_s) * m.turn_scale;
  WheelTravel w;
  w.steps_left_m = (common - diff) * battery * dt;
  w.steps_right_m = (common + diff) * battery * dt;
  const double gl = w.steps_left_m * m.left_gain;
  const double gr = w.steps_right_m * m.right_gain;
  const double nl = rng.FastGaussian();
  const double nr = rng.FastGaussian();
  w.ground_left_m = gl + m.slip_sd_per_sqrt_m * std::sqrt(std::fabs(gl)) * nl;
  w.ground_right_m = gr + m.slip_sd_per_sqrt_m * std::sqrt(std::fabs(gr)) * nr;
  return w;
}

inline WheelTravel DriveTick(const DriveErrors& e, const OdometryErrorSpec& spec, double left_m_s,
                             double right_m_s, double t_s, double dt_s, Rng& rng) {
  return DriveTick(DriveModel(e, spec), left_m_s, right_m_s, t_s, dt_s, rng);
}

}  // namespace swarm::sim
