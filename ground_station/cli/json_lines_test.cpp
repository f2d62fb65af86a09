#include "ground_station/cli/json_lines.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

namespace swarm::cli {
namespace {

using common::testing::MissingParts;

TEST(JsonLines, TelemetryHasIdlFieldNamesAndEnumNames) {
  wire::Telemetry t;
  t.robot_id = "r\"1";
  t.seq = 5;
  t.pose = {0.5, -0.25, 1.0};
  t.fsm_state = wire::FsmState::kRepelTurn;
  t.ir[2] = 300;
  const std::string j = ToJson(t, 42);
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j.back(), '}');
  EXPECT_EQ(j.find('\n'), std::string::npos);
  EXPECT_EQ(MissingParts(j, {"\"topic\":\"swarm/telemetry\"", "\"robot_id\":\"r\\\"1\"",
                             "\"pose\":{\"x_m\":0.5,\"y_m\":-0.25,\"yaw_rad\":1}", "\"fsm_state\":\"REPEL_TURN\"",
                             "\"ir\":[0,0,300,0,0,0,0,0]", "\"recv_ns\":42"}),
            "")
      << j;
}

TEST(JsonLines, CommandCarriesParamsAndRobotIds) {
  wire::TrialCommand c;
  c.trial_id = "t";
  c.action = wire::TrialAction::kStart;
  c.robot_ids = {"a", "b"};
  const std::string j = ToJson(c, 1);
  EXPECT_EQ(MissingParts(j, {"\"action\":\"START\"", "\"robot_ids\":[\"a\",\"b\"]", "\"params\":{\"rho\":0.97"}), "")
      << j;
}

TEST(JsonLines, MocapAndEventsAndStatus) {
  wire::MocapPose m;
  m.subject = "s";
  m.occluded = true;
  EXPECT_NE(ToJson(m, 0).find("\"occluded\":true"), std::string::npos);
  wire::RobotEvent e;
  e.kind = wire::EventKind::kAgentLost;
  EXPECT_NE(ToJson(e, 0).find("\"kind\":\"AGENT_LOST\""), std::string::npos);
  wire::AgentStatus s;
  s.state = wire::AgentState::kFault;
  s.instance_id = 0x7000'0000'0000'0001ULL;
  EXPECT_NE(ToJson(s, 0).find("\"state\":\"FAULT\""), std::string::npos);
  EXPECT_NE(ToJson(s, 0).find("\"instance_id\":8070450532247928833"), std::string::npos) << ToJson(s, 0);
}

}  // namespace
}  // namespace swarm::cli
