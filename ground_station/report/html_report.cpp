#include "ground_station/report/html_report.h"

#include <cstdio>
#include <optional>
#include <ostream>

#include "ground_station/report/report_file.h"
#include "ground_station/report/report_text.h"
#include "idl/wire_names.h"

namespace swarm::report {
namespace {

using analysis::RobotResult;
using analysis::TrialAnalysis;

void WriteHead(std::ostream& o, const spec::TrialInfo& trial) {
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>Trial "
    << Html(trial.trial_id) << "</title>\n<style>\n"
    << "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}\n"
    << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right;white-space:nowrap}\n"
    << "th{background:#f0f0f0}td:first-child,th:first-child{text-align:left}img{max-width:100%;border:1px solid #eee}\n"
    << ".warn{background:#fff3cd;border:1px solid #e0c060;padding:6px}\n"
    << "</style></head><body>\n";
}

// One name/value row of a two-column table.
void Row(std::ostream& o, const std::string& k, const std::string& v) {
  o << "<tr><td>" << Html(k) << "</td><td>" << Html(v) << "</td></tr>\n";
}

// The headline figures and how the trial ran.
void WriteTrialTable(std::ostream& o, const TrialAnalysis& a, const spec::TrialInfo& trial) {
  o << "<h1>Trial " << Html(trial.trial_id) << "</h1>\n<table>\n";
  Row(o, "T95 (s since START)", Opt("%.1f", a.t95_s));
  Row(o, "final coverage (coverable area)", Opt("%.2f %%", a.coverage_final, 100.0));
  Row(o, "final coverage (whole arena)", Opt("%.2f %%", a.coverage_whole_final, 100.0));
  Row(o, "wall clearance (mm)", Opt("%.0f", a.coverage->wall_clearance_m(), 1000.0));
  Row(o, "duration (s)", Opt("%.1f", a.duration_s));
  char arena[160];
  std::snprintf(arena, sizeof arena, "[%.3f, %.3f] x [%.3f, %.3f] m (mocap frame)", a.bounds.x_min_m, a.bounds.x_max_m,
                a.bounds.y_min_m, a.bounds.y_max_m);
  Row(o, "arena", arena);
  Row(o, "clock rule", a.clock.shared() ? "shared sim clock (tau = t_ns)" : "per-source offsets from recv_ns");
  if (!trial.spec_path.empty()) Row(o, "spec", trial.spec_path);
  if (!trial.dds_vendor.empty()) Row(o, "DDS vendor", trial.dds_vendor);
  Row(o, "seed", std::to_string(trial.seed));
  if (trial.sim_speed) Row(o, "sim speed", Opt("%gx", trial.sim_speed));
  if (!trial.stop_reason.empty()) Row(o, "stop reason", trial.stop_reason);
  o << "</table>\n";
}

// Links to summary.json, the CSVs written so far and the log.
void WriteDataLinks(std::ostream& o, const spec::TrialInfo& trial, const ReportFiles& files) {
  o << "<p>Data: <a href=\"summary.json\">summary.json</a>";
  for (const std::string& name : files.files) {
    if (name.size() > 4 && name.substr(name.size() - 4) == ".csv") o << " &middot; <a href=\"" << name << "\">" << name << "</a>";
  }
  o << " &middot; <a href=\"" << Html(trial.log_file) << "\">" << Html(trial.log_file) << "</a> (SQLite log)</p>\n";
}

void WriteCoverageSection(std::ostream& o, const TrialAnalysis& a, const ReportOptions& options) {
  o << "<h2>Coverage</h2>\n";
  o << "<p>Coverage, T95 and the stop condition are on the coverable area: the arena minus the "
    << Opt("%.0f", a.coverage->wall_clearance_m(), 1000.0)
    << " mm band along the walls that the IR stand-off keeps bodies off (grey on the map).</p>\n";
  if (a.coverage_levelled_off) o << "<p class=\"warn\"><b>Warning:</b> " << Html(CoverageLevelledOffText(a)) << ".</p>\n";
  if (options.figures) {
    o << "<p><img src=\"coverage.png\" alt=\"coverage curve\"></p>\n<p><img src=\"coverage_map.png\" alt=\"coverage map\"></p>\n";
  }
}

void WriteLocalisationTable(std::ostream& o, const TrialAnalysis& a) {
  o << "<h2>Localisation error (dead reckoning vs truth)</h2>\n<table><tr><th>robot</th><th>kind</th><th>status</th>"
       "<th>pairs</th><th title=\"median of Sim(2) fits over 60 s windows\">scale s</th>"
       "<th title=\"one Sim(2) fit over the whole trial\">scale s, whole</th>"
       "<th>extent ratio x</th><th>extent ratio y</th><th>x&middot;y</th>"
       "<th>ATE SE(2) (m)</th><th>ATE Sim(2) (m)</th><th>drift (m/m)</th></tr>\n";
  for (const RobotResult& r : a.robots) {
    const auto& al = r.alignment;
    std::optional<double> area;
    if (al.extent_ratio_x && al.extent_ratio_y) area = *al.extent_ratio_x * *al.extent_ratio_y;
    o << "<tr><td>" << Html(r.agent.robot_id) << "</td><td>" << wire::EnumName(r.agent.kind) << "</td><td title=\""
      << Html(al.detail) << "\">" << analysis::ToString(al.status) << "</td><td>" << al.pairs << "</td><td>"
      << Opt("%.3f", al.scale) << "</td><td>" << Opt("%.3f", al.scale_whole) << "</td><td>"
      << Opt("%.0f %%", al.extent_ratio_x, 100) << "</td><td>"
      << Opt("%.0f %%", al.extent_ratio_y, 100) << "</td><td>" << Opt("%.0f %%", area, 100) << "</td><td>"
      << Opt("%.3f", al.ate_rmse_m) << "</td><td>" << Opt("%.3f", al.ate_rmse_sim2_m) << "</td><td>"
      << Opt("%.3f", al.drift_per_m) << "</td></tr>\n";
  }
  o << "</table>\n";
}

// Robots handed over to sim stand-ins: when, where, and each stretch's fit.
void WriteHandoversTable(std::ostream& o, const TrialAnalysis& a) {
  bool any = false;
  for (const RobotResult& r : a.robots) any = any || !r.segments.empty();
  if (!any) return;
  o << "<h3>Hand-overs</h3>\n<p>These robots were handed over mid-trial (on_robot_lost: replace): from the time "
       "given a sim stand-in with the same id went on from the robot's last pose and memory, and its track is the "
       "stand-in's (the paths figure marks the point). The error model changes there, so the alignment is fitted "
       "per stretch; the table above fits the whole track.</p>\n"
       "<table><tr><th>robot</th><th>from (s)</th><th>to (s)</th><th>kind</th><th>subject</th><th>why</th>"
       "<th>at (m, mocap frame)</th><th>scale s</th><th>ATE SE(2) (m)</th><th>pairs</th></tr>\n";
  for (const RobotResult& r : a.robots) {
    for (const analysis::SegmentResult& s : r.segments) {
      char at[64] = "-";
      if (s.start_W) std::snprintf(at, sizeof at, "(%.3f, %.3f)", s.start_W->x_m, s.start_W->y_m);
      o << "<tr><td>" << Html(r.agent.robot_id) << "</td><td>" << Opt("%.1f", s.t_start_s) << "</td><td>"
        << Opt("%.1f", s.t_end_s) << "</td><td>" << wire::EnumName(s.segment.kind) << "</td><td>"
        << Html(s.segment.mocap_subject) << "</td><td>" << Html(s.segment.reason) << "</td><td>" << at << "</td><td>"
        << Opt("%.3f", s.alignment.scale) << "</td><td>" << Opt("%.3f", s.alignment.ate_rmse_m) << "</td><td>"
        << s.alignment.pairs << "</td></tr>\n";
    }
  }
  o << "</table>\n";
}

void WriteEventsTable(std::ostream& o, const TrialAnalysis& a) {
  o << "<h2>Events</h2>\n<table><tr><th>robot</th><th>collisions robot</th><th>collisions boundary</th>"
       "<th>judged</th><th>boundary said robot</th><th>robot said boundary</th><th>misrecognition</th>"
       "<th>escape episodes</th><th>mean escape (s)</th><th>max escape (s)</th><th>never escaped</th></tr>\n";
  for (const RobotResult& r : a.robots) {
    const auto& ev = r.events;
    o << "<tr><td>" << Html(r.agent.robot_id) << "</td><td>" << ev.collisions_robot << "</td><td>"
      << ev.collisions_boundary << "</td><td>" << ev.judged << "</td><td>" << ev.boundary_as_robot << "</td><td>"
      << ev.robot_as_boundary << "</td><td>" << Opt("%.0f %%", ev.misrecognition_rate, 100) << "</td><td>"
      << ev.escapes.size() << "</td><td>" << Opt("%.1f", ev.escape_mean_s) << "</td><td>" << Opt("%.1f", ev.escape_max_s)
      << "</td><td>" << ev.escapes_never << "</td></tr>\n";
  }
  o << "</table>\n";
}

}  // namespace

void WriteHtmlReport(const TrialAnalysis& a, const spec::TrialInfo& trial, const std::filesystem::path& dir,
                     const ReportOptions& options, const std::vector<std::string>& robot_pngs, ReportFiles& files) {
  ReportFile f(dir, "report.html", files);
  std::ostream& o = f.out();
  WriteHead(o, trial);
  WriteTrialTable(o, a, trial);
  WriteDataLinks(o, trial, files);
  WriteCoverageSection(o, a, options);
  WriteLocalisationTable(o, a);
  WriteHandoversTable(o, a);
  if (options.figures) {
    o << "<p><img src=\"errors.png\" alt=\"error ratios\"></p>\n";
    for (const std::string& png : robot_pngs) o << "<p><img src=\"" << Html(png) << "\" alt=\"" << Html(png) << "\"></p>\n";
  }
  WriteEventsTable(o, a);
  if (!trial.logged_params.empty()) {
    o << "<h2>Controller parameters</h2>\n<table>\n";
    for (const auto& [k, v] : trial.logged_params) Row(o, k, v);
    o << "</table>\n";
  }
  o << "<p style=\"color:#888\">Definitions: analysis/README.md.</p>\n</body></html>\n";
  f.Close();
}

}  // namespace swarm::report
