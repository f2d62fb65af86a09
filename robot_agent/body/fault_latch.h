// FaultLatch: what a hardware body does after an exchange with its board
// fails, shared by `epuck-spi` and `pipuck` (FaultPolicy, README_hardware.md).
//
// A failed exchange latches the fault; from then on each Exchange() throws
// (the agent loop stops the motors and reports FAULT) and every
// retry_interval_ticks-th call probes the board with a zero-speed exchange;
// recover_after_ok good probes in a row release the latch. The messages start
// with the body's name.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "robot_agent/body/bus_error.h"

namespace swarm::body {

// What the body does when an exchange fails (see README_hardware.md).
struct FaultPolicy {
  int retry_interval_ticks = 10;  // while faulted, probe the bus once every N Exchange() calls (10 = 100 ms)
  int recover_after_ok = 3;       // consecutive good probes before the body reports frames again
};

class FaultLatch {
 public:
  FaultLatch(std::string body_name, const FaultPolicy& policy) : body_(std::move(body_name)), policy_(policy) {}

  bool faulted() const { return faulted_; }
  const std::string& last_fault() const { return last_fault_; }

  // Latches the fault `why`; returns the message for the caller to throw once
  // it has tried to stop the motors.
  std::string Enter(const std::string& why);
  // While latched, at each Exchange(): throws std::runtime_error unless a
  // probe is due now; then runs `probe()` (the zero-speed exchange, which
  // throws BusError when it fails: counted in `faults`) and throws until
  // recover_after_ok probes in a row have succeeded, then releases the latch.
  template <typename Probe>
  void Retry(Probe probe, uint64_t& faults) {
    AwaitProbe();
    try {
      probe();
    } catch (const BusError& e) {
      ++faults;
      ProbeFailed(e.what());
    }
    ProbeSucceeded();
  }

 private:
  void AwaitProbe();
  [[noreturn]] void ProbeFailed(const std::string& why);
  void ProbeSucceeded();

  std::string body_;
  FaultPolicy policy_;
  bool faulted_ = false;
  int ticks_since_probe_ = 0;
  int good_probes_ = 0;
  std::string last_fault_;
};

}  // namespace swarm::body
