#include "robot_agent/controller/odometry.h"

#include <bit>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/angles.h"

namespace swarm::controller {

const wire::OdometryCalibration& ValidatedCalibration(const wire::OdometryCalibration& c) {
  auto check = [](const char* field, double v, double limit, bool positive) {
    if (std::isfinite(v) && (positive ? v > 0.0 : v > -limit) && v < limit) return;
    std::ostringstream msg;
    msg << "OdometryCalibration." << field << " = " << v << ": must be in (" << (positive ? 0.0 : -limit) << ", "
        << limit << ")";
    throw std::invalid_argument(msg.str());
  };
  check("distance_scale", c.distance_scale, 10.0, true);
  check("turn_scale", c.turn_scale, 10.0, true);
  check("curvature_rad_per_m", c.curvature_rad_per_m, 10.0, false);
  return c;
}

void Odometry::IntegrateCommand(double left_m_s, double right_m_s, double dt_s) {
  Advance((left_m_s + right_m_s) / 2.0 * dt_s, (right_m_s - left_m_s) / axle_m_ * dt_s);
}

void Odometry::IntegrateSteps(const std::array<int32_t, 2>& steps) {
  if (!last_steps_) {
    last_steps_ = steps;
    return;
  }
  // Difference modulo 2^32, as a signed value: counters may wrap.
  auto delta = [](int32_t now, int32_t before) {
    return static_cast<int32_t>(static_cast<uint32_t>(now) - static_cast<uint32_t>(before));
  };
  const double m_per_step = 2.0 * kPi * wheel_radius_m_ / static_cast<double>(steps_per_rev_);
  const double left_m = delta(steps[0], (*last_steps_)[0]) * m_per_step;
  const double right_m = delta(steps[1], (*last_steps_)[1]) * m_per_step;
  last_steps_ = steps;
  Advance((left_m + right_m) / 2.0, (right_m - left_m) / axle_m_);
}

void Odometry::Advance(double ds_m, double dyaw_rad) {
  if (calibrated_) {
    // Encoder odometry: the same three numbers are the wheels' true mean
    // radius (distance_scale), wheelbase (distance_scale / turn_scale) and
    // radius difference (curvature * radius * wheelbase), to first order.
    ds_m *= calibration_.distance_scale;
    dyaw_rad = calibration_.turn_scale * dyaw_rad + calibration_.curvature_rad_per_m * ds_m;
  }
  // Arc integration: exact for constant wheel speeds over the interval. For a
  // straight move (dyaw = 0) or a turn in place (ds = 0) it reduces to the
  // thesis's "add cos/sin of the heading" and "add 1 deg".
  double dx, dy;
  double cos0, sin0;
  CosSin(pose_.yaw_rad, cos0, sin0);
  if (std::abs(dyaw_rad) < 1e-12) {
    dx = ds_m * cos0;
    dy = ds_m * sin0;
  } else {
    // The end angle is cached: it is (nearly always) the next tick's heading.
    double cos1, sin1;
    CosSin(pose_.yaw_rad + dyaw_rad, cos1, sin1);
    const double radius = ds_m / dyaw_rad;
    dx = radius * (sin1 - sin0);
    dy = -radius * (cos1 - cos0);
  }
  pose_.x_m += dx;
  pose_.y_m += dy;
  pose_.yaw_rad = WrapToPi(pose_.yaw_rad + dyaw_rad);
  distance_m_ += std::abs(ds_m);
}

void Odometry::CosSin(double angle_rad, double& cos_out, double& sin_out) {
  // Keyed on the bits, not ==: -0.0 and 0.0 have different sines.
  const uint64_t bits = std::bit_cast<uint64_t>(angle_rad);
  if (bits != trig_angle_bits_) {
    trig_angle_bits_ = bits;
    trig_cos_ = std::cos(angle_rad);
    trig_sin_ = std::sin(angle_rad);
  }
  cos_out = trig_cos_;
  sin_out = trig_sin_;
}

}  // namespace swarm::controller
