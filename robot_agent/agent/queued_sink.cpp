#include "robot_agent/agent/queued_sink.h"

#include <chrono>

namespace swarm::agent {

QueuedSink::QueuedSink(AgentSink& downstream, size_t max_telemetry_queued)
    : downstream_(downstream), max_telemetry_queued_(max_telemetry_queued), worker_([this] { Work(); }) {}

QueuedSink::~QueuedSink() {
  Flush(2000);
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void QueuedSink::PublishStatus(const wire::AgentStatus& status) { Push(status); }
void QueuedSink::PublishEvent(const wire::RobotEvent& event) { Push(event); }

void QueuedSink::PublishTelemetry(const wire::Telemetry& telemetry) {
  {
    std::lock_guard lock(mutex_);
    if (telemetry_queued_ >= max_telemetry_queued_) {
      for (auto it = queue_.begin(); it != queue_.end(); ++it) {
        if (std::holds_alternative<wire::Telemetry>(*it)) {
          queue_.erase(it);
          --telemetry_queued_;
          ++telemetry_dropped_;
          break;
        }
      }
    }
    queue_.emplace_back(telemetry);
    ++telemetry_queued_;
  }
  wake_.notify_one();
}

void QueuedSink::Push(Sample sample) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(sample));
  }
  wake_.notify_one();
}

void QueuedSink::Work() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return quit_ || !queue_.empty(); });
    if (queue_.empty()) {
      if (quit_) return;
      continue;
    }
    Sample sample = std::move(queue_.front());
    queue_.pop_front();
    if (std::holds_alternative<wire::Telemetry>(sample)) --telemetry_queued_;
    busy_ = true;
    lock.unlock();
    if (const auto* s = std::get_if<wire::AgentStatus>(&sample)) downstream_.PublishStatus(*s);
    else if (const auto* t = std::get_if<wire::Telemetry>(&sample)) downstream_.PublishTelemetry(*t);
    else downstream_.PublishEvent(std::get<wire::RobotEvent>(sample));
    lock.lock();
    busy_ = false;
    if (queue_.empty()) drained_.notify_all();
  }
}

bool QueuedSink::Flush(int timeout_ms) {
  std::unique_lock lock(mutex_);
  return drained_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [this] { return queue_.empty() && !busy_; });
}

uint64_t QueuedSink::telemetry_dropped() const {
  std::lock_guard lock(mutex_);
  return telemetry_dropped_;
}

}  // namespace swarm::agent
