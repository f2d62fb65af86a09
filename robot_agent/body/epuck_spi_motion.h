// Wheel command conversion for the e-puck body: controller wheel surface
// speeds (m/s) to stepper commands (steps/s), and the dsPIC's wrapping 16-bit
// step counters to cumulative 32-bit counts.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "robot_agent/body/board_config.h"

namespace swarm::body {

struct StepCommand {
  int16_t left_steps_s = 0;
  int16_t right_steps_s = 0;
  bool scaled = false;  // both wheels were scaled down to respect the limit
  bool operator==(const StepCommand&) const = default;
};

// Splits (left, right) into forward speed v = (l + r) / 2 and yaw rate
// w = (r - l) / axle_m, maps each through its own calibration
//   forward steps/s = v * forward_command_steps_s / forward_speed_m_s
//   turn steps/s    = w[deg/s] * turn_command_steps_s / turn_rate_deg_s
// and returns left = forward - turn, right = forward + turn. If a wheel would
// exceed max_command_steps_s, both are scaled by the same factor so the path
// keeps its curvature (a spin stays a spin); NaN or infinite speeds give 0.
StepCommand WheelSpeedsToSteps(double left_m_s, double right_m_s, const MotionCalibration& calibration);

// Turns the dsPIC's int16 tacl/tacr (which wrap at +/-32768) into int32 step
// counts since the first reading. Correct as long as a wheel moves less than
// 32768 steps between two readings (at 1000 steps/s: 32 s).
class StepCounterUnwrapper {
 public:
  std::array<int32_t, 2> Update(int16_t tacl, int16_t tacr);
  void Reset() { last_.reset(); total_ = {0, 0}; }

 private:
  std::optional<std::array<int16_t, 2>> last_;
  std::array<int32_t, 2> total_{0, 0};
};

}  // namespace swarm::body
