// A sweep spec: a base trial spec (ground_station/README.md's schema) plus a
// `sweep:` section naming the parameters to vary by their trial-spec keys
// (`controller.impact_range_mm`, `sim.lux`, `arena.theta_deg`, ... and the
// special `robots.count`: the first N slots of `robots:`), each with a list of
// values; the full grid (cartesian product) is run `reps` times.
//
//   sweep:
//     metric: coverage             # coverage | misrecognition | self_scale | escape | memory
//     reps: 20                     # default repetitions (swarm-gs sweep --reps overrides)
//     grid:
//       controller.impact_range_mm: [100, 150, 200]
//       controller.memory_time_s: [60, 120, 180]
//     figure: curves               # curves (default) | coverage_maps
//     escape_distance_m: 0.2       # escape metric: distance from the first dead-end contact
//     thesis:                      # the thesis's numbers, shown beside ours
//       - {at: [100, 60], value: 423}
//
// Every problem is a spec::SpecError naming the file, the line and the key:
// the base spec is parsed in place (the sweep section blanked, so lines stay
// true), and every grid point is built once at load time so a value the trial
// loader rejects is reported at the sweep value's own line.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "spec/spec_error.h"
#include "spec/trial_spec.h"

namespace swarm::sweep {

enum class MetricKind { kCoverage, kMisrecognition, kSelfScale, kEscape, kMemory };
const char* MetricName(MetricKind kind);

enum class FigureKind { kCurves, kCoverageMaps };

// One swept key and its values, as YAML scalars (their text is what the
// results file and the tables show).
struct SweepParam {
  std::string key;                  // trial-spec key path, e.g. "controller.memory_time_s"
  std::vector<std::string> values;  // scalar texts, in the spec's order
  std::vector<YAML::Node> nodes;    // the value nodes (type and tag kept)
  int line = 0;                     // 1-based line of the key in the sweep file
  std::vector<int> value_lines;     // 1-based line of each value
  std::vector<int> value_columns;   // 1-based column of each value
};

// One point of the grid: the value index of every SweepParam, in spec order.
struct GridPoint {
  std::vector<size_t> index;
  // "key=value;key=value" in param order: the point's part of a trial key.
  std::string Label(const std::vector<SweepParam>& params) const;
  std::vector<std::string> Values(const std::vector<SweepParam>& params) const;
};

// A number of the thesis for one grid point, shown beside ours.
struct ThesisValue {
  std::vector<std::string> at;  // one value text per swept param
  std::string value;            // as written ("423", "NA", "2.43")
};

struct SweepSpec {
  std::string source_path;
  std::string text;      // the sweep file's text as read (shards and merges compare its hash)
  spec::TrialSpec base;  // the base trial spec, validated
  MetricKind metric = MetricKind::kCoverage;
  int reps = 10;
  std::vector<SweepParam> params;
  FigureKind figure = FigureKind::kCurves;
  double escape_distance_m = 0.20;
  std::vector<ThesisValue> thesis;
  // The base spec's YAML without the sweep section (for building grid points).
  YAML::Node base_yaml;
};

// Reads and validates a sweep spec. Throws spec::SpecError (file:line:key).
SweepSpec LoadSweepSpec(const std::string& path);
SweepSpec ParseSweepSpec(const std::string& text, const std::string& source_name = "<string>");

// Every grid point, the first param varying slowest.
std::vector<GridPoint> ExpandGrid(const SweepSpec& sweep);

// The trial spec of one grid point and repetition: the base with the point's
// values set and sim.seed = `seed`. Throws spec::SpecError at the sweep
// value's line when the trial loader rejects the combination.
spec::TrialSpec BuildTrialSpec(const SweepSpec& sweep, const GridPoint& point, uint64_t seed);

// The seed of repetition `rep`: the same for every grid point of one rep
// (common random numbers: the grid points of a rep share start poses and
// error draws), different across reps. Derived from the base spec's sim.seed.
uint64_t TrialSeed(uint64_t base_seed, int rep);

}  // namespace swarm::sweep
