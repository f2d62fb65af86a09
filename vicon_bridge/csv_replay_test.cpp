#include "vicon_bridge/csv_replay.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

namespace swarm::vicon {
namespace {

CsvRecording Recording(double rate, std::vector<uint64_t> frames) {
  CsvRecording r;
  r.frame_rate_hz = rate;
  r.subjects = {"a"};
  for (uint64_t f : frames) {
    CsvFrame frame;
    frame.frame_number = f;
    r.frames.push_back(frame);
  }
  return r;
}

// A fake clock: sleep_until jumps time forward; every sleep is recorded.
struct FakeClock {
  int64_t now = 1'000'000'000;
  std::vector<int64_t> sleeps;
  ReplayClock Clock() {
    return ReplayClock{[this] { return now; },
                       [this](int64_t until) {
                         sleeps.push_back(until);
                         if (until > now) now = until;
                       }};
  }
};

TEST(CsvReplay, OriginalTimingOnFakeClock) {
  FakeClock fake;
  const CsvRecording r = Recording(100.0, {10, 11, 12, 15});  // frames 13 and 14 missing in the file
  std::vector<int64_t> delivered;
  const int64_t start = fake.now;
  const ReplayResult result =
      ReplayCsv(r, ReplayOptions{}, fake.Clock(), [&](const CsvFrame&) { delivered.push_back(fake.now - start); });
  EXPECT_EQ(result.frames_played, 4u);
  EXPECT_EQ(delivered, (std::vector<int64_t>{0, 10'000'000, 20'000'000, 50'000'000}));
  EXPECT_EQ(result.max_lateness_ns, 0);
}

TEST(CsvReplay, SpeedFactor) {
  FakeClock fake;
  const CsvRecording r = Recording(50.0, {0, 1, 2});
  std::vector<int64_t> delivered;
  const int64_t start = fake.now;
  ReplayCsv(r, ParseReplaySpeed("4"), fake.Clock(), [&](const CsvFrame&) { delivered.push_back(fake.now - start); });
  EXPECT_EQ(delivered, (std::vector<int64_t>{0, 5'000'000, 10'000'000}));  // 20 ms / 4
}

TEST(CsvReplay, LongGapsSleepInSlicesAndScheduleIsAbsolute) {
  FakeClock fake;
  const CsvRecording r = Recording(1.0, {0, 1});  // 1 s apart
  ReplayCsv(r, ReplayOptions{}, fake.Clock(), [](const CsvFrame&) {});
  EXPECT_EQ(fake.sleeps.size(), 10u);  // 100 ms slices
  // An overslept frame does not delay the next one's due time.
  FakeClock late;
  ReplayClock clock = late.Clock();
  clock.sleep_until = [&](int64_t until) { late.now = until + 3'000'000; };  // always 3 ms late
  std::vector<int64_t> delivered;
  const int64_t start = late.now;
  const ReplayResult result = ReplayCsv(Recording(100.0, {0, 1, 2, 3}), ReplayOptions{}, clock,
                                        [&](const CsvFrame&) { delivered.push_back(late.now - start); });
  EXPECT_EQ(delivered, (std::vector<int64_t>{0, 13'000'000, 23'000'000, 33'000'000}));
  EXPECT_EQ(result.max_lateness_ns, 3'000'000);
}

TEST(CsvReplay, MaxSpeedNeverSleeps) {
  FakeClock fake;
  const ReplayResult result =
      ReplayCsv(Recording(100.0, {0, 100, 200}), ParseReplaySpeed("max"), fake.Clock(), [](const CsvFrame&) {});
  EXPECT_EQ(result.frames_played, 3u);
  EXPECT_TRUE(fake.sleeps.empty());
}

TEST(CsvReplay, StopFlagEndsEarly) {
  FakeClock fake;
  std::atomic<bool> stop{false};
  int n = 0;
  const ReplayResult result = ReplayCsv(
      Recording(100.0, {0, 1, 2, 3}), ReplayOptions{}, fake.Clock(),
      [&](const CsvFrame&) {
        if (++n == 2) stop = true;
      },
      [&] { return stop.load(); });
  EXPECT_EQ(result.frames_played, 2u);
  EXPECT_TRUE(result.stopped);
}

TEST(CsvReplay, SpeedParsing) {
  EXPECT_DOUBLE_EQ(ParseReplaySpeed("0.5").speed, 0.5);
  EXPECT_TRUE(ParseReplaySpeed("max").as_fast_as_possible);
  EXPECT_THROW(ParseReplaySpeed("0"), std::invalid_argument);
  EXPECT_THROW(ParseReplaySpeed("-1"), std::invalid_argument);
  EXPECT_THROW(ParseReplaySpeed("2x"), std::invalid_argument);
  EXPECT_THROW(ParseReplaySpeed(""), std::invalid_argument);
}

// One check on the real clock, with a tolerance generous enough for a loaded
// 2-core CI machine: 21 frames at 100 Hz take 200 ms, never less.
TEST(CsvReplay, RealClockTakesAtLeastTheRecordedTime) {
  std::vector<uint64_t> frames;
  for (uint64_t f = 0; f <= 20; ++f) frames.push_back(f);
  const auto t0 = std::chrono::steady_clock::now();
  ReplayCsv(Recording(100.0, frames), ReplayOptions{}, SteadyReplayClock(), [](const CsvFrame&) {});
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(elapsed_s, 0.200);
  EXPECT_LT(elapsed_s, 2.0);
}

}  // namespace
}  // namespace swarm::vicon
