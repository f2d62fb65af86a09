#include "robot_agent/controller/repel.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"

namespace swarm::controller {
namespace {

// Appendix 8.1 (commented in the constructor): avoid_weightleft/right.
constexpr std::array<int, 8> kWeightLeft{-10, -10, -5, 0, 0, 5, 10, 10};
constexpr std::array<int, 8> kWeightRight{10, 10, 5, 0, 0, -5, -10, -10};

}  // namespace

double FaceTurnRad(int sensor) {
  switch (sensor) {
    case 1: return DegToRad(-60.0);
    case 2: return DegToRad(-90.0);
    case 5: return DegToRad(90.0);
    case 6: return DegToRad(60.0);
    default: return 0.0;  // 0 and 7 are next to the camera; 3 and 4 unused
  }
}

double HeadingConcerningTurnRad(double alpha_rad) {
  return alpha_rad > 0.0 ? -(kPi - 2.0 * alpha_rad) : kPi + 2.0 * alpha_rad;
}

double BannedRepelTurnRad(wire::BannedTurn rule, double bearing_rad) {
  switch (rule) {
    case wire::BannedTurn::kReflect:
      return HeadingConcerningTurnRad(bearing_rad);
    case wire::BannedTurn::kTangent:
      return -2.0 * bearing_rad;
    case wire::BannedTurn::kAppendix: {
      const double a_deg = std::round(RadToDeg(bearing_rad));
      double turn_deg = a_deg > 0.0 ? 180.0 - 2.0 * a_deg : -180.0 - 2.0 * a_deg;
      if (std::abs(turn_deg) > 180.0) turn_deg += turn_deg < 0.0 ? 360.0 : -360.0;  // wraptoPI
      return DegToRad(turn_deg);
    }
  }
  return HeadingConcerningTurnRad(bearing_rad);
}

bool RepelsObstacleAt(const wire::ControllerParams& params, int sensor) {
  return params.repel_method != wire::RepelMethod::kHeading || params.heading_side_repel ||
         std::abs(FaceTurnRad(sensor)) < kPi / 2.0 - 1e-9;
}

double SensorTableTurnRad(int sensor) {
  switch (sensor) {
    case 0: return DegToRad(-90.0);
    case 1: return DegToRad(-120.0);
    case 2: return DegToRad(-90.0);
    case 5: return DegToRad(90.0);
    case 6: return DegToRad(120.0);
    case 7: return DegToRad(90.0);
    default: return 0.0;
  }
}

double ObstacleRepelTurnRad(const wire::ControllerParams& params, int sensor, Rng& rng) {
  switch (params.repel_method) {
    case wire::RepelMethod::kTurnBack:
      return WrapToPi(kPi + rng.Uniform(-params.turn_back_jitter_rad, params.turn_back_jitter_rad));
    case wire::RepelMethod::kRandomRange: {
      const double half = params.random_range_width_rad / 2.0;
      return WrapToPi(kPi + rng.Uniform(-half, half));
    }
    case wire::RepelMethod::kHeading: {
      const double face = FaceTurnRad(sensor);
      return WrapToPi(HeadingConcerningTurnRad(face) - face);
    }
    case wire::RepelMethod::kSensorTable:
      return SensorTableTurnRad(sensor);
    case wire::RepelMethod::kBraitenberg:
      return 0.0;
  }
  return 0.0;
}

WheelSpeeds BraitenbergWheels(const std::array<uint16_t, 8>& ir, double gain, double max_wheel_m_s) {
  double left = 0.0, right = 0.0;
  for (int i = 0; i < 8; ++i) {
    left += gain * kWeightLeft[i] * ir[i];
    right += gain * kWeightRight[i] * ir[i];
  }
  left = std::clamp(left, -max_wheel_m_s, max_wheel_m_s);
  right = std::clamp(right, -max_wheel_m_s, max_wheel_m_s);
  if (std::abs(right - left) < 1e-9) return {-max_wheel_m_s, max_wheel_m_s};
  return {left, right};
}

}  // namespace swarm::controller
