#include "ground_station/report/report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>

#include "analysis/synthetic_trial.h"
#include "common/json_test_util.h"

namespace swarm::report {
namespace {

using common::testing::Json;
using common::testing::JsonParser;

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Unique per process and test: ctest runs tests (and other build dirs' copies) in parallel.
    dir_ = std::filesystem::temp_directory_path() /
           ("swarm_report_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    analysis::SyntheticTrialOptions o;
    o.robots = 3;
    o.duration_s = 120;
    o.odom_scale_x = 1.5;
    o.odom_scale_y = 1.5;
    o.misclassify_fraction = 0.2;
    data_ = analysis::MakeSyntheticTrial(o);
    trial_.trial_id = "test-trial";
    trial_.seed = 42;
    trial_.sim_speed = 20.0;
    trial_.logged_params = {{"impact_range_m", "0.15"}, {"memory_time_s", "120"}};
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
  analysis::TrialData data_;
  spec::TrialInfo trial_;
};

TEST_F(ReportTest, SummaryJsonHasDesignKeys) {
  const auto a = analysis::AnalyzeTrial(data_, analysis::AnalysisOptions{});
  const Json j = JsonParser::Parse(SummaryJson(a, trial_));
  for (const char* key : {"t95_s", "coverage_final", "arena.x_min_m", "arena.y_min_m", "arena.x_max_m", "arena.y_max_m",
                          "robots.epuck1.scale", "robots.epuck1.extent_ratio_x", "robots.epuck1.extent_ratio_y",
                          "robots.epuck1.ate_rmse_m", "robots.epuck3.scale"}) {
    EXPECT_TRUE(j.HasPath(key)) << key;
  }
  EXPECT_TRUE(j.At("t95_s").is_null());  // 2 minutes, 3 robots: not reached
  EXPECT_NEAR(j.At("robots.epuck2.scale").num, 1.5, 1e-3);
  EXPECT_DOUBLE_EQ(j.At("arena.x_max_m").num, 1.5);
  EXPECT_DOUBLE_EQ(j.At("coverage_final").num, a.coverage_final);
  // Coverable area (default 30 mm clearance) and the whole arena beside it.
  EXPECT_DOUBLE_EQ(j.At("coverage_whole_final").num, a.coverage_whole_final);
  EXPECT_LT(a.coverage_whole_final, a.coverage_final);
  EXPECT_DOUBLE_EQ(j.At("coverage.wall_clearance_m").num, 0.03);
  EXPECT_EQ(j.At("robots.epuck1.status").str, "ok");
  EXPECT_EQ(j.At("trial.params.impact_range_m").str, "0.15");
}

// Table 4-3 as the thesis defines it ("the area size in robot's head / actual
// size"): here every odometry sample of a robot is a remembered boundary
// point, and its odometry is 1.5 x the truth, so the extent in its head,
// rotated into the arena's axes, is 1.5 x its true path's extent.
TEST_F(ReportTest, SummaryJsonHasTheThesisHeadExtent) {
  analysis::TrialData data = data_;
  uint32_t seq = 1'000'000;
  for (const analysis::OdomSample& o : data_.odom) {
    analysis::EventSample point;
    point.robot_id = o.robot_id;
    point.seq = seq++;
    point.t_ns = o.t_ns;
    point.recv_ns = o.recv_ns;
    point.kind = wire::EventKind::kPointStored;
    point.obstacle_kind = wire::ObstacleKind::kBoundary;
    point.point_x_m = o.x_m;
    point.point_y_m = o.y_m;
    data.events.push_back(point);
  }
  const auto a = analysis::AnalyzeTrial(data, analysis::AnalysisOptions{});
  const Json j = JsonParser::Parse(SummaryJson(a, trial_));
  ASSERT_EQ(a.robots.size(), 3u);
  for (const analysis::RobotResult& r : a.robots) {
    double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
    for (const analysis::TruthSample& t : data_.truth) {
      if (t.subject != r.agent.Subject() || t.occluded) continue;
      x_min = std::min(x_min, t.x_m), x_max = std::max(x_max, t.x_m);
      y_min = std::min(y_min, t.y_m), y_max = std::max(y_max, t.y_m);
    }
    const std::string robot = "robots." + r.agent.robot_id + ".";
    ASSERT_TRUE(r.alignment.head_extent_ratio_x && r.alignment.head_extent_ratio_y) << robot;
    EXPECT_NEAR(*r.alignment.head_extent_ratio_x, 1.5 * (x_max - x_min) / 1.5, 0.03) << robot;
    EXPECT_NEAR(*r.alignment.head_extent_ratio_y, 1.5 * (y_max - y_min) / 1.0, 0.03) << robot;
    EXPECT_DOUBLE_EQ(j.At(robot + "head_extent_ratio_x").num, *r.alignment.head_extent_ratio_x);
    EXPECT_DOUBLE_EQ(j.At(robot + "head_extent_ratio_y").num, *r.alignment.head_extent_ratio_y);
    EXPECT_EQ(j.At(robot + "head_points").num, static_cast<double>(r.alignment.head_points));
  }
}

TEST_F(ReportTest, NotEnoughMotionIsNullNotNaN) {
  // A robot that never moves: its odometry and truth stand still.
  analysis::TrialData data = data_;
  for (auto& s : data.truth) {
    if (s.subject == "subj_epuck1") s.x_m = 0.5, s.y_m = 0.5;
  }
  for (auto& s : data.odom) {
    if (s.robot_id == "epuck1") s.x_m = 0.0, s.y_m = 0.0;
  }
  const auto a = analysis::AnalyzeTrial(data, analysis::AnalysisOptions{});
  const std::string text = SummaryJson(a, trial_);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  const Json j = JsonParser::Parse(text);
  EXPECT_TRUE(j.At("robots.epuck1.scale").is_null());
  EXPECT_TRUE(j.At("robots.epuck1.ate_rmse_m").is_null());
  EXPECT_EQ(j.At("robots.epuck1.status").str, "not_enough_motion");
  EXPECT_EQ(j.At("robots.epuck2.scale").type, Json::Type::kNumber);
  // The whole-trial scale is there too; with no fit, null and 0 windows.
  EXPECT_TRUE(j.At("robots.epuck1.scale_whole").is_null());
  EXPECT_EQ(j.At("robots.epuck1.scale_windows").type, Json::Type::kNumber);
  EXPECT_EQ(j.At("robots.epuck1.scale_windows").num, 0);
}

TEST_F(ReportTest, T95IsANumberWhenReached) {
  analysis::SyntheticTrialOptions o;
  o.robots = 5;
  o.duration_s = 900;
  const auto a = analysis::AnalyzeTrial(analysis::MakeSyntheticTrial(o), analysis::AnalysisOptions{});
  ASSERT_TRUE(a.t95_s.has_value());
  const Json j = JsonParser::Parse(SummaryJson(a, trial_));
  EXPECT_DOUBLE_EQ(j.At("t95_s").num, *a.t95_s);
}

TEST_F(ReportTest, WritesEveryFileAndReadablePngs) {
  const auto a = analysis::AnalyzeTrial(data_, analysis::AnalysisOptions{});
  const ReportFiles files = WriteReport(a, trial_, dir_);
  for (const char* name : {"summary.json", "coverage.csv", "alignment.csv", "events.csv", "collisions.csv",
                           "escapes.csv", "clocks.csv", "trajectories.csv", "coverage.png", "coverage_map.png",
                           "errors.png", "robot_epuck1.png", "robot_epuck3.png", "self_map_epuck1.png",
                           "self_map_epuck3.png", "report.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_ / name)) << name;
  }
  EXPECT_EQ(files.files.size(), 18u);  // a robot and a self-map figure per robot
  const cv::Mat map = cv::imread((dir_ / "coverage_map.png").string());
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(map.cols, 1000);
  // CSV tables: header + one row per robot / per series point.
  const std::string alignment = Slurp(dir_ / "alignment.csv");
  EXPECT_EQ(std::count(alignment.begin(), alignment.end(), '\n'), 4);
  EXPECT_EQ(alignment.rfind("robot_id,status,pairs,scale,extent_ratio_x,extent_ratio_y,ate_rmse_m", 0), 0u);
  EXPECT_NE(alignment.find(",scale_whole,scale_windows,head_extent_ratio_x,head_extent_ratio_y,head_points\n"),
            std::string::npos);
  const std::string coverage = Slurp(dir_ / "coverage.csv");
  EXPECT_EQ(static_cast<size_t>(std::count(coverage.begin(), coverage.end(), '\n')), a.coverage->series().size() + 1);
  // The HTML links its pieces relatively.
  const std::string html = Slurp(dir_ / "report.html");
  for (const char* link : {"src=\"coverage.png\"", "src=\"coverage_map.png\"", "src=\"robot_epuck2.png\"", "src=\"self_map_epuck2.png\"",
                           "href=\"summary.json\"", "href=\"alignment.csv\"", "href=\"log.db\""}) {
    EXPECT_NE(html.find(link), std::string::npos) << link;
  }
  EXPECT_EQ(html.find(dir_.string()), std::string::npos);  // no absolute paths
}

TEST_F(ReportTest, UnwritableDirectoryNamesThePath) {
  const auto a = analysis::AnalyzeTrial(data_, analysis::AnalysisOptions{});
  std::filesystem::create_directories(dir_);
  std::ofstream(dir_ / "file") << "x";
  try {
    WriteReport(a, trial_, dir_ / "file" / "sub");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("file/sub"), std::string::npos) << e.what();
  }
}

TEST_F(ReportTest, SummaryTableHasOneRowPerRobot) {
  const auto a = analysis::AnalyzeTrial(data_, analysis::AnalysisOptions{});
  std::ostringstream out;
  PrintSummaryTable(out, a, trial_);
  const std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 2 + 3);
  EXPECT_NE(s.find("test-trial"), std::string::npos);
  EXPECT_NE(s.find("epuck3"), std::string::npos);
  EXPECT_NE(s.find("1.500"), std::string::npos);
  EXPECT_NE(s.find("not reached"), std::string::npos);
}

TEST(FileSafeTest, ReplacesUnsafeCharacters) {
  EXPECT_EQ(FileSafe("epuck/1 a"), "epuck_1_a");
  EXPECT_EQ(FileSafe("..x"), "_.x");
  EXPECT_EQ(FileSafe(""), "_");
}

}  // namespace
}  // namespace swarm::report
