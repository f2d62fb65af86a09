#include "robot_agent/agent/queued_sink.h"

#include <condition_variable>
#include <mutex>

#include <gtest/gtest.h>

#include "robot_agent/agent/test_sinks.h"

namespace swarm::agent {
namespace {

// A downstream that blocks until released (a DDS write stuck on a slow reader).
class GatedSink final : public AgentSink {
 public:
  void PublishStatus(const wire::AgentStatus& s) override { Wait(), inner.PublishStatus(s); }
  void PublishTelemetry(const wire::Telemetry& t) override { Wait(), inner.PublishTelemetry(t); }
  void PublishEvent(const wire::RobotEvent& e) override { Wait(), inner.PublishEvent(e); }
  void Open() {
    std::lock_guard lock(mutex);
    open = true;
    cv.notify_all();
  }
  RecordingSink inner;

 private:
  void Wait() {
    std::unique_lock lock(mutex);
    cv.wait(lock, [this] { return open; });
  }
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
};

TEST(QueuedSink, NeverBlocksAndDeliversEveryEventInOrder) {
  GatedSink gated;
  {
    QueuedSink sink(gated, 10);
    for (uint32_t i = 0; i < 5000; ++i) {  // downstream blocked: these must not block
      wire::RobotEvent e;
      e.seq = i;
      sink.PublishEvent(e);
      wire::Telemetry t;
      t.seq = i;
      sink.PublishTelemetry(t);
    }
    sink.PublishStatus({});
    EXPECT_FALSE(sink.Flush(10));  // still gated
    gated.Open();
    EXPECT_TRUE(sink.Flush(5000));
    // Telemetry beyond 10 queued dropped the oldest; the newest survive.
    EXPECT_GE(sink.telemetry_dropped(), 4980u);
  }
  ASSERT_EQ(gated.inner.events.size(), 5000u);
  for (uint32_t i = 0; i < 5000; ++i) ASSERT_EQ(gated.inner.events[i].seq, i);
  ASSERT_FALSE(gated.inner.telemetry.empty());
  EXPECT_EQ(gated.inner.telemetry.back().seq, 4999u);
  EXPECT_EQ(gated.inner.status.size(), 1u);
}

TEST(QueuedSink, DestructorFlushes) {
  RecordingSink inner;
  {
    QueuedSink sink(inner);
    for (uint32_t i = 0; i < 100; ++i) sink.PublishEvent({});
  }
  EXPECT_EQ(inner.events.size(), 100u);
}

}  // namespace
}  // namespace swarm::agent
