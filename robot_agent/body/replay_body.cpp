#include "robot_agent/body/replay_body.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace swarm::body {

ReplayBody::ReplayBody(ReplayScript script) : script_(std::move(script)), total_ticks_(script_.TotalTicks()) {}

void ReplayBody::OnTrialStart() {
  tick_ = 0;
  next_answer_ = 0;
  pending_.clear();
  left_m_ = right_m_ = 0.0;
}

std::array<uint16_t, 8> ReplayBody::FrameIr(uint64_t tick) const {
  if (script_.frames.empty()) return {};
  if (tick >= total_ticks_) {
    switch (script_.end) {
      case ReplayEnd::kZeros: return {};
      case ReplayEnd::kHold: return script_.frames.back().ir;
      case ReplayEnd::kLoop: tick %= total_ticks_; break;
    }
  }
  for (const ReplayFrame& f : script_.frames) {
    if (tick < f.repeat) return f.ir;
    tick -= f.repeat;
  }
  return {};
}

controller::SensorFrame ReplayBody::Exchange(const controller::WheelCommand& command) {
  last_command_ = command;
  if (command.camera_request && !script_.camera_answers.empty()) {
    const ReplayCameraAnswer& a = script_.camera_answers[next_answer_];
    next_answer_ = (next_answer_ + 1) % script_.camera_answers.size();
    if (a.camera != wire::CameraClass::kNone) pending_.push_back({tick_ + a.delay, a.camera});
  }
  controller::SensorFrame frame;
  frame.ir = FrameIr(tick_);
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->due_tick == tick_) {
      frame.camera = it->camera;
      pending_.erase(it);
      break;
    }
  }
  if (script_.ideal_steps) {
    // The command is applied for one tick; counters report the wheel travel so far.
    left_m_ += command.left_m_s * 0.01;
    right_m_ += command.right_m_s * 0.01;
    const double steps_per_m = script_.steps_per_rev / (2.0 * std::numbers::pi * script_.wheel_radius_m);
    frame.steps = std::array<int32_t, 2>{static_cast<int32_t>(std::lround(left_m_ * steps_per_m)),
                                         static_cast<int32_t>(std::lround(right_m_ * steps_per_m))};
  }
  ++tick_;
  return frame;
}

std::unique_ptr<Body> MakeReplayBody(const BodyContext& context) {
  std::string script;
  if (const auto it = context.options.find("script"); it != context.options.end()) script = it->second;
  if (script.empty() && !context.config_file.empty()) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(context.config_file);
    } catch (const YAML::Exception& e) {
      throw std::invalid_argument(context.config_file + ": " + e.what());
    }
    if (const YAML::Node replay = root["replay"]; replay && replay["script"]) {
      try {
        script = replay["script"].as<std::string>();
      } catch (const YAML::Exception& e) {
        throw std::invalid_argument(context.config_file + ":" + std::to_string(e.mark.line + 1) + ": replay.script must be a file name");
      }
    }
  }
  if (script.empty()) {
    throw std::invalid_argument("body replay: no script (use --body-opt script=FILE or replay.script in --config)");
  }
  return std::make_unique<ReplayBody>(LoadReplayScript(script));
}

}  // namespace swarm::body
