// A recorded / scripted sensor sequence for the `replay` body, read from a
// text file. Format (version 1), one directive per line, '#' starts a comment:
//
//   frame REPEAT IR0 IR1 IR2 IR3 IR4 IR5 IR6 IR7
//       REPEAT (>= 1) ticks with these raw IR values (0..4095).
//   camera CLASS DELAY
//       Answer to the next camera request: CLASS is robot | boundary |
//       neither | none (none: never answered, the controller times out).
//       It appears in the sensor frame DELAY (>= 0) exchanges after the one
//       carrying the request (0: in that same exchange's frame). Answers are
//       used in file order and cycle when exhausted; with no camera line,
//       requests are never answered.
//   end zeros | hold | loop
//       After the last frame: all-zero IR (default), repeat the last frame,
//       or start the frames again.
//   steps ideal [WHEEL_RADIUS_M AXLE_M STEPS_PER_REV]
//       Report wheel step counters integrated from the commanded wheel
//       speeds (ideal wheels; defaults the e-puck's 0.0205 m, 0.053 m, 1000),
//       for encoder odometry.
//
// A bad file throws std::invalid_argument "FILE:LINE: message".
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "idl/wire_types.h"

namespace swarm::body {

struct ReplayFrame {
  uint32_t repeat = 1;
  std::array<uint16_t, 8> ir{};
  bool operator==(const ReplayFrame&) const = default;
};

struct ReplayCameraAnswer {
  wire::CameraClass camera = wire::CameraClass::kNone;
  uint32_t delay = 1;
  bool operator==(const ReplayCameraAnswer&) const = default;
};

enum class ReplayEnd { kZeros, kHold, kLoop };

struct ReplayScript {
  std::vector<ReplayFrame> frames;
  std::vector<ReplayCameraAnswer> camera_answers;
  ReplayEnd end = ReplayEnd::kZeros;
  bool ideal_steps = false;
  double wheel_radius_m = 0.0205;
  double axle_m = 0.053;
  uint32_t steps_per_rev = 1000;

  uint64_t TotalTicks() const;  // sum of the frames' repeats
};

// `source_name` is used in error messages (the file name).
ReplayScript ParseReplayScript(const std::string& text, const std::string& source_name);
ReplayScript LoadReplayScript(const std::string& path);

}  // namespace swarm::body
