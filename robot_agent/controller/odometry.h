// Dead reckoning in the robot's own frame (thesis §3.3 state 4): origin and
// zero heading where the robot stood at the start; x forward, y left, yaw
// counter-clockwise, wrapped to [-pi, pi).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "idl/wire_types.h"

namespace swarm::controller {

// Returns `c` if its scales are in (0, 10) and its curvature is finite with
// |curvature| < 10 rad/m; else throws std::invalid_argument naming the field,
// e.g. "OdometryCalibration.turn_scale = -1: must be in (0, 10)".
const wire::OdometryCalibration& ValidatedCalibration(const wire::OdometryCalibration& c);

class Odometry {
 public:
  // axle_m: wheel separation. Encoder mode also needs the wheel radius and
  // the steps per wheel revolution.
  // `calibration` corrects every increment, in both modes (see
  // wire::OdometryCalibration); neutral by default.
  Odometry(double axle_m, double wheel_radius_m, uint32_t steps_per_rev,
           const wire::OdometryCalibration& calibration = {})
      : axle_m_(axle_m),
        wheel_radius_m_(wheel_radius_m),
        steps_per_rev_(steps_per_rev),
        calibration_(calibration),
        calibrated_(!wire::IsNeutral(calibration)) {}

  // Time-based (the thesis's): the robot is assumed to do exactly what it was
  // told for dt_s. Forward v = (l + r) / 2, yaw rate w = (r - l) / axle, on a
  // circular arc; so a forward command of 0.1 m/s for 10 ms adds exactly 1 mm
  // along the heading and a turn at +/- turn_rate * axle / 2 adds exactly
  // turn_rate * dt to the yaw.
  void IntegrateCommand(double left_m_s, double right_m_s, double dt_s);

  // Encoder-based: cumulative step counters {left, right}. The first call
  // only takes the reference; later calls integrate the difference (int32
  // wrap-around is handled).
  void IntegrateSteps(const std::array<int32_t, 2>& steps);

  const wire::Pose2D& pose() const { return pose_; }
  double distance_m() const { return distance_m_; }  // path length, sum of |ds|
  // The encoder reference taken from the last step counters (none before the first).
  const std::optional<std::array<int32_t, 2>>& last_steps() const { return last_steps_; }

  // Takes over a pose, path length and encoder reference (a controller
  // snapshot): the next increments are integrated from there.
  void Restore(const wire::Pose2D& pose, double distance_m, const std::optional<std::array<int32_t, 2>>& last_steps) {
    pose_ = pose;
    distance_m_ = distance_m;
    last_steps_ = last_steps;
  }

 private:
  void Advance(double ds_m, double dyaw_rad);
  // cos/sin of an angle, remembered for the last angle asked: a straight move
  // keeps the heading bit for bit, so most ticks need no trigonometry.
  void CosSin(double angle_rad, double& cos_out, double& sin_out);

  double axle_m_;
  double wheel_radius_m_;
  uint32_t steps_per_rev_;
  wire::OdometryCalibration calibration_;
  bool calibrated_;  // false: the nominal model, bit for bit
  wire::Pose2D pose_;
  double distance_m_ = 0.0;
  std::optional<std::array<int32_t, 2>> last_steps_;
  uint64_t trig_angle_bits_ = 0;  // bit pattern of the cached angle (0.0)
  double trig_cos_ = 1.0;         // cos(0.0)
  double trig_sin_ = 0.0;         // sin(0.0)
};

}  // namespace swarm::controller
