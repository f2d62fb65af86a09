// report.html: the trial's figures and tables on one page, linking the other
// report files (relative links, so the run directory can be moved).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ground_station/report/report.h"

namespace swarm::report {

// Writes report.html into `dir`. `files` lists what was written before it
// (its CSVs are linked); `robot_pngs` are the per-robot figures, in order.
// Throws std::runtime_error naming the file when it cannot be written.
void WriteHtmlReport(const analysis::TrialAnalysis& a, const spec::TrialInfo& trial, const std::filesystem::path& dir,
                     const ReportOptions& options, const std::vector<std::string>& robot_pngs, ReportFiles& files);

}  // namespace swarm::report
