#include "ground_station/orchestrator/report_runner.h"

#include <filesystem>

#include "ground_station/log/log_reader.h"
#include "spec/analysis_options.h"

namespace swarm::orchestrator {

ReportOutcome ReportFromLog(const ReportRequest& request) {
  namespace fs = std::filesystem;
  log::LogReader reader(request.log_path);
  const analysis::TrialData data = reader.ReadTrialData();
  if (data.arena.vertices.size() < 3) {
    throw std::runtime_error("log '" + request.log_path + "' has no arena (no trial row): was it recorded by swarm-gs?");
  }
  const std::optional<log::TrialRow> trial = reader.Trial();
  ReportOutcome out;
  out.info.log_file = "log.db";
  if (trial) {
    out.info.trial_id = trial->trial_id;
    out.info.spec_path = trial->spec_path;
    out.info.dds_vendor = trial->dds_vendor;
    out.info.seed = static_cast<uint64_t>(trial->seed);
    out.info.sim_speed = trial->sim_speed;
    out.info.stop_reason = trial->stop_ns ? trial->stop_reason : "running or crashed (no stop recorded)";
  }
  out.info.logged_params = reader.TrialParams();
  out.analysis = analysis::AnalyzeTrial(data, spec::AnalysisOptionsForSpecText(trial ? trial->spec_text : ""));
  const fs::path dir = request.out_dir.empty() ? fs::path(request.log_path).parent_path() : fs::path(request.out_dir);
  // The report links log.db; say where it really is when it lives elsewhere.
  if (fs::absolute(dir) != fs::absolute(fs::path(request.log_path).parent_path()) ||
      fs::path(request.log_path).filename() != "log.db") {
    out.info.log_file = fs::relative(fs::absolute(request.log_path), fs::absolute(dir.empty() ? "." : dir)).string();
  }
  report::ReportOptions options;
  options.figures = request.figures;
  out.files = report::WriteReport(out.analysis, out.info, dir.empty() ? fs::path(".") : dir, options);
  return out;
}

}  // namespace swarm::orchestrator
