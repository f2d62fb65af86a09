// The robot agent's fixed-rate control loop: one iteration per 10 ms tick on
// a monotonic clock with absolute deadlines (deadline_k = t0 + k * 10 ms, so
// lateness never accumulates into drift; a late tick is caught up by running
// the next ones without sleeping). An overrun is a tick whose work ended
// after the next tick's deadline. A body with paces_loop() is not slept for:
// its Exchange() blocks, and trial time is ticks x 10 ms.
//
// Each iteration: trial commands from the mailbox go to AgentCore (START
// rewinds the body, STOP stops its motors); while a trial runs, the previous
// command goes to Body::Exchange() and the frame to AgentCore::Tick().
// Mixed trials: with a VirtualIrMixer and a body that is not simulated
// (MixesVirtualIr), the frame's IR is the hardware's combined with the latest
// sim/virtual_ir reading for this robot (virtual_ir_mixer.h) before the
// controller and the telemetry see it.
// Failures stop the motors and latch FAULT: an exception from the body or the
// controller, or the loop falling more than max_late_ns behind (the robot
// would be driving blind).
#pragma once

#include <cstdint>
#include <functional>

#include "idl/wire_types.h"
#include "robot_agent/agent/agent_core.h"
#include "robot_agent/agent/mailbox.h"
#include "robot_agent/agent/virtual_ir_mixer.h"
#include "robot_agent/body/body.h"

namespace swarm::agent {

// Monotonic time, ns, and sleeping until an absolute time on it.
class Clock {
 public:
  virtual ~Clock() = default;
  // Now, ns from the clock's own origin (only differences mean anything).
  virtual int64_t NowNs() = 0;
  // Returns once NowNs() >= t_ns (at once if that has passed); a signal does
  // not cut the sleep short.
  virtual void SleepUntilNs(int64_t t_ns) = 0;
};

// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME).
class MonotonicClock final : public Clock {
 public:
  int64_t NowNs() override;
  void SleepUntilNs(int64_t t_ns) override;
};

struct AgentLoopOptions {
  int64_t period_ns = 10'000'000;      // the thesis's tick
  int64_t max_late_ns = 250'000'000;   // behind by more than this: FAULT
};

// Whether a body's IR readings get sim/virtual_ir added: only a body that is
// not simulated. A sim body's world already holds every sim robot (and the
// real ones, from mocap), so adding virtual IR would count them twice.
bool MixesVirtualIr(const body::Body& body);

class AgentLoop {
 public:
  // `virtual_ir` (may be null; must outlive the loop): mixed-trial IR, used
  // only if MixesVirtualIr(body). Its times are on `clock`.
  AgentLoop(body::Body& body, AgentCore& core, Mailbox<wire::TrialCommand>& commands, Clock& clock,
            AgentLoopOptions options = {}, const VirtualIrMixer* virtual_ir = nullptr);

  // Iterates until `stop_requested()` (polled once per tick; a signal in the
  // executable). Then stops the motors and ends a running trial. Returns 0,
  // or 1 if the agent faulted.
  int Run(const std::function<bool()>& stop_requested);
  // One iteration without waiting for its deadline (tests; Run uses it).
  void Iterate();

  uint32_t overruns() const { return overruns_; }
  uint64_t iterations() const { return iteration_; }
  uint64_t trial_ticks() const { return trial_ticks_; }

 private:
  void Fail(const std::string& message);
  int64_t TrialTimeNs();

  body::Body& body_;
  AgentCore& core_;
  Mailbox<wire::TrialCommand>& commands_;
  Clock& clock_;
  AgentLoopOptions options_;
  const VirtualIrMixer* virtual_ir_;  // null: hardware IR only
  controller::WheelCommand command_;
  int64_t t0_ns_ = 0;            // loop start (deadline origin)
  int64_t trial_start_ns_ = 0;   // clock time of START
  uint64_t iteration_ = 0;
  uint64_t trial_ticks_ = 0;
  uint32_t overruns_ = 0;
};

}  // namespace swarm::agent
