#include "vicon_bridge/bridge.h"


#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "common/clock.h"
#include "vicon_bridge/test_bytes.h"
#include "vicon_bridge/test_udp.h"

namespace swarm::vicon {
namespace {

using testing::Bytes;
using testing::SendToLoopback;


UdpBridgeOptions LoopbackOptions() {
  UdpBridgeOptions options;
  options.udp.bind_address = "127.0.0.1";
  options.udp.port = 0;
  options.poses.frame_rate_hz = 100.0;
  return options;
}

TEST(UdpBridge, LoopbackDatagramsToSamples) {
  std::vector<wire::MocapPose> got;
  SubjectMap map;
  map.AddEntry("epuck11=epuck-11");
  map.AddEntry("epuck12=epuck-12");
  UdpBridge bridge(LoopbackOptions(), map, [&](const wire::MocapPose& p) { got.push_back(p); });

  Bytes a, b, c, junk;
  a.U32(500).U8(2).Object("epuck11", 1000, 2000, 30, 0, 0, 0.25).Object("wand", 1, 1, 1, 0, 0, 0);
  b.U32(500).U8(1).Object("epuck12", 0, 0, 0, 0, 0, 0);  // occluded (all zero), frame split
  junk.U32(501).U8(3).Object("epuck11", 1, 1, 1, 0, 0, 0);  // declares 3, has 1: rejected
  c.U32(503).U8(1).Object("epuck11", 1001, 2001, 30, 0, 0, 0.25);  // epuck12 absent
  for (const auto* d : {&a, &b, &junk, &c}) {
    ASSERT_TRUE(SendToLoopback(bridge.port(), d->bytes()));
    ASSERT_TRUE(bridge.PollOnce(2000));
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].subject, "epuck-11");
  EXPECT_DOUBLE_EQ(got[0].x_m, 1.0);
  EXPECT_EQ(got[0].t_ns, 5'000'000'000);
  EXPECT_NEAR(std::atan2(2 * got[0].qz * got[0].qw, 1 - 2 * got[0].qz * got[0].qz), 0.25, 1e-12);
  EXPECT_EQ(got[1].subject, "epuck-12");
  EXPECT_TRUE(got[1].occluded);
  EXPECT_EQ(got[2].frame, 503u);
  EXPECT_EQ(bridge.stats().totals().rejected_truncated, 1u);
  EXPECT_EQ(bridge.stats().totals().frame_gaps, 2u);  // 501 (rejected) and 502 never arrived intact
  const std::string summary = bridge.SummaryLine(common::RealtimeNowNs());
  EXPECT_NE(summary.find("filtered=1"), std::string::npos) << summary;
}

TEST(UdpBridge, RunStopsOnFlagAndReportsFinalStats) {
  std::vector<std::string> lines;
  UdpBridge bridge(LoopbackOptions(), {}, [](const wire::MocapPose&) {},
                   [&](const std::string& line) { lines.push_back(line); });
  std::atomic<bool> stop{false};
  std::thread runner([&] { bridge.Run([&] { return stop.load(); }); });
  Bytes d;
  d.U32(1).U8(1).Object("x", 1, 2, 3, 0, 0, 0);
  ASSERT_TRUE(SendToLoopback(bridge.port(), d.bytes()));
  while (bridge.stats().totals().datagrams == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  stop = true;
  runner.join();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("final ", 0), 0u);
  EXPECT_NE(lines.back().find("datagrams=1"), std::string::npos) << lines.back();
}

TEST(CsvBridge, ReplayPublishesOccludedFromEmptyCells) {
  const CsvRecording r = ParseViconCsv(
      "Objects\n100\n,,Global Angle A,,,Global Position A,,\nFrame,Sub Frame,RX,RY,RZ,TX,TY,TZ\n"
      ",,rad,rad,rad,mm,mm,mm\n1,0,0,0,0.5,100,200,10\n2,0,,,,,,\n",
      "r.csv");
  std::vector<wire::MocapPose> got;
  const CsvBridgeResult result = ReplayCsvToSink(r, ParseReplaySpeed("max"), SteadyReplayClock(), {},
                                                 [&](const wire::MocapPose& p) { got.push_back(p); });
  ASSERT_EQ(got.size(), 2u);
  EXPECT_DOUBLE_EQ(got[0].y_m, 0.2);
  EXPECT_EQ(got[0].t_ns, 10'000'000);
  EXPECT_TRUE(got[1].occluded);
  EXPECT_TRUE(std::isnan(got[1].x_m));
  EXPECT_EQ(result.counts.occluded_flagged, 1u);
}

}  // namespace
}  // namespace swarm::vicon
