// The report's PNG figures (figures.h draws them): coverage.png,
// coverage_map.png, errors.png and, per robot, self_map_<id>.png and
// robot_<id>.png.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ground_station/report/report.h"

namespace swarm::report {

// Draws and writes every figure into `dir` (two threads), listing each in
// `files` in a fixed order. Returns the per-robot figures' names, in order.
// Throws std::runtime_error naming the file when one cannot be written.
std::vector<std::string> WriteFigurePngs(const analysis::TrialAnalysis& a, const spec::TrialInfo& trial,
                                         const std::filesystem::path& dir, const ReportOptions& options,
                                         ReportFiles& files);

}  // namespace swarm::report
