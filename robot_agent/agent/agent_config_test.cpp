#include "robot_agent/agent/agent_config.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "common/test_util.h"

namespace swarm::agent {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Error(const std::string& path) {
  return common::testing::WhatOf<std::invalid_argument>([&] { LoadAgentConfig(path); });
}

TEST(AgentConfig, ReadsTheAgentSectionAndIgnoresTheBodysSections) {
  const std::string path = Write("agent_ok.yaml",
                                 "spi:\n  device: /dev/spidev1.0\nagent:\n  telemetry_rate_hz: 50\n"
                                 "  mocap_subject: epuck11\n  max_late_ms: 100\n  loop_priority: 50\n");
  const AgentConfig c = LoadAgentConfig(path);
  EXPECT_EQ(c.telemetry_rate_hz, 50.0);
  EXPECT_EQ(c.mocap_subject, "epuck11");
  EXPECT_EQ(c.max_late_ms, 100.0);
  EXPECT_EQ(c.loop_priority, 50);
  EXPECT_EQ(LoadAgentConfig(Write("agent_none.yaml", "replay:\n  script: x\n")).telemetry_rate_hz, 20.0);
}

TEST(AgentConfig, ErrorsNameFileLineAndKey) {
  const std::string a = Write("agent_bad1.yaml", "agent:\n  telemetry_rate_hz: 20\n  telemetry_hz: 5\n");
  EXPECT_EQ(Error(a), a + ":3: agent.telemetry_hz: unknown key (telemetry_rate_hz, mocap_subject, max_late_ms, loop_priority)");
  const std::string b = Write("agent_bad2.yaml", "agent:\n  telemetry_rate_hz: 500\n");
  EXPECT_EQ(Error(b), b + ":2: agent.telemetry_rate_hz = 500: must be in (0, 100]");
  const std::string c = Write("agent_bad3.yaml", "agent:\n  max_late_ms: soon\n");
  EXPECT_EQ(Error(c), c + ":2: agent.max_late_ms: not a valid value");
  EXPECT_NE(Error("/nonexistent/robot.yaml").find("cannot open"), std::string::npos);
  const std::string d = Write("agent_bad4.yaml", "agent: [1, 2\n");
  EXPECT_NE(Error(d).find(d + ":"), std::string::npos) << Error(d);
}

}  // namespace
}  // namespace swarm::agent
