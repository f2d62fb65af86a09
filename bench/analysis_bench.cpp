// analysis_bench: time the whole report path (analysis + every report file)
// on a synthetic 10-minute, 5-robot log (100 Hz mocap, 20 Hz telemetry).
// Prints one line: report_s=X analysis_s=Y write_s=Z cpu_s=C truth=N odom=M
// (wall seconds; cpu_s is this process's CPU time for the same span, which
// shows how much of the wall time a loaded machine added).
// Run by bench/recorder.sh; asserts nothing.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <string>

#include "analysis/synthetic_trial.h"
#include "analysis/trial_analysis.h"
#include "ground_station/report/report.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path out = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "swarm_analysis_bench";
  swarm::analysis::SyntheticTrialOptions o;
  o.robots = 5;
  o.duration_s = 600;
  o.mocap_hz = 100;
  o.telemetry_hz = 20;
  o.odom_scale_x = 1.3;
  o.odom_scale_y = 1.2;
  o.occluded_fraction = 0.02;
  o.misclassify_fraction = 0.2;
  const swarm::analysis::TrialData data = swarm::analysis::MakeSyntheticTrial(o);
  swarm::spec::TrialInfo trial;
  trial.trial_id = "bench";

  using Clock = std::chrono::steady_clock;
  const std::clock_t cpu0 = std::clock();
  const auto t0 = Clock::now();
  const auto analysis = swarm::analysis::AnalyzeTrial(data, swarm::analysis::AnalysisOptions{});
  const auto t1 = Clock::now();
  swarm::report::WriteReport(analysis, trial, out);
  const auto t2 = Clock::now();
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double analysis_s = std::chrono::duration<double>(t1 - t0).count();
  const double write_s = std::chrono::duration<double>(t2 - t1).count();
  std::printf("report_s=%.3f analysis_s=%.3f write_s=%.3f cpu_s=%.3f truth=%zu odom=%zu\n", analysis_s + write_s,
              analysis_s, write_s, cpu_s, data.truth.size(), data.odom.size());
  if (argc <= 1) fs::remove_all(out);
  return 0;
}
