// The `replay` body: feeds a ReplayScript (replay_script.h) to the controller
// one frame per Exchange(), answers camera requests from the script, and
// records the commands it was sent. Deterministic: used by the golden-trace
// test, the agent's tests and the end-to-end DDS test.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "robot_agent/body/body.h"
#include "robot_agent/body/body_registry.h"
#include "robot_agent/body/replay_script.h"

namespace swarm::body {

class ReplayBody final : public Body {
 public:
  explicit ReplayBody(ReplayScript script);

  controller::SensorFrame Exchange(const controller::WheelCommand& command) override;
  void Stop() noexcept override { ++stops_; }
  std::string name() const override { return "replay"; }
  // Rewinds the script (frames, camera answers, step counters).
  void OnTrialStart() override;

  uint64_t exchanges() const { return tick_; }  // since the last OnTrialStart
  int stops() const { return stops_; }
  const controller::WheelCommand& last_command() const { return last_command_; }

 private:
  std::array<uint16_t, 8> FrameIr(uint64_t tick) const;

  ReplayScript script_;
  uint64_t total_ticks_ = 0;
  uint64_t tick_ = 0;
  size_t next_answer_ = 0;
  struct Pending {
    uint64_t due_tick;
    wire::CameraClass camera;
  };
  std::vector<Pending> pending_;
  double left_m_ = 0.0, right_m_ = 0.0;  // ideal wheel travel
  int stops_ = 0;
  controller::WheelCommand last_command_;
};

// Factory for the registry: options["script"] (or the config file's
// `replay: {script: FILE}`) names the script file.
std::unique_ptr<Body> MakeReplayBody(const BodyContext& context);

}  // namespace swarm::body
