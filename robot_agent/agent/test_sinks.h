// Test helpers: a sink that records what the agent published.
#pragma once

#include <mutex>
#include <vector>

#include "robot_agent/agent/agent_sink.h"

namespace swarm::agent {

class RecordingSink final : public AgentSink {
 public:
  void PublishStatus(const wire::AgentStatus& s) override {
    std::lock_guard lock(mutex);
    status.push_back(s);
  }
  void PublishTelemetry(const wire::Telemetry& t) override {
    std::lock_guard lock(mutex);
    telemetry.push_back(t);
  }
  void PublishEvent(const wire::RobotEvent& e) override {
    std::lock_guard lock(mutex);
    events.push_back(e);
  }
  std::mutex mutex;
  std::vector<wire::AgentStatus> status;
  std::vector<wire::Telemetry> telemetry;
  std::vector<wire::RobotEvent> events;
};

inline wire::TrialCommand Command(const std::string& trial, wire::TrialAction action, uint32_t seq,
                                  std::vector<std::string> robots = {"epuck-11"}) {
  wire::TrialCommand c;
  c.trial_id = trial;
  c.action = action;
  c.seq = seq;
  c.robot_ids = std::move(robots);
  c.seed = 42;
  return c;
}

}  // namespace swarm::agent
