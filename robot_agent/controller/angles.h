// Angle helpers shared by the controller's parts. Radians throughout.
#pragma once

#include <cmath>
#include <numbers>

namespace swarm::controller {

inline constexpr double kPi = std::numbers::pi;

inline double DegToRad(double deg) { return deg * kPi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to [-pi, pi).
inline double WrapToPi(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace swarm::controller
