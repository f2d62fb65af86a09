#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/angles.h"
#include "common/test_util.h"
#include "robot_agent/controller/controller.h"

namespace swarm::controller {
namespace {

std::string Error(const Params& p) {
  return common::testing::WhatOf<std::invalid_argument>([&] { Validate(p); });
}

TEST(Params, DefaultsAreTheThesisValuesAndValid) {
  const Params p;
  EXPECT_EQ(Error(p), "");
  EXPECT_EQ(p.rho, 0.97);
  EXPECT_NEAR(p.dead_band_rad, DegToRad(5.0), 1e-15);
  EXPECT_EQ(p.step_lambda_m, 0.15);
  EXPECT_EQ(p.step_min_m, 0.07);
  EXPECT_EQ(p.step_max_m, 0.50);
  EXPECT_NEAR(p.turn_rate_rad_s * kTickS, DegToRad(1.0), 1e-15);  // 1 deg per tick
  EXPECT_NEAR(p.speed_m_s * kTickS, 0.001, 1e-15);                 // 1 mm per tick
  EXPECT_EQ(p.ir_threshold, 200);
  EXPECT_EQ(p.debounce_ticks, 4);
  EXPECT_EQ(p.impact_range_m, 0.15);
  EXPECT_EQ(p.robot_radius_m, 0.035);
  EXPECT_NEAR(p.turn_back_jitter_rad, DegToRad(30.0), 1e-15);
  EXPECT_EQ(p.repel_method, wire::RepelMethod::kTurnBack);  // the method of the experiments
  EXPECT_FALSE(p.banned_repel_boundary);                     // text, not appendix
  EXPECT_EQ(p.collision_offset, wire::CollisionOffset::kText);
  EXPECT_EQ(p.debounce_mode, wire::DebounceMode::kText);
  EXPECT_FALSE(p.camera_none_robot);  // no answer = boundary (text)
  EXPECT_EQ(p.banned_turn, wire::BannedTurn::kReflect);
  EXPECT_EQ(p.boundary_distance_m, 0.0);  // = impact range (text)
  EXPECT_EQ(p.repel_distance_m, 0.0);     // = impact range (text)
  EXPECT_EQ(p.dead_end_escape, wire::DeadEndEscape::kOff);
}

TEST(Params, MessagesNameTheField) {
  Params p;
  p.rho = 1.2;
  EXPECT_EQ(Error(p), "ControllerParams.rho = 1.2: must be in (0, 1)");
  p = {};
  p.step_min_m = 0.6;
  EXPECT_EQ(Error(p), "ControllerParams.step_min_m = 0.6: must be <= step_max_m");
  p = {};
  p.debounce_ticks = 0;
  EXPECT_NE(Error(p).find("debounce_ticks"), std::string::npos);
  p = {};
  p.repel_method = static_cast<wire::RepelMethod>(17);
  EXPECT_EQ(Error(p), "ControllerParams.repel_method = 17: unknown enum value");
}

TEST(Params, EveryFieldIsChecked) {
  struct Case {
    const char* field;
    void (*breakit)(Params&);
  };
  const Case cases[] = {
      {"rho", [](Params& p) { p.rho = 0.0; }},
      {"dead_band_rad", [](Params& p) { p.dead_band_rad = -0.1; }},
      {"step_lambda_m", [](Params& p) { p.step_lambda_m = 0.0; }},
      {"step_min_m", [](Params& p) { p.step_min_m = -1.0; }},
      {"step_max_m", [](Params& p) { p.step_max_m = std::nan(""); }},
      {"turn_rate_rad_s", [](Params& p) { p.turn_rate_rad_s = 0.0; }},
      {"speed_m_s", [](Params& p) { p.speed_m_s = -0.1; }},
      {"ir_threshold", [](Params& p) { p.ir_threshold = 0; }},
      {"camera_timeout_ticks", [](Params& p) { p.camera_timeout_ticks = 0; }},
      {"detect_range_m", [](Params& p) { p.detect_range_m = -0.01; }},
      {"robot_radius_m", [](Params& p) { p.robot_radius_m = 0.0; }},
      {"impact_range_m", [](Params& p) { p.impact_range_m = 0.0; }},
      {"memory_time_s", [](Params& p) { p.memory_time_s = 1.0 / 0.0; }},
      {"turn_back_jitter_rad", [](Params& p) { p.turn_back_jitter_rad = 4.0; }},
      {"random_range_width_rad", [](Params& p) { p.random_range_width_rad = 7.0; }},
      {"braitenberg_gain", [](Params& p) { p.repel_method = wire::RepelMethod::kBraitenberg; p.braitenberg_gain = 0.0; }},
      {"collision_offset", [](Params& p) { p.collision_offset = static_cast<wire::CollisionOffset>(2); }},
      {"odometry", [](Params& p) { p.odometry = static_cast<wire::OdometryMode>(-1); }},
      {"wheel_radius_m", [](Params& p) { p.wheel_radius_m = 0.0; }},
      {"axle_m", [](Params& p) { p.axle_m = 0.0; }},
      {"steps_per_rev", [](Params& p) { p.steps_per_rev = 0; }},
      {"debounce_mode", [](Params& p) { p.debounce_mode = static_cast<wire::DebounceMode>(3); }},
      {"banned_turn", [](Params& p) { p.banned_turn = static_cast<wire::BannedTurn>(3); }},
      {"boundary_distance_m", [](Params& p) { p.boundary_distance_m = -0.1; }},
      {"repel_distance_m", [](Params& p) { p.repel_distance_m = std::nan(""); }},
      {"dead_end_escape", [](Params& p) { p.dead_end_escape = static_cast<wire::DeadEndEscape>(2); }},
      {"escape_repels", [](Params& p) { p.escape_repels = 1; }},
      {"escape_window_s", [](Params& p) { p.escape_window_s = 0.0; }},
      {"escape_radius_m", [](Params& p) { p.escape_radius_m = -1.0; }},
      {"escape_step_m", [](Params& p) { p.escape_step_m = 0.0; }},
  };
  for (const Case& c : cases) {
    Params p;
    c.breakit(p);
    EXPECT_NE(Error(p).find(std::string("ControllerParams.") + c.field + " = "), std::string::npos)
        << c.field << ": " << Error(p);
  }
}

TEST(Params, ControllerRejectsInvalidParams) {
  Params p;
  p.axle_m = -1.0;
  EXPECT_THROW(Controller(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::controller
