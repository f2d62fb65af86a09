// Control-loop timing of robot_agent's AgentLoop at 100 Hz on the e-puck
// body (fake dsPIC) with the camera on (fake V4L2 device, real capture and
// classifier on a worker thread): the period between consecutive Exchange()
// calls while a trial runs. Prints one line for bench/agent.sh:
//   agent_loop period_p50_us=N period_p99_us=N period_max_us=N overruns=N sched=other|fifoP
// Usage: agent_loop_bench [seconds=60] [loop_priority=0]  (robot_agent --loop-priority)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "robot_agent/agent/agent_core.h"
#include "robot_agent/agent/agent_loop.h"
#include "robot_agent/agent/loop_priority.h"
#include "robot_agent/body/body_registry.h"

namespace {

using namespace swarm;

class NullSink final : public agent::AgentSink {
 public:
  void PublishStatus(const wire::AgentStatus&) override {}
  void PublishTelemetry(const wire::Telemetry&) override {}
  void PublishEvent(const wire::RobotEvent&) override {}
};

// Records the monotonic time of every Exchange() and asks the camera every
// 50 ticks, as a controller meeting obstacles would.
class TimedBody final : public body::Body {
 public:
  explicit TimedBody(std::unique_ptr<body::Body> inner) : inner_(std::move(inner)) { times_ns_.reserve(10000); }
  controller::SensorFrame Exchange(const controller::WheelCommand& command) override {
    times_ns_.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::steady_clock::now().time_since_epoch())
                            .count());
    controller::WheelCommand c = command;
    c.camera_request = times_ns_.size() % 50 == 0;
    return inner_->Exchange(c);
  }
  void Stop() noexcept override { inner_->Stop(); }
  std::string name() const override { return inner_->name(); }
  const std::vector<int64_t>& times_ns() const { return times_ns_; }

 private:
  std::unique_ptr<body::Body> inner_;
  std::vector<int64_t> times_ns_;
};

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  const int priority = argc > 2 ? std::atoi(argv[2]) : 0;
  if (const std::string why = agent::SetLoopThreadPriority(priority); !why.empty()) {
    std::fprintf(stderr, "agent_loop_bench: %s\n", why.c_str());
    return 1;
  }
  body::BodyContext context;
  context.robot_id = "epuck-bench";
  context.options = {{"spi", "fake"}, {"camera", "fake"}};
  TimedBody body(body::BuiltinBodies().Make("epuck-spi", context));
  NullSink sink;
  agent::AgentIdentity identity;
  identity.robot_id = context.robot_id;
  agent::AgentCore core(identity, {20.0}, sink);
  agent::Mailbox<wire::TrialCommand> commands;
  agent::MonotonicClock clock;
  agent::AgentLoop loop(body, core, commands, clock);
  for (auto action : {wire::TrialAction::kPrepare, wire::TrialAction::kStart}) {
    wire::TrialCommand c;
    c.trial_id = "bench";
    c.action = action;
    c.seq = action == wire::TrialAction::kPrepare ? 1 : 2;
    c.seed = 1;
    c.robot_ids = {context.robot_id};
    commands.Post(c);
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  loop.Run([&] { return std::chrono::steady_clock::now() >= end; });
  const auto& t = body.times_ns();
  std::vector<int64_t> periods;
  for (std::size_t i = 1; i < t.size(); ++i) periods.push_back(t[i] - t[i - 1]);
  if (periods.empty()) {
    std::fprintf(stderr, "agent_loop_bench: the trial never ran\n");
    return 1;
  }
  std::sort(periods.begin(), periods.end());
  auto pct = [&](double q) { return periods[static_cast<std::size_t>(q * (periods.size() - 1))] / 1000; };
  const std::string sched = priority == 0 ? "other" : "fifo" + std::to_string(priority);
  std::printf("agent_loop period_p50_us=%lld period_p99_us=%lld period_max_us=%lld overruns=%u sched=%s\n",
              static_cast<long long>(pct(0.5)), static_cast<long long>(pct(0.99)),
              static_cast<long long>(periods.back() / 1000), loop.overruns(), sched.c_str());
  return 0;
}
