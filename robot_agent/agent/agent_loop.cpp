#include "robot_agent/agent/agent_loop.h"

#include <time.h>

#include <cerrno>
#include <exception>
#include <string>

#include "common/clock.h"

namespace swarm::agent {

int64_t MonotonicClock::NowNs() { return common::MonotonicNowNs(); }

void MonotonicClock::SleepUntilNs(int64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

bool MixesVirtualIr(const body::Body& body) { return !body.simulated(); }

AgentLoop::AgentLoop(body::Body& body, AgentCore& core, Mailbox<wire::TrialCommand>& commands, Clock& clock,
                     AgentLoopOptions options, const VirtualIrMixer* virtual_ir)
    : body_(body),
      core_(core),
      commands_(commands),
      clock_(clock),
      options_(options),
      virtual_ir_(virtual_ir != nullptr && MixesVirtualIr(body) ? virtual_ir : nullptr) {}

int64_t AgentLoop::TrialTimeNs() {
  if (body_.paces_loop()) return static_cast<int64_t>(trial_ticks_) * options_.period_ns;
  return clock_.NowNs() - trial_start_ns_;
}

void AgentLoop::Fail(const std::string& message) {
  body_.Stop();
  command_ = {};
  core_.Fault(message, TrialTimeNs());
}

void AgentLoop::Iterate() {
  ++iteration_;
  for (const wire::TrialCommand& c : commands_.Drain()) {
    switch (core_.HandleCommand(c)) {
      case AgentCore::BodyAction::kStartTrial:
        body_.OnTrialStart();
        command_ = {};
        trial_ticks_ = 0;
        trial_start_ns_ = clock_.NowNs();
        break;
      case AgentCore::BodyAction::kStopMotors:
        body_.Stop();
        command_ = {};
        break;
      case AgentCore::BodyAction::kNone:
        break;
    }
  }
  if (!core_.running()) return;
  try {
    controller::SensorFrame frame = body_.Exchange(command_);
    if (virtual_ir_ != nullptr) frame.ir = virtual_ir_->Apply(frame.ir, clock_.NowNs());
    ++trial_ticks_;
    // The first tick of a trial is at t = 0 (its START).
    const int64_t t_ns = body_.paces_loop() ? static_cast<int64_t>(trial_ticks_ - 1) * options_.period_ns
                                            : clock_.NowNs() - trial_start_ns_;
    command_ = core_.Tick(frame, t_ns, overruns_);
    if (!core_.running()) {  // the trial ended by itself (duration)
      body_.Stop();
      command_ = {};
    }
  } catch (const std::exception& e) {
    Fail(std::string(body_.name()) + " body / controller failed: " + e.what());
  }
}

int AgentLoop::Run(const std::function<bool()>& stop_requested) {
  t0_ns_ = clock_.NowNs();
  uint64_t k = 0;
  while (!stop_requested()) {
    const bool pacing = body_.paces_loop() && core_.running();
    if (!pacing) {
      const int64_t deadline = t0_ns_ + static_cast<int64_t>(k) * options_.period_ns;
      const int64_t now = clock_.NowNs();
      if (now < deadline) {
        clock_.SleepUntilNs(deadline);
      } else if (now - deadline > options_.max_late_ns) {
        if (core_.running()) {
          Fail("control loop stalled: " + std::to_string((now - deadline) / 1'000'000) + " ms behind its 10 ms deadlines");
        }
        // Re-anchor the deadlines: being idle (or faulted) late is harmless.
        t0_ns_ = now - static_cast<int64_t>(k) * options_.period_ns;
      }
    }
    Iterate();
    if (!pacing) {
      const int64_t next_deadline = t0_ns_ + static_cast<int64_t>(k + 1) * options_.period_ns;
      if (core_.running() && clock_.NowNs() > next_deadline) ++overruns_;
    }
    ++k;
  }
  body_.Stop();
  core_.Shutdown(core_.running() ? TrialTimeNs() : 0);
  return core_.fault_latched() ? 1 : 0;
}

}  // namespace swarm::agent
