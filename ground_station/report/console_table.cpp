// The end-of-run table `swarm-gs run` and `swarm-gs report` print.
#include <cstdio>
#include <ostream>
#include <string>

#include "ground_station/report/report.h"
#include "ground_station/report/report_text.h"
#include "idl/wire_names.h"

namespace swarm::report {

void PrintSummaryTable(std::ostream& out, const analysis::TrialAnalysis& a, const spec::TrialInfo& trial) {
  char line[256];
  std::snprintf(line, sizeof line, "trial %s: %.1f s, coverage %.1f %% (whole arena %.1f %%), T95 %s\n",
                trial.trial_id.c_str(), a.duration_s, 100 * a.coverage_final, 100 * a.coverage_whole_final,
                a.t95_s ? Opt("%.1f s", a.t95_s).c_str() : "not reached");
  out << line;
  if (a.coverage_levelled_off) out << CoverageLevelledOffText(a) << "\n";
  std::snprintf(line, sizeof line, "%-12s %-4s %7s %6s %6s %7s %7s %8s %8s %9s %7s %7s\n", "robot", "kind", "pairs",
                "scale", "s_whl", "ext_x", "ext_y", "ate_m", "drift", "coll R/B", "misrec", "esc_s");
  out << line;
  for (const analysis::RobotResult& r : a.robots) {
    const auto& al = r.alignment;
    const auto& ev = r.events;
    const std::string coll = std::to_string(ev.collisions_robot) + "/" + std::to_string(ev.collisions_boundary);
    std::snprintf(line, sizeof line, "%-12s %-4s %7zu %6s %6s %7s %7s %8s %8s %9s %7s %7s%s\n", r.agent.robot_id.c_str(),
                  wire::EnumName(r.agent.kind), al.pairs, Opt("%.3f", al.scale).c_str(), Opt("%.3f", al.scale_whole).c_str(),
                  Opt("%.0f%%", al.extent_ratio_x, 100).c_str(), Opt("%.0f%%", al.extent_ratio_y, 100).c_str(),
                  Opt("%.3f", al.ate_rmse_m).c_str(), Opt("%.3f", al.drift_per_m).c_str(), coll.c_str(),
                  Opt("%.0f%%", ev.misrecognition_rate, 100).c_str(), Opt("%.1f", ev.escape_mean_s).c_str(),
                  al.status == analysis::AlignmentStatus::kOk
                      ? ""
                      : ("  (" + std::string(analysis::ToString(al.status)) + ")").c_str());
    out << line;
  }
}

}  // namespace swarm::report
