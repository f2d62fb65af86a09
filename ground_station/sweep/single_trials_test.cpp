#include "ground_station/sweep/single_trials.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/test_util.h"
#include "ground_station/sweep/results_csv.h"
#include "ground_station/sweep/sweep_runner.h"

namespace swarm::sweep {
namespace {

TEST(SingleTrials, AGroupAboveAllOthersIsAlwaysTheLargest) {
  const SingleTrialChances c = DrawSingleTrials({{1, 2}, {10, 11}, {3, 4}}, {1000, 7, {}});
  EXPECT_EQ(c.draws, 1000u);
  EXPECT_EQ(c.largest_share, (std::vector<double>{0.0, 1.0, 0.0}));
  EXPECT_EQ(c.min, (std::vector<double>{1, 10, 3}));
  EXPECT_EQ(c.max, (std::vector<double>{2, 11, 4}));
  EXPECT_FALSE(c.range_at_least_reference || c.same_order_as_reference || c.reference_largest);
}

TEST(SingleTrials, WithoutADependenceEveryGroupIsTheLargestAboutOneInK) {
  // Five groups drawn from the same ten values: each is the largest ~1/5 of
  // the time (ties shared); 40,000 draws put each share within 0.01 of 0.2
  // (sd ~0.002).
  const std::vector<double> same = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const SingleTrialChances c = DrawSingleTrials({same, same, same, same, same}, {40000, 3, {}});
  double sum = 0;
  for (double s : c.largest_share) {
    EXPECT_NEAR(s, 0.2, 0.01);
    sum += s;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  // All equal: every draw is a five-way tie, shared exactly.
  const SingleTrialChances tie = DrawSingleTrials({{5}, {5}, {5}, {5}, {5}}, {100, 3, {}});
  for (double s : tie.largest_share) EXPECT_NEAR(s, 0.2, 1e-12);
}

TEST(SingleTrials, TheReferencesRangeAndOrder) {
  // Single values: every draw is the same, 1 < 2 < 3, range 2.
  const std::vector<std::vector<double>> g = {{1}, {2}, {3}};
  SingleTrialChances c = DrawSingleTrials(g, {50, 1, {10, 20, 30}});
  EXPECT_EQ(*c.same_order_as_reference, 1.0);
  EXPECT_EQ(*c.range_at_least_reference, 0.0);  // 2 < 20
  EXPECT_EQ(*c.reference_largest, 2u);
  c = DrawSingleTrials(g, {50, 1, {3, 2, 1}});
  EXPECT_EQ(*c.same_order_as_reference, 0.0);
  EXPECT_EQ(*c.range_at_least_reference, 1.0);  // 2 >= 2
  EXPECT_EQ(*c.reference_largest, 0u);
  // A tie in the reference leaves that pair free (2 > 1 here, 1 = 1 there).
  c = DrawSingleTrials({{2}, {1}, {3}}, {50, 1, {1, 1, 2}});
  EXPECT_EQ(*c.same_order_as_reference, 1.0);
}

TEST(SingleTrials, SameSeedSameChancesAndBadInputsAreRefused) {
  const std::vector<std::vector<double>> g = {{1, 5, 9}, {2, 6}, {3, 4, 8, 7}};
  const SingleTrialChances a = DrawSingleTrials(g, {5000, 11, {1, 3, 2}});
  const SingleTrialChances b = DrawSingleTrials(g, {5000, 11, {1, 3, 2}});
  EXPECT_EQ(a.largest_share, b.largest_share);
  EXPECT_EQ(*a.same_order_as_reference, *b.same_order_as_reference);
  EXPECT_THROW(DrawSingleTrials({{1}, {}}, {}), std::invalid_argument);
  EXPECT_THROW(DrawSingleTrials({{1}, {2}}, {10, 1, {1, 2, 3}}), std::invalid_argument);
}

TEST(SingleTrials, ReportOfASweepDirectoryNamesTheThesisChances) {
  const SweepSpec sweep = ParseSweepSpec(
      "trial: st\narena: {shape: rectangle, width_m: 0.5, height_m: 0.5}\nrobots:\n  - {id: a, mode: sim}\n"
      "  - {id: b, mode: sim}\n  - {id: c, mode: sim}\n"
      "stop: {duration_s: 10}\nsweep:\n  metric: coverage\n  grid: {robots.count: [1, 2, 3]}\n"
      "  thesis:\n    - {at: [1], value: 50}\n    - {at: [2], value: 70}\n    - {at: [3], value: 60}\n",
      "st.yaml");
  const std::filesystem::path dir = common::testing::FreshTempDir("single_trials_report", false);
  ResultsTable table = EmptyTable(sweep);
  const int col = table.MetricIndex("coverage_final");
  ASSERT_GE(col, 0);
  // robots.count 2 always highest (as the thesis's peak), 1 and 3 overlap.
  const std::vector<std::pair<std::string, std::vector<double>>> values = {
      {"1", {0.40, 0.50, 0.60}}, {"2", {0.90, 0.94}}, {"3", {0.45, 0.55, 0.65}}};
  {
    ResultsWriter w(dir / "results.csv", table);
    int rep = 0;
    for (const auto& [count, vs] : values) {
      for (double v : vs) {
        ResultRow r;
        r.params = {count};
        r.rep = rep++;
        r.metrics.assign(table.metric_columns.size(), std::nullopt);
        r.metrics[static_cast<size_t>(col)] = v;
        w.Append(r);
      }
    }
  }
  SingleTrialsRequest req;
  req.column = "coverage_final";
  req.scale = 100.0;
  req.draw.draws = 2000;
  const std::vector<std::filesystem::path> files = WriteSingleTrials(sweep, dir, req);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(files[1]));
  std::ifstream in(files[0]);
  std::stringstream md;
  md << in.rdbuf();
  EXPECT_NE(md.str().find("| 2 | 2 | 92 | 90 - 94 | 100.0 % | 70 |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("largest is at robots.count = 2"), std::string::npos) << md.str();
  req.column = "no_such_column";
  EXPECT_THROW(WriteSingleTrials(sweep, dir, req), std::invalid_argument);

  // T95 is censorable: robots.count 3's empty cells (never reached 95 %)
  // rank above every observed T95, so 3 is always the largest, not left out.
  const int t95 = table.MetricIndex("t95_s");
  std::filesystem::remove(dir / "results.csv");
  {
    ResultsWriter w(dir / "results.csv", table);
    int rep = 0;
    for (const std::string count : {"1", "2", "3"}) {
      for (int i = 0; i < 2; ++i) {
        ResultRow r;
        r.params = {count};
        r.rep = rep++;
        r.metrics.assign(table.metric_columns.size(), std::nullopt);
        if (count != "3") r.metrics[static_cast<size_t>(t95)] = 100.0 + rep;
        w.Append(r);
      }
    }
  }
  req.column = "t95_s";
  req.scale = 1.0;
  std::ifstream t(WriteSingleTrials(sweep, dir, req)[0]);
  std::stringstream tmd;
  tmd << t.rdbuf();
  EXPECT_NE(tmd.str().find("| 3 | 2 | censored | censored - censored | 100.0 % |"), std::string::npos) << tmd.str();
}

}  // namespace
}  // namespace swarm::sweep
