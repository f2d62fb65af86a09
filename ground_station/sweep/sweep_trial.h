// One trial of a sweep, in batch mode (sim_agents' RunBatch: world and
// controllers in-process, no DDS, as fast as one core goes), measured with the
// ground station's own analysis (coverage grid, alignment, event judging).
// Deterministic: same trial spec (seed included), same numbers.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/trial_analysis.h"
#include "spec/trial_spec.h"
#include "ground_station/sweep/sweep_spec.h"

namespace swarm::sweep {

// The metric columns of results.csv for a metric kind, after `rep` and
// `seed`; the first is always `t95_s` (empty when C never reached 95 %).
// Coverage is on the coverable area (the base spec's analysis.wall_clearance_mm).
//   every kind:      t95_s, coverage_final, coverage_whole_final (the whole arena,
//                    the clearance band included), sim_time_s
//   misrecognition:  boundary_collisions (judged, truly boundary), boundary_misrecognised
//                    (classified robot), misrecognition_rate (their ratio: thesis Table 4-2),
//                    robot_collisions, robot_as_boundary
//   self_scale:      robots, aligned_robots, scale, extent_ratio_x, extent_ratio_y,
//                    extent_product (x * y: Table 4-3's "error ratio"), ate_rmse_m
//                    (means over the trial's aligned robots)
//   escape:          entered (1: a contact inside the dead end, x >= -robot radius),
//                    escaped, escape_s (empty when censored: never escaped), contacts
//   memory:          analysis::MemoryActivity summed over the robots until the stop
//                    (points_robot, points_boundary, points_duplicate, points_forgotten,
//                    repels_obstacle, repels_banned, repels_banned_boundary), banned_share
//                    (banned / (banned + obstacle) repels) and banned_per_robot_min
std::vector<std::string> MetricColumns(MetricKind kind);

// Column name -> value; nullopt is an empty cell.
using TrialMetrics = std::vector<std::pair<std::string, std::optional<double>>>;

struct TrialSettings {
  MetricKind metric = MetricKind::kCoverage;
  double escape_distance_m = 0.20;  // analysis::EventOptions::escape_distance_m for kEscape
};

// Runs the trial and returns MetricColumns(settings.metric) in order. The run
// lasts spec.stop.duration_s of sim time, or until coverage (of the coverable
// area) >= spec.stop.coverage.
// Throws std::invalid_argument for a spec the simulator rejects.
TrialMetrics RunSweepTrial(const spec::TrialSpec& spec, const TrialSettings& settings);

// The full analysis of one trial (for the coverage-map figures).
analysis::TrialAnalysis AnalyzeSweepTrial(const spec::TrialSpec& spec, const TrialSettings& settings);

}  // namespace swarm::sweep
