// What one trial per grid point can show, as the thesis ran its tables: a
// resampling over a sweep's reps. Each draw takes one trial at random from
// every group (a value of the swept key, e.g. robots.count 1..5) and asks
// whether that set of single trials shows a pattern: which group comes out
// largest (a "peak"), how far apart the largest and smallest are, and whether
// the groups come out in a reference's order (the thesis's). With no real
// dependence on the key, a peak at any one of k groups comes out about 1/k of
// the time; the draws measure it from our own trials' spread instead of
// assuming it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ground_station/sweep/sweep_spec.h"

namespace swarm::sweep {

struct SingleTrialOptions {
  size_t draws = 100000;
  uint64_t seed = 1;  // sim::Rng seed: the same draws on every platform
  // The reference values, one per group (the thesis's single trials), or empty.
  std::vector<double> reference;
};

struct SingleTrialChances {
  size_t draws = 0;
  // Per group: the share of draws in which its trial is the largest (ties
  // share the draw equally), and the spread of its single trials.
  std::vector<double> largest_share;
  std::vector<double> min, max;
  // With a reference: the share of draws whose largest minus smallest value
  // is at least the reference's (max - min), and the share that order every
  // pair of groups as the reference does (pairs it ties are free).
  std::optional<double> range_at_least_reference;
  std::optional<double> same_order_as_reference;
  std::optional<size_t> reference_largest;  // the reference's largest group
};

// `groups`: one vector of trial values per group, each non-empty.
// Throws std::invalid_argument for an empty group or a reference of another size.
SingleTrialChances DrawSingleTrials(const std::vector<std::vector<double>>& groups, const SingleTrialOptions& options);

struct SingleTrialsRequest {
  std::string column;  // results.csv metric column, e.g. "head_extent_product"
  double scale = 1.0;  // display scale (100 for %), the unit the spec's thesis values are in
  SingleTrialOptions draw;  // its reference is filled per series from the spec's thesis values
};

// Groups DIR/results.csv's values of `column` by the first swept key, one
// series per combination of the other keys (an empty cell of a censorable
// column, T95 or escape time, ranks above every observed value as in
// summary.h; of another column it is left out), draws single trials per series with the spec's thesis values as the
// reference (when every group of the series has a numeric one), and writes
// DIR/single_trials_<column>.md (the table and the chances) and .png (every
// trial as a dot, medians as bars, thesis as crosses). Returns the paths.
// Throws std::invalid_argument for an unknown column.
std::vector<std::filesystem::path> WriteSingleTrials(const SweepSpec& sweep, const std::filesystem::path& dir,
                                                     const SingleTrialsRequest& request);

}  // namespace swarm::sweep
