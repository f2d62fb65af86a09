#include "ground_station/sweep/sweep_spec.h"

#include <gtest/gtest.h>

namespace swarm::sweep {
namespace {

// Line numbers matter: keep the layout (line 1 = "trial: t").
const char* kBase =
    "trial: t\n"                                      // 1
    "arena: {shape: rectangle, width_m: 1.0, height_m: 1.0}\n"  // 2
    "robots:\n"                                       // 3
    "  - {id: a, mode: sim}\n"                        // 4
    "  - {id: b, mode: sim}\n"                        // 5
    "stop: {duration_s: 10}\n"                        // 6
    "sim: {seed: 7}\n";                               // 7

std::string WithSweep(const std::string& sweep) { return std::string(kBase) + sweep; }

spec::SpecError ErrorOf(const std::string& text) {
  try {
    ParseSweepSpec(text, "s.yaml");
  } catch (const spec::SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return spec::SpecError("", 0, 0, "", "");
}

TEST(SweepSpec, ParsesGridAndExpandsItFirstKeySlowest) {
  const SweepSpec s = ParseSweepSpec(WithSweep("sweep:\n"
                                               "  metric: coverage\n"
                                               "  reps: 3\n"
                                               "  grid:\n"
                                               "    controller.impact_range_mm: [100, 150, 200]\n"
                                               "    controller.memory_time_s: [60, 120]\n"),
                                     "s.yaml");
  EXPECT_EQ(s.metric, MetricKind::kCoverage);
  EXPECT_EQ(s.reps, 3);
  ASSERT_EQ(s.params.size(), 2u);
  EXPECT_EQ(s.params[0].key, "controller.impact_range_mm");
  EXPECT_EQ(s.params[0].line, 12);
  const std::vector<GridPoint> grid = ExpandGrid(s);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0].Label(s.params), "controller.impact_range_mm=100;controller.memory_time_s=60");
  EXPECT_EQ(grid[1].Label(s.params), "controller.impact_range_mm=100;controller.memory_time_s=120");
  EXPECT_EQ(grid[5].Label(s.params), "controller.impact_range_mm=200;controller.memory_time_s=120");
  EXPECT_EQ(s.base.robots.size(), 2u);
}

TEST(SweepSpec, BuildTrialSpecSetsTheValuesAndTheSeed) {
  const SweepSpec s = ParseSweepSpec(WithSweep("sweep:\n"
                                               "  metric: self_scale\n"
                                               "  grid:\n"
                                               "    robots.count: [1, 2]\n"
                                               "    controller.odometry: [time, encoder]\n"
                                               "    sim.lux: [147]\n"),
                                     "s.yaml");
  const std::vector<GridPoint> grid = ExpandGrid(s);
  ASSERT_EQ(grid.size(), 4u);
  const spec::TrialSpec t = BuildTrialSpec(s, grid[1], 12345);
  EXPECT_EQ(t.robots.size(), 1u);
  EXPECT_EQ(t.controller.odometry, wire::OdometryMode::kEncoder);
  EXPECT_DOUBLE_EQ(t.sim.lux, 147.0);
  EXPECT_EQ(t.sim.seed, 12345u);
  EXPECT_EQ(BuildTrialSpec(s, grid[2], 1).robots.size(), 2u);
  // A unit-suffixed key is converted by the trial loader as usual.
  const SweepSpec m = ParseSweepSpec(WithSweep("sweep:\n  metric: coverage\n  grid:\n"
                                               "    controller.memory_time_min: [1, 3]\n"),
                                     "s.yaml");
  EXPECT_DOUBLE_EQ(BuildTrialSpec(m, ExpandGrid(m)[1], 1).controller.memory_time_s, 180.0);
}

TEST(SweepSpec, TrialSeedIsPerRepAndSharedAcrossGridPoints) {
  EXPECT_EQ(TrialSeed(7, 0), TrialSeed(7, 0));
  EXPECT_NE(TrialSeed(7, 0), TrialSeed(7, 1));
  EXPECT_NE(TrialSeed(7, 0), TrialSeed(8, 0));
  EXPECT_LE(TrialSeed(7, 3), static_cast<uint64_t>(INT64_MAX));
}

TEST(SweepSpec, MissingSectionAndBadMetricNameTheKey) {
  spec::SpecError e = ErrorOf(kBase);
  EXPECT_EQ(e.key(), "sweep");
  e = ErrorOf(WithSweep("sweep:\n  metric: speed\n  grid: {sim.lux: [1]}\n"));
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.key(), "sweep.metric");
  e = ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid: {sim.lux: [1]}\n  rep: 3\n"));
  EXPECT_EQ(e.line(), 11);
  EXPECT_EQ(e.key(), "sweep.rep");
}

TEST(SweepSpec, AValueTheTrialLoaderRejectsIsReportedAtItsOwnLine) {
  spec::SpecError e = ErrorOf(WithSweep("sweep:\n"
                                        "  metric: coverage\n"
                                        "  grid:\n"
                                        "    controller.impact_range_mm:\n"
                                        "      - 100\n"
                                        "      - 9000\n"));
  EXPECT_EQ(e.line(), 13) << e.what();
  EXPECT_EQ(e.key(), "sweep.grid.controller.impact_range_mm");
  EXPECT_NE(std::string(e.what()).find("9000"), std::string::npos) << e.what();
  // A misspelt key: the trial loader's "unknown key", at the sweep entry.
  e = ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid:\n    controller.impact_rang_mm: [100]\n"));
  EXPECT_EQ(e.line(), 11) << e.what();
  EXPECT_EQ(e.key(), "sweep.grid.controller.impact_rang_mm");
}

TEST(SweepSpec, BaseSpecErrorsKeepTheirTrueLines) {
  const std::string text =
      "trial: t\n"
      "arena: {shape: rectangle, width_m: 1.0, height_m: 1.0}\n"
      "sweep:\n"
      "  metric: coverage\n"
      "  grid: {sim.lux: [100]}\n"
      "robots:\n"
      "  - {id: a, mode: simulated}\n"
      "stop: {duration_s: 10}\n";
  const spec::SpecError e = ErrorOf(text);
  EXPECT_EQ(e.line(), 7) << e.what();
  EXPECT_EQ(e.key(), "robots[0].mode");
}

TEST(SweepSpec, RejectsSeedsEmptyListsDuplicatesAndTooManyRobots) {
  EXPECT_EQ(ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid:\n    sim.seed: [1, 2]\n")).line(), 11);
  EXPECT_EQ(ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid:\n    sim.lux: []\n")).key(), "sweep.grid.sim.lux");
  EXPECT_EQ(ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid:\n    sim.lux: [100, 100]\n")).key(),
            "sweep.grid.sim.lux");
  const spec::SpecError e = ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid:\n    robots.count: [1, 3]\n"));
  EXPECT_EQ(e.key(), "sweep.grid.robots.count");
  EXPECT_NE(std::string(e.what()).find("[1, 2]"), std::string::npos) << e.what();
  EXPECT_EQ(ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid:\n    robots.0.id: [x]\n")).key(),
            "sweep.grid.robots.0.id");
}

TEST(SweepSpec, ThesisValuesMustNameGridValues) {
  const SweepSpec s = ParseSweepSpec(WithSweep("sweep:\n  metric: coverage\n  grid: {sim.lux: [147, 310]}\n"
                                               "  thesis:\n    - {at: [147], value: 46}\n"),
                                     "s.yaml");
  ASSERT_EQ(s.thesis.size(), 1u);
  EXPECT_EQ(s.thesis[0].value, "46");
  const spec::SpecError e = ErrorOf(WithSweep("sweep:\n  metric: coverage\n  grid: {sim.lux: [147, 310]}\n"
                                              "  thesis:\n    - {at: [200], value: 46}\n"));
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "sweep.thesis[0].at");
}

}  // namespace
}  // namespace swarm::sweep
