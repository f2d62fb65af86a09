#include "ground_station/recorder/recorder.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "ground_station/log/log_reader.h"
#include "ground_station/log/log_test_util.h"

namespace swarm::recorder {
namespace {

using log::testing::MakeMocap;
using log::testing::MakeTelemetry;
using log::testing::TempLog;

template <typename F>
bool Eventually(F f, double timeout_s = 10.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return f();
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
  rec->LogAgentLoss(RecorderNowNs());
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

}  // namespace
}  // namespace swarm::recorder
