#include "analysis/coverage.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace swarm::analysis {
namespace {

constexpr int64_t kS = 1'000'000'000;

CoverageOptions Fine() {
  CoverageOptions o;
  o.cell_m = 0.002;
  o.robot_radius_m = 0.05;
  o.wall_clearance_m = 0.0;  // the whole arena is coverable
  return o;
}

double CoveredArea(const CoverageGrid& g) {
  return static_cast<double>(g.covered_cells()) * g.cell_m() * g.cell_m();
}

TEST(CoverageTest, StraightSweepCoversCapsuleArea) {
  // A disc of radius r swept along L covers 2 r L + pi r^2.
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), Fine());
  grid.Add("a", 0, 0.2, 0.25);
  grid.Add("a", kS / 10, 0.8, 0.25);
  const double r = 0.05, L = 0.6;
  const double expected = 2 * r * L + std::numbers::pi * r * r;
  EXPECT_NEAR(CoveredArea(grid), expected, 0.01 * expected);
  EXPECT_NEAR(grid.coverage(), expected / 0.5, 0.01 * expected / 0.5);
}

TEST(CoverageTest, ManySmallStepsEqualOneLongSweep) {
  CoverageGrid one(ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), Fine());
  CoverageGrid many(ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), Fine());
  one.Add("a", 0, 0.1, 0.1);
  one.Add("a", kS / 10, 0.9, 0.4);
  for (int i = 0; i <= 100; ++i) {
    many.Add("a", i * kS / 1000, 0.1 + 0.008 * i, 0.1 + 0.003 * i);
  }
  EXPECT_EQ(one.covered_cells(), many.covered_cells());
}

TEST(CoverageTest, DiagonalSweepIsNotJustDiscStamps) {
  // Poses 0.3 m apart in 0.1 s (within max_gap): the capsule, not two discs.
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 1.0), Fine());
  grid.Add("a", 0, 0.3, 0.3);
  grid.Add("a", kS / 10, 0.3 + 0.3 / std::sqrt(2.0), 0.3 + 0.3 / std::sqrt(2.0));
  const double r = 0.05;
  EXPECT_NEAR(CoveredArea(grid), 2 * r * 0.3 + std::numbers::pi * r * r, 0.001);
}

TEST(CoverageTest, CellsOutsideTheArenaDoNotCount) {
  // A disc centred on a corner: only a quarter of it lies inside.
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 1.0), Fine());
  grid.Add("a", 0, 0.0, 0.0);
  const double r = 0.05;
  EXPECT_NEAR(CoveredArea(grid), std::numbers::pi * r * r / 4, 0.03 * std::numbers::pi * r * r / 4);
}

TEST(CoverageTest, TriangleArenaCountsOnlyInsideCells) {
  ArenaPolygon tri{{{0, 0}, {1, 0}, {0, 1}}, {}};
  CoverageOptions o;
  o.cell_m = 0.005;
  CoverageGrid grid(tri, o);
  EXPECT_NEAR(static_cast<double>(grid.arena_cells()) * 0.005 * 0.005, 0.5, 0.005);
}

TEST(CoverageTest, HolesAreNotArena) {
  ArenaPolygon arena = ArenaPolygon::Rectangle(0, 0, 1, 1);
  arena.holes.push_back({{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}});
  CoverageOptions o;
  o.cell_m = 0.01;
  CoverageGrid grid(arena, o);
  EXPECT_EQ(grid.arena_cells(), 10000u - 2500u);
}

TEST(CoverageTest, DoesNotSweepAcrossALongGap) {
  CoverageOptions o = Fine();
  o.max_gap_s = 0.5;
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), o);
  grid.Add("a", 0, 0.2, 0.25);
  grid.Add("a", 2 * kS, 0.8, 0.25);  // 2 s later (occluded meanwhile): two discs only
  const double r = 0.05;
  EXPECT_NEAR(CoveredArea(grid), 2 * std::numbers::pi * r * r, 0.02 * 2 * std::numbers::pi * r * r);
}

TEST(CoverageTest, SubjectsSweepIndependently) {
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 1.0), Fine());
  grid.Add("a", 0, 0.2, 0.2);
  grid.Add("b", kS / 100, 0.8, 0.8);  // must not be swept from a's pose
  const double r = 0.05;
  EXPECT_NEAR(CoveredArea(grid), 2 * std::numbers::pi * r * r, 0.02 * 2 * std::numbers::pi * r * r);
}

TEST(CoverageTest, SamplesBeforeStartDoNotPaint) {
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 1.0), Fine());
  grid.Add("a", -kS, 0.5, 0.5);
  EXPECT_EQ(grid.covered_cells(), 0u);
}

TEST(CoverageTest, T95FromALawnmowerSweep) {
  // Rows 0.1 m apart with r = 0.05 tile a 1 x 1 m arena; 0.1 m/s.
  CoverageOptions o;
  o.cell_m = 0.01;
  o.robot_radius_m = 0.0501;
  o.wall_clearance_m = 0.0;
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1, 1), o);
  int64_t t = 0;
  const int64_t dt = kS / 10;  // 1 cm per sample
  for (int row = 0; row < 10; ++row) {
    const double y = 0.05 + 0.1 * row;
    for (int k = 0; k <= 100; ++k) {
      const double x = row % 2 == 0 ? 0.01 * k : 1.0 - 0.01 * k;
      grid.Add("a", t, x, y);
      t += dt;
    }
  }
  grid.Finish(t);
  EXPECT_NEAR(grid.coverage(), 1.0, 1e-9);
  ASSERT_TRUE(grid.t_target_s().has_value());
  // C grows ~0.1 per row of 10.1 s; 0.95 is reached halfway along row 10.
  EXPECT_GT(*grid.t_target_s(), 9 * 10.1 + 2.0);
  EXPECT_LT(*grid.t_target_s(), 9 * 10.1 + 8.0);
  // The series is monotone and ends at the final coverage.
  for (size_t i = 1; i < grid.series().size(); ++i) {
    EXPECT_GE(grid.series()[i].coverage, grid.series()[i - 1].coverage);
    EXPECT_GT(grid.series()[i].t_s, grid.series()[i - 1].t_s);
  }
  EXPECT_DOUBLE_EQ(grid.series().back().coverage, 1.0);
}

TEST(CoverageTest, T95IsEmptyWhenNeverReached) {
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1, 1), CoverageOptions{});
  grid.Add("a", 0, 0.5, 0.5);
  grid.Finish(10 * kS);
  EXPECT_FALSE(grid.t_target_s().has_value());
  EXPECT_EQ(grid.series().back().t_s, 10.0);
}

TEST(CoverageTest, BadOptionsNameTheField) {
  CoverageOptions o;
  o.cell_m = 0.0;
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1, 1), o); }, "coverage.cell_m"));
  EXPECT_THROW(CoverageGrid(ArenaPolygon{}, CoverageOptions{}), std::invalid_argument);
}

TEST(CoverageTest, WallClearanceBandIsLeftOutOfTheCoverableArea) {
  // 1 x 0.5 m with a 3 cm band: coverable 0.94 x 0.44 m (9.8 % of the
  // thesis arena is such a band; here 17.3 %).
  CoverageOptions o = Fine();
  o.cell_m = 0.005;
  o.wall_clearance_m = 0.03;
  CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), o);
  const double cell2 = o.cell_m * o.cell_m;
  EXPECT_NEAR(static_cast<double>(grid.coverable_cells()) * cell2, 0.94 * 0.44, 0.01 * 0.94 * 0.44);
  EXPECT_NEAR(static_cast<double>(grid.arena_cells()) * cell2, 0.5, 1e-9);
  EXPECT_TRUE(grid.InArena(0, 0));
  EXPECT_FALSE(grid.Coverable(0, 0));
  EXPECT_TRUE(grid.Coverable(grid.cols() / 2, grid.rows() / 2));
  // A body kept 3 cm + r off every wall (its edge 3 cm off) sweeps the
  // whole coverable area and none of the band: 100 % coverable.
  const double r = o.robot_radius_m, m = 0.03 + r;
  int64_t t = 0;
  for (double y = m; y <= 0.5 - m + 1e-9; y += 0.05) {
    grid.Add("a", t += kS / 100, m, y);
    grid.Add("a", t += kS / 100, 1.0 - m, y);
    grid.Add("a", t += kS / 10, 1.0 - m, y);  // a pause: the next row starts afresh
    grid.Add("a", t += kS, m, y + 0.05 > 0.5 - m ? 0.5 - m : y + 0.05);
  }
  grid.Add("a", t += kS / 100, 1.0 - m, 0.5 - m);
  // All but the coverable area's four corners, which a disc in the corner
  // cannot reach: 4 (1 - pi/4) r^2.
  const double corners = 4 * (1 - std::numbers::pi / 4) * r * r;
  EXPECT_NEAR(grid.coverage(), 1.0 - corners / (0.94 * 0.44), 0.005);  // 5 mm cells
  EXPECT_NEAR(grid.coverage_whole(), (0.94 * 0.44 - corners) / 0.5, 0.005);
  EXPECT_EQ(grid.covered_cells(), grid.covered_coverable_cells());  // nothing in the band
  EXPECT_TRUE(grid.t_target_s().has_value());
}

TEST(CoverageTest, HolesHaveAClearanceBandToo) {
  CoverageOptions o = Fine();
  o.cell_m = 0.005;
  o.wall_clearance_m = 0.02;
  ArenaPolygon arena = ArenaPolygon::Rectangle(0, 0, 1.0, 1.0);
  arena.holes.push_back({{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}});
  CoverageGrid grid(arena, o);
  const double outer_band = 1.0 - 0.96 * 0.96;
  const double hole_band = 0.24 * 0.24 - 0.2 * 0.2;  // less its rounded corners (0.3 cm^2)
  const double coverable = 1.0 - 0.2 * 0.2 - outer_band - hole_band;
  EXPECT_NEAR(static_cast<double>(grid.coverable_cells()) * o.cell_m * o.cell_m, coverable, 0.01 * coverable);
  EXPECT_NEAR(DistanceToWalls(arena, 0.5, 0.3), 0.1, 1e-12);
  EXPECT_NEAR(DistanceToWalls(arena, 0.05, 0.5), 0.05, 1e-12);
}

TEST(CoverageTest, ClearanceThatLeavesNothingThrows) {
  CoverageOptions o = Fine();
  o.wall_clearance_m = 0.3;
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { CoverageGrid grid(ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), o); }, "wall_clearance_m"));
  o.wall_clearance_m = -0.01;
  EXPECT_THROW(CoverageGrid(ArenaPolygon::Rectangle(0, 0, 1.0, 0.5), o), std::invalid_argument);
}

TEST(CoverageTest, LevelsOffBelowTheTarget) {
  std::vector<CoveragePoint> flat, rising, reached, short_trial;
  for (int t = 0; t <= 900; t += 10) {
    flat.push_back({double(t), std::min(0.898, 0.002 * t)});   // 89.8 % from 449 s on
    rising.push_back({double(t), 0.001 * t});                  // 90 % and still climbing
    reached.push_back({double(t), std::min(0.96, 0.002 * t)});
  }
  for (int t = 0; t <= 50; t += 10) short_trial.push_back({double(t), 0.3});
  EXPECT_TRUE(CoverageLevelsOffBelow(flat, 0.95));
  EXPECT_FALSE(CoverageLevelsOffBelow(rising, 0.95));
  EXPECT_FALSE(CoverageLevelsOffBelow(reached, 0.95));
  EXPECT_FALSE(CoverageLevelsOffBelow(short_trial, 0.95));  // too short to tell
}

}  // namespace
}  // namespace swarm::analysis
