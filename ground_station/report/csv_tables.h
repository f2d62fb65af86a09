// The report's CSV tables (columns documented in analysis/README.md):
//   coverage.csv, alignment.csv, events.csv, collisions.csv, escapes.csv,
//   clocks.csv and, with ReportOptions::trajectories_csv, trajectories.csv.
// Times in s since START, positions in m in the mocap frame; an empty field
// is a missing value.
#pragma once

#include <filesystem>

#include "ground_station/report/report.h"

namespace swarm::report {

// Writes every table into `dir`, listing each in `files`. Throws
// std::runtime_error naming the file when one cannot be written.
void WriteCsvTables(const analysis::TrialAnalysis& a, const std::filesystem::path& dir, const ReportOptions& options,
                    ReportFiles& files);

}  // namespace swarm::report
