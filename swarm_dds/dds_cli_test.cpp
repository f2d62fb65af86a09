#include "swarm_dds/dds_cli.h"

#include <CLI/CLI.hpp>

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/test_util.h"

namespace swarm::common {
namespace {

// Parses `args` (without the program name); returns the CLI11 exit code (0 = ok).
int Parse(CLI::App& app, std::vector<std::string> args) {
  std::vector<const char*> argv = {"prog"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    return 0;
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code();
  }
}

TEST(DdsCli, Defaults) {
  CLI::App app;
  DdsCliOptions o;
  AddDdsCliOptions(app, o);
  ASSERT_EQ(Parse(app, {}), 0);
  const dds::ParticipantOptions p = MakeParticipantOptions(o, "agent");
  EXPECT_EQ(p.vendor, dds::Vendor::kFastDds);
  EXPECT_EQ(p.domain_id, 0);
  EXPECT_EQ(p.config_file, "");
  EXPECT_EQ(p.name, "agent");
  EXPECT_EQ(o.log_level, "info");
}

TEST(DdsCli, ParsesEveryFlag) {
  const std::string config = ::testing::TempDir() + "dds_cli_test.xml";
  std::ofstream(config) << "<CycloneDDS/>";
  CLI::App app;
  DdsCliOptions o;
  AddDdsCliOptions(app, o);
  ASSERT_EQ(Parse(app, {"--dds", "cyclonedds", "--domain", "42", "--dds-config", config, "--log-level", "debug"}), 0);
  const dds::ParticipantOptions p = MakeParticipantOptions(o, "gs");
  EXPECT_EQ(p.vendor, dds::Vendor::kCycloneDds);
  EXPECT_EQ(p.domain_id, 42);
  EXPECT_EQ(p.config_file, config);
  EXPECT_EQ(o.log_level, "debug");
}

TEST(DdsCli, RejectsBadValues) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--dds", "opendds"}, {"--domain", "233"}, {"--domain", "-1"},
        {"--domain", "x"}, {"--dds-config", "/nonexistent.xml"}, {"--log-level", "loud"}}) {
    CLI::App app;
    DdsCliOptions o;
    AddDdsCliOptions(app, o);
    EXPECT_NE(Parse(app, args), 0) << args[0] << " " << args[1];
  }
}

TEST(DdsCli, MakeParticipantOptionsNamesTheFlag) {
  DdsCliOptions o;
  o.dds = "rti";
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>([&] { MakeParticipantOptions(o, "x"); }, "--dds"));
  o.dds = "fastdds";
  o.domain = 500;
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>([&] { MakeParticipantOptions(o, "x"); }, "--domain"));
}

TEST(DdsCli, LogLevelOnly) {
  CLI::App app;
  std::string level = "info";
  AddLogLevelOption(app, level);
  ASSERT_EQ(Parse(app, {"--log-level", "error"}), 0);
  EXPECT_EQ(level, "error");
}

}  // namespace
}  // namespace swarm::common
