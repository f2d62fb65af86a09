#include "ground_station/report/report.h"

#include <stdexcept>
#include <system_error>

#include "ground_station/report/csv_tables.h"
#include "ground_station/report/figure_files.h"
#include "ground_station/report/html_report.h"
#include "ground_station/report/report_file.h"

namespace swarm::report {

void ReportOptions::Validate() const {
  if (figure_width_px < 600 || figure_width_px > 4000) {
    throw std::invalid_argument("report.figure_width_px must be in [600, 4000]");
  }
}

std::string FileSafe(const std::string& id) {
  std::string out = id.empty() ? std::string("_") : id;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) c = '_';
  }
  if (out[0] == '.') out[0] = '_';
  return out;
}

ReportFiles WriteReport(const analysis::TrialAnalysis& a, const spec::TrialInfo& trial, const std::filesystem::path& dir,
                        const ReportOptions& options) {
  options.Validate();
  ReportFiles files;
  files.dir = dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create report directory " + dir.string() + ": " + ec.message());
  {
    ReportFile f(dir, "summary.json", files);
    f.out() << SummaryJson(a, trial);
    f.Close();
  }
  WriteCsvTables(a, dir, options, files);
  std::vector<std::string> robot_pngs;
  if (options.figures) robot_pngs = WriteFigurePngs(a, trial, dir, options, files);
  WriteHtmlReport(a, trial, dir, options, robot_pngs, files);
  return files;
}

}  // namespace swarm::report
