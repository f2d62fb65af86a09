// From a trial log to its report: read the log (read-only, so a growing log
// works too), analyse it (swarm_analysis) and write the report files
// (swarm_report) into a directory.
#pragma once

#include <string>

#include "analysis/trial_analysis.h"
#include "ground_station/report/report.h"

namespace swarm::orchestrator {

struct ReportRequest {
  std::string log_path;
  std::string out_dir;   // empty: the log's directory
  bool figures = true;   // PNGs
};

struct ReportOutcome {
  analysis::TrialAnalysis analysis;
  spec::TrialInfo info;
  report::ReportFiles files;
};

// Throws log::LogError (bad log) or std::runtime_error / std::invalid_argument
// (analysis or report failure) with a message naming the file.
ReportOutcome ReportFromLog(const ReportRequest& request);

}  // namespace swarm::orchestrator
