#include "vicon_bridge/stream_stats.h"

#include <gtest/gtest.h>

namespace swarm::vicon {
namespace {

ParsedDatagram Frame(uint32_t frame, size_t objects = 1) {
  ParsedDatagram d;
  d.frame_number = frame;
  d.declared_items = static_cast<uint8_t>(objects);
  d.objects.resize(objects);
  return d;
}

constexpr int64_t kMs = 1'000'000;

TEST(StreamStats, RateGapsAndSplitFrames) {
  StreamStats s;
  int64_t t = 1'000 * kMs;
  for (uint32_t f = 100; f < 200; ++f) {
    if (f == 150 || f == 151) continue;    // two frames lost
    s.OnDatagram(Frame(f), 80, t + (f - 100) * 10 * kMs);
    s.OnDatagram(Frame(f), 80, t + (f - 100) * 10 * kMs + kMs / 10);  // second datagram of the frame
  }
  EXPECT_EQ(s.totals().frames, 98u);
  EXPECT_EQ(s.totals().frame_gaps, 2u);
  EXPECT_EQ(s.totals().datagrams, 196u);
  const StreamWindow w = s.TakeWindow(t + 1000 * kMs);
  EXPECT_NEAR(w.frame_rate_hz, 98.0, 1e-9);
  EXPECT_NEAR(w.jitter_rms_ms, 0.0, 1e-6);  // perfectly periodic, gap normalised per frame
  EXPECT_EQ(w.frame_gaps, 2u);
}

TEST(StreamStats, JitterOfAlternatingIntervals) {
  StreamStats s;
  int64_t t = 0;
  for (uint32_t f = 1; f <= 101; ++f) {
    s.OnDatagram(Frame(f), 80, t);
    t += (f % 2 ? 8 : 12) * kMs;  // 8, 12, 8, 12 ... ms: mean 10, deviation 2
  }
  const StreamWindow w = s.TakeWindow(t);
  EXPECT_NEAR(w.jitter_rms_ms, 2.0, 1e-6);
  EXPECT_NEAR(w.jitter_max_ms, 2.0, 1e-6);
}

TEST(StreamStats, LateDuplicateAndResetFrames) {
  StreamStats s;
  s.OnDatagram(Frame(5000), 80, 0);
  s.OnDatagram(Frame(4999), 80, kMs);   // late
  s.OnDatagram(Frame(3), 80, 2 * kMs);  // Tracker restarted numbering
  s.OnDatagram(Frame(4), 80, 3 * kMs);
  EXPECT_EQ(s.totals().late_datagrams, 1u);
  EXPECT_EQ(s.totals().frame_resets, 1u);
  EXPECT_EQ(s.totals().frame_gaps, 0u);
  EXPECT_EQ(s.totals().frames, 3u);
}

TEST(StreamStats, RejectedDatagramsAndItemDropsCounted) {
  StreamStats s;
  ParsedDatagram bad;
  bad.error = DatagramError::kTruncated;
  s.OnDatagram(bad, 10, 0);
  bad.error = DatagramError::kTooShort;
  s.OnDatagram(bad, 2, 0);
  ParsedDatagram d = Frame(1, 0);
  d.drops.non_finite = 2;
  d.drops.bad_name = 1;
  d.drops.unknown_id = 4;
  s.OnDatagram(d, 100, 0);
  EXPECT_EQ(s.totals().Dropped(), 5u);
  EXPECT_EQ(s.totals().items_unknown_id, 4u);
  EXPECT_EQ(s.totals().empty_datagrams, 1u);
  const std::string line = StreamStats::Format(s.totals(), s.TakeWindow(kMs));
  EXPECT_NE(line.find("truncated=1"), std::string::npos) << line;
  EXPECT_NE(line.find("non_finite=2"), std::string::npos) << line;
}

}  // namespace
}  // namespace swarm::vicon
