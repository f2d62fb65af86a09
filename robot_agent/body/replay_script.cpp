#include "robot_agent/body/replay_script.h"

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/strings.h"

namespace swarm::body {
namespace {

[[noreturn]] void Fail(const std::string& source, int line, const std::string& message) {
  throw std::invalid_argument(source + ":" + std::to_string(line) + ": " + message);
}

// Parses a whole token as an unsigned integer in [lo, hi].
uint64_t ParseUint(const std::string& token, uint64_t lo, uint64_t hi, const std::string& what,
                   const std::string& source, int line) {
  if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos || token.size() > 12) {
    Fail(source, line, what + " '" + token + "' is not a non-negative integer");
  }
  const uint64_t v = std::stoull(token);
  if (v < lo || v > hi) {
    Fail(source, line, what + " " + token + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

double ParsePositive(const std::string& token, const std::string& what, const std::string& source, int line) {
  const std::optional<double> v = common::ParseWholeDouble(token);
  if (!v || !(*v > 0.0) || *v > 1e6) Fail(source, line, what + " '" + token + "' must be a positive number");
  return *v;
}

wire::CameraClass ParseCamera(const std::string& token, const std::string& source, int line) {
  if (token == "robot") return wire::CameraClass::kRobot;
  if (token == "boundary") return wire::CameraClass::kBoundary;
  if (token == "neither") return wire::CameraClass::kNeither;
  if (token == "none") return wire::CameraClass::kNone;
  Fail(source, line, "camera class '" + token + "' is not robot, boundary, neither or none");
}

}  // namespace

uint64_t ReplayScript::TotalTicks() const {
  uint64_t n = 0;
  for (const ReplayFrame& f : frames) n += f.repeat;
  return n;
}

ReplayScript ParseReplayScript(const std::string& text, const std::string& source) {
  ReplayScript script;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (const size_t hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
    std::istringstream words(raw);
    std::vector<std::string> t;
    for (std::string w; words >> w;) t.push_back(w);
    if (t.empty()) continue;
    const std::string& d = t[0];
    if (d == "frame") {
      if (t.size() != 10) Fail(source, line, "frame needs REPEAT and 8 IR values, got " + std::to_string(t.size() - 1) + " values");
      ReplayFrame f;
      f.repeat = static_cast<uint32_t>(ParseUint(t[1], 1, 100'000'000, "REPEAT", source, line));
      for (int i = 0; i < 8; ++i) {
        f.ir[i] = static_cast<uint16_t>(ParseUint(t[2 + i], 0, 4095, "IR" + std::to_string(i), source, line));
      }
      script.frames.push_back(f);
    } else if (d == "camera") {
      if (t.size() != 3) Fail(source, line, "camera needs CLASS and DELAY");
      script.camera_answers.push_back(
          {ParseCamera(t[1], source, line), static_cast<uint32_t>(ParseUint(t[2], 0, 1'000'000, "DELAY", source, line))});
    } else if (d == "end") {
      if (t.size() != 2) Fail(source, line, "end needs one of zeros, hold, loop");
      if (t[1] == "zeros") script.end = ReplayEnd::kZeros;
      else if (t[1] == "hold") script.end = ReplayEnd::kHold;
      else if (t[1] == "loop") script.end = ReplayEnd::kLoop;
      else Fail(source, line, "end '" + t[1] + "' is not zeros, hold or loop");
    } else if (d == "steps") {
      if ((t.size() != 2 && t.size() != 5) || t[1] != "ideal") {
        Fail(source, line, "steps takes 'ideal' [WHEEL_RADIUS_M AXLE_M STEPS_PER_REV]");
      }
      script.ideal_steps = true;
      if (t.size() == 5) {
        script.wheel_radius_m = ParsePositive(t[2], "WHEEL_RADIUS_M", source, line);
        script.axle_m = ParsePositive(t[3], "AXLE_M", source, line);
        script.steps_per_rev = static_cast<uint32_t>(ParseUint(t[4], 1, 1'000'000, "STEPS_PER_REV", source, line));
      }
    } else {
      Fail(source, line, "unknown directive '" + d + "' (frame, camera, end, steps)");
    }
  }
  if (script.frames.empty() && script.end == ReplayEnd::kLoop) Fail(source, line, "end loop needs at least one frame");
  return script;
}

ReplayScript LoadReplayScript(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::invalid_argument(path + ": cannot open replay script");
  std::ostringstream text;
  text << file.rdbuf();
  return ParseReplayScript(text.str(), path);
}

}  // namespace swarm::body
