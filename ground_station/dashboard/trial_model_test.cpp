#include "ground_station/dashboard/trial_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/json_test_util.h"
#include "ground_station/dashboard/trial_json.h"

namespace swarm::dashboard {
namespace {

using common::testing::Json;
using common::testing::JsonParser;

constexpr int64_t kMs = 1'000'000;

analysis::TrialClock SharedClock() {
  return analysis::TrialClock::Estimate({}, {.mode = analysis::ClockMode::kSharedSourceClock});
}

analysis::TruthSample Truth(const std::string& subject, int64_t t_ns, double x, double y) {
  return {.subject = subject, .t_ns = t_ns, .x_m = x, .y_m = y};
}

analysis::OdomSample Odom(const std::string& robot, int64_t t_ns, double x, double y, wire::FsmState state) {
  return {.robot_id = robot, .t_ns = t_ns, .x_m = x, .y_m = y, .fsm_state = state};
}

class TrialModelTest : public ::testing::Test {
 protected:
  TrialModelTest() : model_(ModelOptions{}, analysis::ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), SharedClock()) {}
  TrialModel model_;
};

TEST_F(TrialModelTest, CoverageMatchesTheAnalysisGridAndT95IsReported) {
  // One robot sweeping rows 7 cm apart covers the 1 m x 0.5 m arena.
  analysis::CoverageGrid reference(analysis::ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), ModelOptions{}.coverage);
  int64_t t = 0;
  for (int row = 0; row < 8; ++row) {
    const double y = 0.035 + row * 0.062;
    for (int i = 0; i <= 100; ++i, t += 10 * kMs) {
      const double x = row % 2 == 0 ? i * 0.01 : 1.0 - i * 0.01;
      model_.AddMocap(Truth("r1", t, x, y));
      reference.Add("r1", t, x, y);
    }
    model_.EndBatch(false);
  }
  EXPECT_DOUBLE_EQ(model_.coverage_now(), reference.coverage());
  EXPECT_GT(model_.coverage_now(), 0.95);
  ASSERT_TRUE(model_.t95_s().has_value());
  EXPECT_EQ(*model_.t95_s(), *reference.t_target_s());

  const Json doc = JsonParser::Parse(CoverageJson(model_, 0));
  EXPECT_EQ(doc["t_s"].size(), reference.series().size());
  EXPECT_EQ(doc["total_points"].num, static_cast<double>(reference.series().size()));
  EXPECT_NEAR(doc["t95_s"].num, *reference.t_target_s(), 1e-3);
  // Nothing newer than the current stamp.
  const Json none = JsonParser::Parse(CoverageJson(model_, static_cast<uint64_t>(doc["stamp"].num)));
  EXPECT_EQ(none["t_s"].size(), 0u);
}

TEST_F(TrialModelTest, CoverageMapHoldsFirstCoveredTimes) {
  // Left half swept at t < 1 s, right half at t in [5, 6) s.
  for (int i = 0; i <= 50; ++i) model_.AddMocap(Truth("r1", i * 20 * kMs, i * 0.01, 0.25));
  model_.EndBatch(false);
  for (int i = 0; i <= 50; ++i) model_.AddMocap(Truth("r1", 5000 * kMs + i * 20 * kMs, 0.5 + i * 0.01, 0.25));
  model_.EndBatch(false);
  const Json map = JsonParser::Parse(CoverageMapJson(model_));
  ASSERT_EQ(map["cols"].num, 100);
  ASSERT_EQ(map["rows"].num, 50);
  // Decode the base64 uint16 cells.
  const std::string b64 = map["cells"].str;
  std::vector<uint8_t> bytes;
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  for (size_t i = 0; i + 3 < b64.size(); i += 4) {
    const int v = (val(b64[i]) << 18) | (val(b64[i + 1]) << 12) | (std::max(val(b64[i + 2]), 0) << 6) |
                  std::max(val(b64[i + 3]), 0);
    bytes.push_back(static_cast<uint8_t>(v >> 16));
    if (b64[i + 2] != '=') bytes.push_back(static_cast<uint8_t>(v >> 8));
    if (b64[i + 3] != '=') bytes.push_back(static_cast<uint8_t>(v));
  }
  ASSERT_EQ(bytes.size(), 100u * 50u * 2u);
  const double unit = map["t_unit_s"].num;
  auto first_s = [&](int i, int j) {
    const size_t k = (static_cast<size_t>(j) * 100 + static_cast<size_t>(i)) * 2;
    const int v = bytes[k] | (bytes[k + 1] << 8);
    if (v == 0xFFFE) return -2.0;  // the wall-clearance band
    return v == 0 ? -1.0 : (v - 1) * unit;
  };
  EXPECT_LT(first_s(20, 25), 1.5);   // x = 0.205 m, on the early sweep
  EXPECT_GE(first_s(80, 25), 4.9);   // x = 0.805 m, on the late sweep
  EXPECT_LT(first_s(80, 25), 6.6);
  EXPECT_EQ(first_s(50, 4), -1.0);   // y = 0.045 m: never within 35 mm of y = 0.25
  EXPECT_EQ(first_s(50, 2), -2.0);   // y = 0.025 m: in the 30 mm wall-clearance band
  size_t covered = 0, coverable = 0;
  for (int j = 0; j < 50; ++j) {
    for (int i = 0; i < 100; ++i) {
      covered += first_s(i, j) >= 0.0;
      coverable += first_s(i, j) != -2.0;
    }
  }
  EXPECT_EQ(coverable, 94u * 44u);
  EXPECT_NEAR(static_cast<double>(covered) / static_cast<double>(coverable), model_.coverage_now(), 1e-9);
}

TEST_F(TrialModelTest, TracksAreDecimatedAndIncremental) {
  // 10 s at 100 Hz, 10 cm/s: 1001 raw truth samples.
  for (int i = 0; i <= 1000; ++i) {
    model_.AddMocap(Truth("r1", i * 10 * kMs, 0.1 + i * 0.0008, 0.25));
    if (i % 5 == 0) model_.AddTelemetry(Odom("r1", i * 10 * kMs, i * 0.0008, 0.0, wire::FsmState::kMoving));
  }
  model_.EndBatch(false);
  const Json all = JsonParser::Parse(TracksJson(model_, 0, ""));
  const Json& r1 = all["robots"]["r1"];
  EXPECT_EQ(r1["truth_raw"].num, 1001);
  const size_t truth_points = r1["truth"].size() / 3;
  EXPECT_GE(truth_points, 75u);  // 0.8 m at one point per cm
  EXPECT_LE(truth_points, 85u);
  EXPECT_NEAR(r1["truth_head"][1].num, 0.9, 1e-9);
  // After the stamp: only what comes later.
  const auto stamp = static_cast<uint64_t>(all["stamp"].num);
  model_.AddMocap(Truth("r1", 10'100 * kMs, 0.95, 0.25));
  const Json delta = JsonParser::Parse(TracksJson(model_, stamp, ""));
  ASSERT_EQ(delta["robots"]["r1"]["truth"].size(), 3u);
  EXPECT_NEAR(delta["robots"]["r1"]["truth"][1].num, 0.95, 1e-9);
}

TEST_F(TrialModelTest, AlignmentRecoversScaleAndTheGhostTransform) {
  // Odometry = 1.5 x truth rotated by 30 deg (about the start): Sim(2) scale 1.5.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  for (int i = 0; i <= 3000; ++i) {
    const double t_s = i * 0.01;
    const double x = 0.5 + 0.3 * std::cos(0.2 * t_s) * std::sin(0.13 * t_s + 1.0);
    const double y = 0.25 + 0.2 * std::sin(0.31 * t_s);
    model_.AddMocap(Truth("r1", i * 10 * kMs, x, y));
    const double dx = x - 0.5, dy = y - 0.25;
    model_.AddTelemetry(Odom("r1", i * 10 * kMs, 1.5 * (c * dx - s * dy), 1.5 * (s * dx + c * dy),
                             wire::FsmState::kMoving));
  }
  model_.EndBatch(true);
  const Json doc = JsonParser::Parse(RobotsJson(model_));
  const Json& a = doc["robots"][0]["alignment"];
  ASSERT_EQ(a["status"].str, "ok") << a["detail"].str;
  EXPECT_NEAR(a["scale"].num, 1.5, 0.01);
  EXPECT_NEAR(a["scale_error"].num, 0.5, 0.01);
  EXPECT_NEAR(a["sim2"]["rotation_rad"].num, std::numbers::pi / 6, 0.01);
  EXPECT_LT(a["ate_rmse_m"].num, 0.2);  // SE(2) cannot absorb the scale
  // The ghost of the last odometry point, R^T (o - t) / s, lands on the truth.
  const Json tracks = JsonParser::Parse(TracksJson(model_, 0, "r1"));
  const Json& odom = tracks["robots"]["r1"]["odom"];
  const Json& truth = tracks["robots"]["r1"]["truth"];
  const size_t n = odom.size() / 3 - 1;
  const double ox = odom[3 * n + 1].num, oy = odom[3 * n + 2].num;
  const Json& f = a["sim2"];
  const double cr = std::cos(f["rotation_rad"].num), sr = std::sin(f["rotation_rad"].num);
  const double gx = (cr * (ox - f["tx_m"].num) + sr * (oy - f["ty_m"].num)) / f["scale"].num;
  const double gy = (-sr * (ox - f["tx_m"].num) + cr * (oy - f["ty_m"].num)) / f["scale"].num;
  const size_t m = truth.size() / 3 - 1;
  EXPECT_NEAR(gx, truth[3 * m + 1].num, 0.01);
  EXPECT_NEAR(gy, truth[3 * m + 2].num, 0.01);
}

TEST_F(TrialModelTest, FsmAndEventsAndCollisionCounts) {
  for (int i = 0; i < 400; ++i) {
    model_.AddTelemetry(Odom("r1", i * 10 * kMs, 0, 0, i < 100 ? wire::FsmState::kTurning : wire::FsmState::kMoving));
  }
  analysis::EventSample e;
  e.robot_id = "r1";
  e.t_ns = 2000 * kMs;
  e.kind = wire::EventKind::kObstacleConfirmed;
  model_.AddEvent(e);
  e.kind = wire::EventKind::kCameraResult;
  e.obstacle_kind = wire::ObstacleKind::kBoundary;
  e.detail = "wall";
  model_.AddEvent(e);
  model_.EndBatch(false);

  const Json fsm = JsonParser::Parse(FsmJson(model_, 4, 0.0, 4.0));
  ASSERT_EQ(fsm["states"].size(), 2u);
  const Json& bins = fsm["robots"]["r1"];
  ASSERT_EQ(bins.size(), 4u);
  EXPECT_EQ(fsm["states"][static_cast<size_t>(bins[0].num)].str, "TURNING");
  EXPECT_EQ(fsm["states"][static_cast<size_t>(bins[2].num)].str, "MOVING");

  const Json events = JsonParser::Parse(EventsJson(model_, 0, 10, ""));
  ASSERT_EQ(events["events"].size(), 2u);
  EXPECT_EQ(events["events"][1]["kind"].str, "CAMERA_RESULT");
  EXPECT_EQ(events["events"][1]["detail"].str, "wall");
  EXPECT_NEAR(events["events"][0]["t_s"].num, 2.0, 1e-9);
  const Json after = JsonParser::Parse(EventsJson(model_, 1, 10, ""));
  EXPECT_EQ(after["events"].size(), 1u);

  const Json robots = JsonParser::Parse(RobotsJson(model_));
  EXPECT_EQ(robots["robots"][0]["collisions"].num, 1);
  EXPECT_EQ(robots["robots"][0]["collisions_boundary"].num, 1);
  EXPECT_EQ(robots["robots"][0]["fsm_state"].str, "MOVING");
}

TEST(TrialModel, NoArenaMeansNoCoverageButStillTracks) {
  TrialModel model(ModelOptions{}, analysis::ArenaPolygon{}, SharedClock());
  model.AddMocap(Truth("r1", 0, 0.1, 0.1));
  model.EndBatch(false);
  const Json map = JsonParser::Parse(CoverageMapJson(model));
  EXPECT_EQ(map["cols"].num, 0);
  EXPECT_FALSE(map["error"].str.empty());
  EXPECT_TRUE(model.HasRobot("r1"));
}

TEST(ModelOptions, ValidateNamesTheField) {
  ModelOptions o;
  o.align_period_s = 0;
  EXPECT_NE(o.Validate().find("align_period_s"), std::string::npos);
  o = {};
  o.truth_path.min_step_m = -1;
  EXPECT_NE(o.Validate().find("truth_path.min_step_m"), std::string::npos);
  EXPECT_EQ(ModelOptions{}.Validate(), "");
}

}  // namespace
}  // namespace swarm::dashboard
