#include "robot_agent/body/replay_body.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "robot_agent/body/body_registry.h"

namespace swarm::body {
namespace {

ReplayScript Script(const std::string& text) { return ParseReplayScript(text, "t"); }

TEST(ReplayBody, PlaysFramesThenEndRule) {
  for (const auto& [end, expect] : std::vector<std::pair<std::string, std::vector<int>>>{
           {"zeros", {1, 1, 2, 0, 0}}, {"hold", {1, 1, 2, 2, 2}}, {"loop", {1, 1, 2, 1, 1}}}) {
    ReplayBody body(Script("frame 2 1 0 0 0 0 0 0 0\nframe 1 2 0 0 0 0 0 0 0\nend " + end + "\n"));
    for (size_t i = 0; i < expect.size(); ++i) EXPECT_EQ(body.Exchange({}).ir[0], expect[i]) << end << " " << i;
  }
}

TEST(ReplayBody, AnswersCameraRequestsAfterTheDelayInOrderAndCycles) {
  ReplayBody body(Script("camera robot 2\ncamera boundary 0\n"));
  controller::WheelCommand request;
  request.camera_request = true;
  EXPECT_EQ(body.Exchange(request).camera, wire::CameraClass::kNone);  // tick 0: request, due 2
  EXPECT_EQ(body.Exchange({}).camera, wire::CameraClass::kNone);
  EXPECT_EQ(body.Exchange({}).camera, wire::CameraClass::kRobot);      // tick 2
  EXPECT_EQ(body.Exchange({}).camera, wire::CameraClass::kNone);       // answered once
  EXPECT_EQ(body.Exchange(request).camera, wire::CameraClass::kBoundary);  // delay 0
  body.Exchange(request);                                              // cycles: robot again, due +2
  body.Exchange({});
  EXPECT_EQ(body.Exchange({}).camera, wire::CameraClass::kRobot);
}

TEST(ReplayBody, NoneAndNoCameraLinesNeverAnswer) {
  controller::WheelCommand request;
  request.camera_request = true;
  ReplayBody none(Script("camera none 1\n"));
  ReplayBody absent(Script(""));
  for (int t = 0; t < 20; ++t) {
    EXPECT_EQ(none.Exchange(request).camera, wire::CameraClass::kNone);
    EXPECT_EQ(absent.Exchange(request).camera, wire::CameraClass::kNone);
  }
}

TEST(ReplayBody, OnTrialStartRewinds) {
  ReplayBody body(Script("frame 1 7 0 0 0 0 0 0 0\nframe 1 8 0 0 0 0 0 0 0\n"));
  EXPECT_EQ(body.Exchange({}).ir[0], 7);
  EXPECT_EQ(body.Exchange({}).ir[0], 8);
  body.OnTrialStart();
  EXPECT_EQ(body.exchanges(), 0u);
  EXPECT_EQ(body.Exchange({}).ir[0], 7);
}

TEST(ReplayBody, IdealStepsFollowTheCommands) {
  ReplayBody body(Script("steps ideal\n"));
  controller::WheelCommand forward{0.1, 0.1, false};
  controller::SensorFrame f;
  for (int t = 0; t < 100; ++t) f = body.Exchange(forward);  // 0.1 m
  ASSERT_TRUE(f.steps);
  // 0.1 m / (2 pi 0.0205 m / 1000) = 776.4 steps
  EXPECT_EQ((*f.steps)[0], 776);
  EXPECT_EQ((*f.steps)[1], 776);
  EXPECT_FALSE(ReplayBody(Script("")).Exchange({}).steps);
}

TEST(BodyRegistry, MakesReplayFromOptionOrConfigAndRejectsUnknown) {
  const std::string script = ::testing::TempDir() + "/replay_registry_test.txt";
  std::ofstream(script) << "frame 1 5 0 0 0 0 0 0 0\n";
  BodyContext ctx;
  ctx.options["script"] = script;
  auto body = BuiltinBodies().Make("replay", ctx);
  EXPECT_EQ(body->name(), "replay");
  EXPECT_EQ(body->Exchange({}).ir[0], 5);

  const std::string yaml = ::testing::TempDir() + "/replay_registry_test.yaml";
  std::ofstream(yaml) << "replay:\n  script: " << script << "\n";
  BodyContext from_config;
  from_config.config_file = yaml;
  EXPECT_EQ(BuiltinBodies().Make("replay", from_config)->Exchange({}).ir[0], 5);

  try {
    BuiltinBodies().Make("warp-drive", ctx);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown body (known: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("replay"), std::string::npos);
  }
  EXPECT_THROW(BuiltinBodies().Make("replay", BodyContext{}), std::invalid_argument);
  BodyRegistry r;
  r.Add("x", MakeReplayBody);
  EXPECT_THROW(r.Add("x", MakeReplayBody), std::invalid_argument);
  std::remove(script.c_str());
  std::remove(yaml.c_str());
}

}  // namespace
}  // namespace swarm::body
