// The trial report: from a TrialAnalysis (analysis) and the trial's
// TrialInfo (spec/trial_info.h), writes into one directory (runs/<trial>/):
//   summary.json      docs/design.md section 9's keys (t95_s, coverage_final, arena, robots{...}) and more
//   coverage.csv      C(t) series                      t_s, coverage
//   alignment.csv     per robot alignment results
//   events.csv        per robot event counts, misrecognition, escapes
//   collisions.csv    every classified collision judged against truth
//   escapes.csv       every escape episode
//   clocks.csv        every source's clock offset and rate
//   trajectories.csv  every associated sample: truth and aligned dead reckoning
//   coverage.png, coverage_map.png, robot_<id>.png, errors.png
//   report.html       ties them together with relative links
// The log (log.db) is the recorder's; the report only links to it.
// analysis/README.md documents every file and column. One writer a file:
// summary_json.cpp, csv_tables.h, figure_files.h (figures.h draws),
// html_report.h, console_table.cpp (the terminal table).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/trial_analysis.h"
#include "spec/trial_info.h"

namespace swarm::report {

struct ReportOptions {
  bool figures = true;           // PNGs (the slow part); false: JSON/CSV/HTML only
  bool trajectories_csv = true;  // the per-sample trajectories.csv
  int figure_width_px = 1000;
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

// Files written, relative to the report directory, in writing order.
struct ReportFiles {
  std::filesystem::path dir;
  std::vector<std::string> files;
};

// Writes the report into `dir` (created if missing). Throws
// std::runtime_error naming the file when one cannot be written.
ReportFiles WriteReport(const analysis::TrialAnalysis& analysis, const spec::TrialInfo& trial,
                        const std::filesystem::path& dir, const ReportOptions& options = {});

// summary.json's text.
std::string SummaryJson(const analysis::TrialAnalysis& analysis, const spec::TrialInfo& trial);

// The end-of-run table `swarm-gs run` prints: trial line, then one row per robot.
void PrintSummaryTable(std::ostream& out, const analysis::TrialAnalysis& analysis, const spec::TrialInfo& trial);

// A robot id made safe for a file name ([A-Za-z0-9_.-], others become '_').
std::string FileSafe(const std::string& id);

}  // namespace swarm::report
