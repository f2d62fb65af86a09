// Test-only: collects what a robot_agent process publishes, for the end-to-end
// tests (agent_e2e_test.cpp, agent_mixed_cli_e2e_test.cpp).
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "swarm_dds/participant.h"

namespace swarm::agent::testing {

struct Observer {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<wire::AgentStatus> status;
  std::vector<wire::Telemetry> telemetry;
  std::vector<wire::RobotEvent> events;

  template <typename Pred>
  bool WaitFor(Pred pred, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, timeout, [&] { return pred(); });
  }
  bool LastState(wire::AgentState s) { return !status.empty() && status.back().state == s; }
};

// Reader callbacks appending each sample to `o.*field` and waking waiters.
template <typename T>
dds::ReaderCallbacks<T> Collect(Observer& o, std::vector<T> Observer::*field) {
  dds::ReaderCallbacks<T> cb;
  cb.on_sample = [&o, field](const T& sample, const dds::SampleInfo&) {
    std::lock_guard lock(o.mutex);
    (o.*field).push_back(sample);
    o.changed.notify_all();
  };
  return cb;
}

}  // namespace swarm::agent::testing
