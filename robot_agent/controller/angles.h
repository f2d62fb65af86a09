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
  double a = angle_rad + kPi;
  // fmod is exact, so it returns a unchanged on [0, 2 pi); skipping it there
  // (nearly every call) gives the same bits, faster.
  if (!(a >= 0.0 && a < 2.0 * kPi)) a = std::fmod(a, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace swarm::controller
