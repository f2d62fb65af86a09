#include "ground_station/recorder/recorder.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "common/clock.h"
#include "ground_station/log/log_reader.h"
#include "common/test_util.h"
#include "ground_station/log/log_test_util.h"

namespace swarm::recorder {
namespace {

using log::testing::MakeMocap;
using log::testing::MakeTelemetry;
using log::testing::TempLog;

template <typename F>
bool Eventually(F f) {
  return common::testing::PollUntil(f, std::chrono::seconds(10));
}

// Cyclone DDS publishers and a Fast DDS recorder: the log holds every
// reliable sample and the best-effort ones sent after matching, with both times.
TEST(Recorder, RecordsEveryTopicAcrossVendorsWithBothTimes) {
  TempLog tmp("recorder");
  log::LogWriter writer({tmp.path()});
  auto gs = dds::Participant::Create({dds::Vendor::kFastDds, 87, "gs", ""});
  auto agent = dds::Participant::Create({dds::Vendor::kCycloneDds, 87, "agent", ""});
  // Status on a Fast DDS agent: unregistering is reported within a vendor
  // (swarm_dds tests it per vendor); samples cross vendors.
  auto fast_agent = dds::Participant::Create({dds::Vendor::kFastDds, 87, "agent2", ""});
  std::atomic<int> statuses{0}, lost{0};
  RecorderObservers obs;
  obs.on_status = [&](const wire::AgentStatus&, const dds::SampleInfo&) { ++statuses; };
  obs.on_agent_lost = [&](const std::string&) { ++lost; };
  auto rec = std::make_unique<Recorder>(*gs, &writer, obs);
  rec->LogAgentLoss(common::RealtimeNowNs());
  {
    dds::Writer<wire::Telemetry> telemetry(*agent);
    dds::Writer<wire::MocapPose> mocap(*agent);
    dds::Writer<wire::RobotEvent> events(*agent);
    dds::Writer<wire::TrialCommand> trial(*agent);
    auto status = std::make_unique<dds::Writer<wire::AgentStatus>>(*fast_agent);
    ASSERT_TRUE(Eventually([&] { return telemetry.MatchedReaders() > 0 && mocap.MatchedReaders() > 0 &&
                                        events.MatchedReaders() > 0 && status->MatchedReaders() > 0; }));
    wire::AgentStatus s;
    s.robot_id = "r1";
    s.dds_vendor = "cyclonedds";
    s.host = "h";
    status->Write(s);
    for (uint32_t i = 0; i < 50; ++i) {
      wire::RobotEvent e;
      e.robot_id = "r1";
      e.seq = i;
      events.Write(e);
    }
    wire::TrialCommand c;
    c.trial_id = "t";
    trial.Write(c);
    for (uint32_t i = 0; i < 20; ++i) {
      telemetry.Write(MakeTelemetry("r1", i));
      mocap.Write(MakeMocap("r1", i));
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(Eventually([&] { return statuses.load() > 0; }));
    status->Unregister(s);  // the agent leaves: an AGENT_LOST row
    ASSERT_TRUE(Eventually([&] { return lost.load() > 0; }));
    writer.Flush();
    log::LogReader reader(tmp.path());
    ASSERT_TRUE(Eventually([&] {
      writer.Flush();
      return reader.Count("events") >= 51 && reader.Count("telemetry") >= 15 && reader.Count("mocap") >= 15;
    }));
  }
  rec.reset();
  writer.Close();
  log::LogReader reader(tmp.path());
  EXPECT_EQ(reader.Count("status"), 1);
  EXPECT_EQ(reader.Count("commands"), 1);
  const auto events = reader.EventsSince(0).rows;
  size_t controller_events = 0, lost_events = 0;
  for (const auto& e : events) {
    if (e.kind == wire::EventKind::kAgentLost) ++lost_events;
    else ++controller_events;
  }
  EXPECT_EQ(controller_events, 50u);  // reliable: none lost
  EXPECT_EQ(lost_events, 1u);
  const auto odom = reader.OdomSince(0).rows;
  ASSERT_FALSE(odom.empty());
  EXPECT_GT(odom[0].recv_ns, 1'600'000'000'000'000'000LL);  // recorder wall clock
  const auto agents = reader.Agents();
  ASSERT_EQ(agents.size(), 1u);
  EXPECT_EQ(agents[0].state, "LOST");
  EXPECT_EQ(agents[0].info.dds_vendor, "cyclonedds");
}

wire::RobotEvent Event(const std::string& robot, const std::string& trial, uint32_t seq, wire::EventKind kind) {
  return {.robot_id = robot, .trial_id = trial, .seq = seq, .kind = kind};
}

// A recorder that starts after a robot's first events (transient-local) gets
// each of them once, although a second writer sends the same events again
// (as a writer does to a reader that matches it anew after a partition); an
// earlier trial's events stay out of this trial's log; DrainEvents returns
// once the TRIAL_STOP is in and names a robot whose TRIAL_STOP never came.
// Both vendors write, Fast DDS records (domain 120).
TEST(Recorder, LateRecorderLogsEachEventOnceAndDrainsToTrialStop) {
  TempLog tmp("recorder_dedup");
  log::LogWriter writer({tmp.path()});
  auto agent = dds::Participant::Create({dds::Vendor::kCycloneDds, 120, "agent", ""});
  auto again = dds::Participant::Create({dds::Vendor::kFastDds, 120, "again", ""});
  dds::Writer<wire::RobotEvent> events(*agent);
  ASSERT_TRUE(events.Write(Event("r1", "old", 0, wire::EventKind::kTrialStop)));
  for (uint32_t i = 0; i < 30; ++i) ASSERT_TRUE(events.Write(Event("r1", "t", i, wire::EventKind::kPointStored)));
  auto gs = dds::Participant::Create({dds::Vendor::kFastDds, 120, "gs", ""});
  std::atomic<int> observed{0};
  RecorderObservers obs;
  obs.on_event = [&](const wire::RobotEvent&, const dds::SampleInfo&) { ++observed; };
  RecorderOptions options;
  options.trial_id = "t";
  Recorder rec(*gs, &writer, obs, options);
  ASSERT_TRUE(Eventually([&] { return observed.load() >= 30; })) << observed.load();
  {
    dds::Writer<wire::RobotEvent> repeat(*again);
    for (uint32_t i = 0; i < 30; ++i) ASSERT_TRUE(repeat.Write(Event("r1", "t", i, wire::EventKind::kPointStored)));
    ASSERT_TRUE(repeat.Write(Event("r1", "t", 30, wire::EventKind::kTrialStop)));
    const auto missing = rec.DrainEvents("t", {"r1", "r2"}, std::chrono::seconds(20));
    EXPECT_EQ(missing, std::vector<std::string>{"r2"});
    EXPECT_TRUE(rec.events().HasTrialStop("r1", "t"));
  }
  EXPECT_EQ(observed.load(), 31);
  writer.Flush();
  log::LogReader reader(tmp.path());
  const auto rows = reader.EventsSince(0).rows;
  ASSERT_EQ(rows.size(), 31u);
  for (uint32_t i = 0; i < 31; ++i) {
    EXPECT_EQ(rows[i].seq, i);
    EXPECT_EQ(rows[i].kind, i < 30 ? wire::EventKind::kPointStored : wire::EventKind::kTrialStop);  // not "old"'s
  }
  EXPECT_GE(rec.events().repeats(), 30);
}

}  // namespace
}  // namespace swarm::recorder
