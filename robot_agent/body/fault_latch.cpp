#include "robot_agent/body/fault_latch.h"

#include <stdexcept>

namespace swarm::body {

std::string FaultLatch::Enter(const std::string& why) {
  faulted_ = true;
  last_fault_ = why;
  ticks_since_probe_ = 0;
  good_probes_ = 0;
  return body_ + ": " + why + " (motors stop requested; probing every " +
         std::to_string(policy_.retry_interval_ticks) + " ticks)";
}

void FaultLatch::AwaitProbe() {
  if (++ticks_since_probe_ < policy_.retry_interval_ticks) {
    throw std::runtime_error(body_ + ": faulted (" + last_fault_ + ")");
  }
  ticks_since_probe_ = 0;
}

void FaultLatch::ProbeFailed(const std::string& why) {
  good_probes_ = 0;
  last_fault_ = why;
  throw std::runtime_error(body_ + ": still faulted: " + why);
}

void FaultLatch::ProbeSucceeded() {
  if (++good_probes_ < policy_.recover_after_ok) {
    throw std::runtime_error(body_ + ": recovering (" + std::to_string(good_probes_) + "/" +
                             std::to_string(policy_.recover_after_ok) + " good probes)");
  }
  faulted_ = false;
  good_probes_ = 0;
}

}  // namespace swarm::body
