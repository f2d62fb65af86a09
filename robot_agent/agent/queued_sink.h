// An AgentSink that never blocks the control loop: samples are queued and a
// worker thread hands them to the downstream sink (the DDS writers). Events
// and status are never dropped; telemetry beyond `max_telemetry_queued`
// waiting samples drops the oldest (counted), because a newer pose
// supersedes an older one while an event does not.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <variant>

#include "robot_agent/agent/agent_sink.h"

namespace swarm::agent {

class QueuedSink final : public AgentSink {
 public:
  explicit QueuedSink(AgentSink& downstream, size_t max_telemetry_queued = 200);
  ~QueuedSink() override;  // flushes, then joins the worker

  void PublishStatus(const wire::AgentStatus& status) override;
  void PublishTelemetry(const wire::Telemetry& telemetry) override;
  void PublishEvent(const wire::RobotEvent& event) override;

  // Waits until everything queued so far has been handed downstream, or
  // until timeout_ms. Returns true if the queue drained.
  bool Flush(int timeout_ms);
  uint64_t telemetry_dropped() const;

 private:
  using Sample = std::variant<wire::AgentStatus, wire::Telemetry, wire::RobotEvent>;
  void Push(Sample sample);
  void Work();

  AgentSink& downstream_;
  size_t max_telemetry_queued_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable drained_;
  std::deque<Sample> queue_;
  size_t telemetry_queued_ = 0;
  uint64_t telemetry_dropped_ = 0;
  bool busy_ = false;
  bool quit_ = false;
  std::thread worker_;
};

}  // namespace swarm::agent
