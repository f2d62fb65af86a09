// End to end: tiny real sweeps in batch mode (short trials), resume, the
// results.csv columns, the outputs. Also exercises sweep_trial, sweep_outputs.
#include "ground_station/sweep/sweep_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ground_station/sweep/sweep_outputs.h"
#include "ground_station/sweep/sweep_trial.h"
#include "common/test_util.h"

namespace swarm::sweep {
namespace {

std::filesystem::path TempDir(const std::string& name) { return common::testing::FreshTempDir("sweep_run_" + name, false); }

// 2 params x 1 value... 2 x 2 grid would be 4 points; keep it 2 points x 2 reps.
SweepSpec TinyCoverage(double duration_s) {
  return ParseSweepSpec("trial: tiny\n"
                        "arena: {shape: rectangle, width_m: 0.5, height_m: 0.4}\n"
                        "robots:\n  - {id: a, mode: sim}\n  - {id: b, mode: sim}\n"
                        "mocap: {source: sim, rate_hz: 20}\n"
                        "stop: {duration_s: " + std::to_string(duration_s) + ", coverage: 0.95}\n"
                        "sim: {seed: 3}\n"
                        "sweep:\n"
                        "  metric: coverage\n"
                        "  reps: 2\n"
                        "  grid:\n"
                        "    controller.impact_range_mm: [100, 200]\n"
                        "    controller.repel: [turn_back]\n"
                        "  thesis:\n    - {at: [100, turn_back], value: 423}\n",
                        "tiny.yaml");
}

std::vector<std::string> Lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SweepRunner, TinySweepEndToEndWritesRowsTableAndFigure) {
  const SweepSpec sweep = TinyCoverage(20.0);
  SweepOptions o;
  o.jobs = 2;
  o.out_dir = TempDir("e2e");
  o.progress = false;
  std::ostringstream progress;
  const SweepStats s = RunSweep(sweep, o, progress);
  EXPECT_EQ(s.trials, 4u);
  EXPECT_EQ(s.run, 4u);
  EXPECT_EQ(s.failed, 0u) << progress.str();
  const std::vector<std::string> lines = Lines(o.out_dir / "results.csv");
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0],
            "controller.impact_range_mm,controller.repel,rep,seed,t95_s,coverage_final,coverage_whole_final,sim_time_s,trial_wall_s");
  const ResultsTable t = ReadResults(o.out_dir / "results.csv", EmptyTable(sweep).param_columns,
                                     EmptyTable(sweep).metric_columns);
  ASSERT_EQ(t.rows.size(), 4u);
  for (const ResultRow& r : t.rows) {
    EXPECT_EQ(r.seed, TrialSeed(3, r.rep));
    // coverage_final (coverable area) above coverage_whole_final: the
    // wall-clearance band counts only in the latter and is barely swept.
    EXPECT_GT(*r.metrics[1], *r.metrics[2]);
    const double cov = *r.metrics[1];
    EXPECT_GT(cov, 0.05);
    EXPECT_LE(cov, 1.0);
    // 20 s cap: either T95 reached (then the run stopped there) or censored (empty) after 20 s.
    if (r.metrics[0]) {
      EXPECT_NEAR(*r.metrics[3], *r.metrics[0], 0.011);
    } else {
      EXPECT_NEAR(*r.metrics[3], 20.0, 0.011);
      EXPECT_LT(cov, 0.95);
    }
  }
  const auto files = WriteSweepOutputs(sweep, o.out_dir);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(o.out_dir / "figure.png"));
  const std::string md = MarkdownTable(sweep, t);
  EXPECT_NE(md.find("| 100 | turn_back | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 423 |"), std::string::npos) << md;
  EXPECT_NE(md.find(" of 2 |"), std::string::npos) << md;
}

TEST(SweepRunner, SameSeedSameNumbersWhateverTheJobCount) {
  const SweepSpec sweep = TinyCoverage(8.0);
  SweepOptions o;
  o.progress = false;
  o.reps = 2;
  std::ostringstream p;
  const auto d1 = TempDir("j1"), d2 = TempDir("j2");
  o.jobs = 1;
  o.out_dir = d1;
  RunSweep(sweep, o, p);
  o.jobs = 3;
  o.out_dir = d2;
  RunSweep(sweep, o, p);
  const ResultsTable e = EmptyTable(sweep);
  ResultsTable a = ReadResults(d1 / "results.csv", e.param_columns, e.metric_columns);
  ResultsTable b = ReadResults(d2 / "results.csv", e.param_columns, e.metric_columns);
  ASSERT_EQ(a.rows.size(), 4u);
  ASSERT_EQ(b.rows.size(), 4u);
  auto key = [](const ResultRow& r) { return TrialKey(r.params, r.rep); };
  auto by_key = [&](const ResultRow& x, const ResultRow& y) { return key(x) < key(y); };
  std::sort(a.rows.begin(), a.rows.end(), by_key);
  std::sort(b.rows.begin(), b.rows.end(), by_key);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(key(a.rows[i]), key(b.rows[i]));
    EXPECT_EQ(a.rows[i].seed, b.rows[i].seed);
    EXPECT_EQ(a.rows[i].metrics, b.rows[i].metrics) << key(a.rows[i]);
  }
  // Different reps differ (their seeds do).
  EXPECT_NE(a.rows[0].metrics, a.rows[1].metrics);
}

TEST(SweepRunner, RerunSkipsFinishedTrialsByParamsAndRep) {
  const SweepSpec sweep = TinyCoverage(5.0);
  SweepOptions o;
  o.progress = false;
  o.jobs = 2;
  o.out_dir = TempDir("resume");
  o.reps = 1;
  std::ostringstream p;
  SweepStats s = RunSweep(sweep, o, p);
  EXPECT_EQ(s.run, 2u);
  const std::vector<std::string> first = Lines(o.out_dir / "results.csv");
  // Same reps again: nothing to do, file unchanged.
  s = RunSweep(sweep, o, p);
  EXPECT_EQ(s.skipped, 2u);
  EXPECT_EQ(s.run, 0u);
  EXPECT_EQ(Lines(o.out_dir / "results.csv"), first);
  // More reps: only rep 1 runs; the rep 0 rows stay as they were.
  o.reps = 2;
  s = RunSweep(sweep, o, p);
  EXPECT_EQ(s.skipped, 2u);
  EXPECT_EQ(s.run, 2u);
  const std::vector<std::string> after = Lines(o.out_dir / "results.csv");
  ASSERT_EQ(after.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(after.begin(), after.begin() + 3), first);
  for (size_t i = 3; i < 5; ++i) EXPECT_NE(after[i].find(",1,"), std::string::npos) << after[i];
}

TEST(SweepRunner, MisrecognitionAndEscapeTrialsReportTheirColumns) {
  const SweepSpec mis = ParseSweepSpec(
      "trial: m\narena: {shape: rectangle, width_m: 0.5, height_m: 0.5}\nrobots:\n  - {id: a, mode: sim}\n"
      "stop: {duration_s: 60}\nsweep:\n  metric: misrecognition\n  grid: {sim.lux: [50]}\n",
      "m.yaml");
  const TrialMetrics m = RunSweepTrial(BuildTrialSpec(mis, ExpandGrid(mis)[0], 1), {MetricKind::kMisrecognition, 0.2});
  std::vector<std::string> names;
  for (const auto& [k, v] : m) names.push_back(k);
  EXPECT_EQ(names, MetricColumns(MetricKind::kMisrecognition));
  ASSERT_TRUE(m[4].second && m[5].second);
  EXPECT_GT(*m[4].second, 3.0);  // boundary collisions in a minute in a small box
  EXPECT_LE(*m[5].second, *m[4].second);
  ASSERT_TRUE(m[6].second);
  EXPECT_GT(*m[6].second, 0.2);  // 50 lux: p(misrecognition) ~ 0.7 by the camera fit

  const SweepSpec esc = ParseSweepSpec(
      "trial: e\narena: {shape: dead_end, theta_deg: 0}\n"
      "robots:\n  - {id: a, mode: sim, start: {x_m: -0.15, y_m: 0.0, yaw_deg: 0}}\n"
      "stop: {duration_s: 60}\nsweep:\n  metric: escape\n  grid: {arena.theta_deg: [0]}\n",
      "e.yaml");
  const TrialMetrics e = RunSweepTrial(BuildTrialSpec(esc, ExpandGrid(esc)[0], 1), {MetricKind::kEscape, 0.2});
  names.clear();
  for (const auto& [k, v] : e) names.push_back(k);
  EXPECT_EQ(names, MetricColumns(MetricKind::kEscape));
}

TEST(SweepRunner, MemoryTrialsCountRepelsByWhereTheyCameFrom) {
  const SweepSpec mem = ParseSweepSpec(
      "trial: mem\narena: {shape: rectangle, width_m: 0.5, height_m: 0.5}\n"
      "robots:\n  - {id: a, mode: sim}\n  - {id: b, mode: sim}\n  - {id: c, mode: sim}\n"
      "stop: {duration_s: 120}\nsweep:\n  metric: memory\n"
      "  grid: {controller.banned_repel_boundary: [false, true]}\n",
      "mem.yaml");
  const std::vector<GridPoint> points = ExpandGrid(mem);
  ASSERT_EQ(points.size(), 2u);
  auto column = [](const TrialMetrics& m, const std::string& name) {
    for (const auto& [k, v] : m) {
      if (k == name) return v;
    }
    ADD_FAILURE() << "no column " << name;
    return std::optional<double>();
  };
  const TrialMetrics robots_only = RunSweepTrial(BuildTrialSpec(mem, points[0], 1), {MetricKind::kMemory, 0.2});
  std::vector<std::string> names;
  for (const auto& [k, v] : robots_only) names.push_back(k);
  EXPECT_EQ(names, MetricColumns(MetricKind::kMemory));
  EXPECT_GT(column(robots_only, "repels_obstacle").value_or(0), 10.0);  // 3 robots, 2 min, a small box
  EXPECT_GT(column(robots_only, "points_boundary").value_or(0), 0.0);
  // The text's rule: only robot points are banned.
  EXPECT_EQ(column(robots_only, "repels_banned_boundary").value_or(-1), 0.0);
  const std::optional<double> share = column(robots_only, "banned_share");
  ASSERT_TRUE(share);
  EXPECT_GE(*share, 0.0);
  EXPECT_LT(*share, 1.0);

  // The appendix's rule: boundary points are banned too, and they are repelled.
  const TrialMetrics with_boundary = RunSweepTrial(BuildTrialSpec(mem, points[1], 1), {MetricKind::kMemory, 0.2});
  EXPECT_GT(column(with_boundary, "repels_banned_boundary").value_or(0), 0.0);
  EXPECT_LE(column(with_boundary, "repels_banned_boundary").value_or(0),
            column(with_boundary, "repels_banned").value_or(0));
  const double robot_min = 3 * column(with_boundary, "sim_time_s").value_or(0) / 60.0;
  EXPECT_DOUBLE_EQ(column(with_boundary, "banned_per_robot_min").value_or(-1),
                   column(with_boundary, "repels_banned").value_or(0) / robot_min);
}

TEST(SweepRunner, ProgressLineShowsCountsAndEta) {
  EXPECT_EQ(ProgressLine(0, 10, 0.0), "[..............................] 0/10   0% 0.0 s elapsed, ETA --");
  const std::string l = ProgressLine(5, 10, 10.0);
  EXPECT_NE(l.find("5/10"), std::string::npos) << l;
  EXPECT_NE(l.find("ETA 10 s"), std::string::npos) << l;
  EXPECT_EQ(l.substr(0, 17), "[###############.");
}

}  // namespace
}  // namespace swarm::sweep
