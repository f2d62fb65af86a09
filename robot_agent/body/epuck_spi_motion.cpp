#include "robot_agent/body/epuck_spi_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "robot_agent/body/spi_codec.h"

namespace swarm::body {

StepCommand WheelSpeedsToSteps(double left_m_s, double right_m_s, const MotionCalibration& c) {
  StepCommand out;
  if (!std::isfinite(left_m_s) || !std::isfinite(right_m_s)) return out;
  const double v_m_s = 0.5 * (left_m_s + right_m_s);
  const double w_deg_s = (right_m_s - left_m_s) / c.axle_m * (180.0 / std::numbers::pi);
  const double forward = v_m_s * c.forward_command_steps_s / c.forward_speed_m_s;
  const double turn = w_deg_s * c.turn_command_steps_s / c.turn_rate_deg_s;
  double left = forward - turn;
  double right = forward + turn;
  const double limit = c.max_command_steps_s;
  const double biggest = std::max(std::abs(left), std::abs(right));
  if (biggest > limit) {
    left *= limit / biggest;
    right *= limit / biggest;
    out.scaled = true;
  }
  const auto limit16 = static_cast<int16_t>(c.max_command_steps_s);
  out.left_steps_s = spi::ClampSteps(left, limit16);
  out.right_steps_s = spi::ClampSteps(right, limit16);
  return out;
}

std::array<int32_t, 2> StepCounterUnwrapper::Update(int16_t tacl, int16_t tacr) {
  const std::array<int16_t, 2> now{tacl, tacr};
  if (last_) {
    for (int i = 0; i < 2; ++i) {
      // Difference modulo 2^16, read as signed: the shortest way round.
      const auto delta = static_cast<int16_t>(static_cast<uint16_t>(now[i]) - static_cast<uint16_t>((*last_)[i]));
      total_[i] += delta;
    }
  }
  last_ = now;
  return total_;
}

}  // namespace swarm::body
