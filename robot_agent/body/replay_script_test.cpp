#include "robot_agent/body/replay_script.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "common/test_util.h"

namespace swarm::body {
namespace {

std::string Error(const std::string& text) {
  return common::testing::WhatOf<std::invalid_argument>([&] { ParseReplayScript(text, "s.txt"); });
}

TEST(ReplayScript, ParsesEveryDirective) {
  const ReplayScript s = ParseReplayScript(
      "# a comment\n"
      "frame 10 0 0 0 0 0 0 0 0\n"
      "frame 4 900 1 2 3 4 5 6 4095   # trailing comment\n"
      "\n"
      "camera robot 3\n"
      "camera none 0\n"
      "end loop\n"
      "steps ideal 0.02 0.05 500\n",
      "s.txt");
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frames[1].repeat, 4u);
  EXPECT_EQ(s.frames[1].ir[0], 900);
  EXPECT_EQ(s.frames[1].ir[7], 4095);
  EXPECT_EQ(s.TotalTicks(), 14u);
  ASSERT_EQ(s.camera_answers.size(), 2u);
  EXPECT_EQ(s.camera_answers[0], (ReplayCameraAnswer{wire::CameraClass::kRobot, 3}));
  EXPECT_EQ(s.camera_answers[1].camera, wire::CameraClass::kNone);
  EXPECT_EQ(s.end, ReplayEnd::kLoop);
  EXPECT_TRUE(s.ideal_steps);
  EXPECT_EQ(s.wheel_radius_m, 0.02);
  EXPECT_EQ(s.steps_per_rev, 500u);
}

TEST(ReplayScript, ErrorsNameFileAndLine) {
  EXPECT_EQ(Error("frame 1 0 0 0 0 0 0 0 0\nfrme 1\n"), "s.txt:2: unknown directive 'frme' (frame, camera, end, steps)");
  EXPECT_EQ(Error("frame 1 0 0 0\n"), "s.txt:1: frame needs REPEAT and 8 IR values, got 4 values");
  EXPECT_EQ(Error("frame 0 0 0 0 0 0 0 0 0\n"), "s.txt:1: REPEAT 0 out of range [1, 100000000]");
  EXPECT_EQ(Error("frame 1 0 0 5000 0 0 0 0 0\n"), "s.txt:1: IR2 5000 out of range [0, 4095]");
  EXPECT_EQ(Error("frame 1 0 0 -5 0 0 0 0 0\n"), "s.txt:1: IR2 '-5' is not a non-negative integer");
  EXPECT_EQ(Error("\n\ncamera wall 1\n"), "s.txt:3: camera class 'wall' is not robot, boundary, neither or none");
  EXPECT_EQ(Error("end never\n"), "s.txt:1: end 'never' is not zeros, hold or loop");
  EXPECT_EQ(Error("end loop\n"), "s.txt:1: end loop needs at least one frame");
  EXPECT_EQ(Error("steps ideal x 0.05 1000\n"), "s.txt:1: WHEEL_RADIUS_M 'x' must be a positive number");
}

TEST(ReplayScript, MissingFileIsAClearError) {
  EXPECT_THROW(LoadReplayScript("/nonexistent/replay.txt"), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::body
