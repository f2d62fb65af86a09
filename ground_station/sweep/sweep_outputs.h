// From a sweep's results.csv to its tables and figures, written beside it:
//   table.md          one row per grid point: the swept values, reps, censored
//                     count, median [IQR] of the experiment's metrics (summary.h
//                     says how censoring is handled), and the thesis's number
//   figure.png        (figure: curves) the main metric's median and IQR against
//                     the first swept key, one series per combination of the
//                     others, thesis numbers as crosses
//   coverage_maps.png (figure: coverage_maps) each grid point's coverage map of
//                     rep 0 (re-run from its seed), side by side, drawn by the
//                     report library's DrawCoverageMap
// Plotting uses ground_station/report's plot helpers (Axes, Legend, ...).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ground_station/sweep/results_csv.h"
#include "ground_station/sweep/sweep_spec.h"

namespace swarm::sweep {

// The metric a table row leads with and the figure plots.
struct MainMetric {
  std::string column;  // results.csv column
  std::string label;   // e.g. "T95 (s)"
  bool censorable = false;  // empty cells are censored at the duration cap
  double scale = 1.0;       // display scale (1 or 100 for %)
  int digits = 0;
};
std::vector<MainMetric> TableMetrics(const SweepSpec& sweep);  // the first is the figure's

// The thesis's number at a grid point (its values, in param order) as
// written in the spec, or "" when it gives none.
std::string ThesisAt(const SweepSpec& sweep, const std::vector<std::string>& values);

// The markdown table (text).
std::string MarkdownTable(const SweepSpec& sweep, const ResultsTable& results);

struct OutputOptions {
  bool figures = true;
  int jobs = 2;  // for the coverage-map re-runs
};

// Reads DIR/results.csv, writes the files above; returns their paths.
std::vector<std::filesystem::path> WriteSweepOutputs(const SweepSpec& sweep, const std::filesystem::path& dir,
                                                     const OutputOptions& options = {});

}  // namespace swarm::sweep
