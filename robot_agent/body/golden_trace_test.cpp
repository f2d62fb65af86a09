// Golden event trace: the controller driven by the replay body through a
// scripted sensor sequence, with a fixed seed, must produce byte for byte
// the committed trace. Any change of behaviour shows up as a diff.
//
// To regenerate after an intended change (then review the diff!):
//   SWARM_REGEN_GOLDEN=1 build-<you>/robot_agent/robot_agent_test --gtest_filter='GoldenTrace.*'
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "idl/wire_names.h"
#include "robot_agent/body/replay_body.h"
#include "robot_agent/controller/controller.h"
#include "robot_agent/controller/event_text.h"

namespace swarm::controller {
namespace {

const std::string kDir = ROBOT_AGENT_TESTDATA_DIR;

// The trace: every event, plus the pose and state every 250 ticks.
std::string RunTrace(const Params& params, uint64_t seed, uint64_t ticks) {
  body::ReplayBody body(body::LoadReplayScript(kDir + "/golden_script.txt"));
  body.OnTrialStart();
  Controller controller(params, seed);
  std::ostringstream out;
  WheelCommand command;
  for (uint64_t t = 0; t < ticks; ++t) {
    const StepOutput step = controller.Step(body.Exchange(command));
    for (const Event& e : step.events) out << EventToText(controller.tick(), e) << "\n";
    if (controller.tick() % 250 == 0) {
      char line[160];
      std::snprintf(line, sizeof line, "tick=%llu pose=%.6f,%.6f,%.6f state=%s memory=%zu\n",
                    static_cast<unsigned long long>(controller.tick()), step.pose_odom.x_m, step.pose_odom.y_m,
                    step.pose_odom.yaw_rad, wire::LowerName(step.state).data(), controller.memory().size());
      out << line;
    }
    command = step.command;
  }
  return out.str();
}

void CheckGolden(const std::string& name, const std::string& header, const std::string& trace) {
  const std::string path = kDir + "/" + name;
  const std::string text = header + trace;
  if (std::getenv("SWARM_REGEN_GOLDEN")) {
    std::ofstream(path, std::ios::binary) << text;
    GTEST_SKIP() << "regenerated " << path;
  }
  std::ifstream file(path, std::ios::binary);
  ASSERT_TRUE(file) << path << " missing: run with SWARM_REGEN_GOLDEN=1";
  std::ostringstream golden;
  golden << file.rdbuf();
  if (golden.str() != text) {
    std::istringstream a(golden.str()), b(text);
    std::string la, lb;
    int line = 0;
    while (true) {
      ++line;
      const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
      if (!ga && !gb) break;
      if (!ga || !gb || la != lb) {
        FAIL() << path << ":" << line << " differs\n  golden: " << (ga ? la : "<end>") << "\n  now:    " << (gb ? lb : "<end>");
      }
    }
    FAIL() << path << " differs (byte level)";
  }
}

TEST(GoldenTrace, TurnBackDefaults) {
  Params p;
  p.memory_time_s = 10.0;  // so that points are forgotten within the run
  CheckGolden("golden_trace.txt",
              "# golden_script.txt, seed RobotSeed(42, \"epuck-11\"), defaults + memory_time_s=10, 12000 ticks\n",
              RunTrace(p, RobotSeed(42, "epuck-11"), 12000));
}

TEST(GoldenTrace, HeadingMethodAppendixVariants) {
  Params p;
  p.memory_time_s = 10.0;
  p.repel_method = wire::RepelMethod::kHeading;
  p.collision_offset = wire::CollisionOffset::kAppendix;
  p.banned_repel_boundary = true;
  CheckGolden("golden_trace_heading_appendix.txt",
              "# golden_script.txt, seed RobotSeed(7, \"epuck-12\"), heading repel, appendix offset, boundary banned, "
              "memory_time_s=10, 12000 ticks\n",
              RunTrace(p, RobotSeed(7, "epuck-12"), 12000));
}

TEST(GoldenTrace, SameInputsSameTrace) {
  Params p;
  EXPECT_EQ(RunTrace(p, 5, 3000), RunTrace(p, 5, 3000));
}

}  // namespace
}  // namespace swarm::controller
