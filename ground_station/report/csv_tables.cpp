#include "ground_station/report/csv_tables.h"

#include <charconv>
#include <functional>
#include <ostream>
#include <string>

#include "ground_station/report/report_file.h"
#include "ground_station/report/report_text.h"
#include "idl/wire_names.h"

namespace swarm::report {
namespace {

using analysis::AlignmentStatus;
using analysis::RobotResult;
using analysis::TrialAnalysis;
namespace fs = std::filesystem;

void WriteCoverageCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files) {
  ReportFile f(dir, "coverage.csv", files);
  f.out() << "t_s,coverage\n";
  for (const auto& p : a.coverage->series()) f.out() << Num(p.t_s) << ',' << Num(p.coverage) << '\n';
  f.Close();
}

void WriteAlignmentCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files) {
  ReportFile f(dir, "alignment.csv", files);
  f.out() << "robot_id,status,pairs,scale,extent_ratio_x,extent_ratio_y,ate_rmse_m,ate_rmse_sim2_m,drift_per_m,"
             "final_error_m,se2_rotation_rad,sim2_rotation_rad,truth_extent_x_m,truth_extent_y_m,"
             "odom_extent_x_m,odom_extent_y_m,truth_path_m,odom_path_m,truth_samples,truth_occluded,odom_samples,"
             "scale_whole,scale_windows,head_extent_ratio_x,head_extent_ratio_y,head_points\n";
  for (const RobotResult& r : a.robots) {
    const auto& al = r.alignment;
    const bool ok = al.status == AlignmentStatus::kOk;
    f.out() << CsvField(r.agent.robot_id) << ',' << analysis::ToString(al.status) << ',' << al.pairs << ','
            << Num(al.scale) << ',' << Num(al.extent_ratio_x) << ',' << Num(al.extent_ratio_y) << ','
            << Num(al.ate_rmse_m) << ',' << Num(al.ate_rmse_sim2_m) << ',' << Num(al.drift_per_m) << ','
            << Num(al.final_error_m) << ',' << (ok ? Num(al.se2.rotation_rad) : "") << ','
            << (ok ? Num(al.sim2.rotation_rad) : "") << ',' << Num(al.truth_extent_x_m) << ','
            << Num(al.truth_extent_y_m) << ',' << Num(al.odom_extent_x_m) << ',' << Num(al.odom_extent_y_m) << ','
            << Num(al.truth_path_m) << ',' << Num(al.odom_path_m) << ',' << al.truth_samples << ','
            << r.truth_occluded << ',' << al.odom_samples << ',' << Num(al.scale_whole) << ','
            << al.scale_windows << ',' << Num(al.head_extent_ratio_x) << ',' << Num(al.head_extent_ratio_y) << ','
            << al.head_points << '\n';
  }
  f.Close();
}

void WriteEventsCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files) {
  ReportFile f(dir, "events.csv", files);
  static const wire::EventKind kKinds[] = {
      wire::EventKind::kObstacleConfirmed, wire::EventKind::kCameraResult,  wire::EventKind::kPointStored,
      wire::EventKind::kPointDuplicate,    wire::EventKind::kPointEscaped,  wire::EventKind::kPointForgotten,
      wire::EventKind::kRepelObstacle,     wire::EventKind::kRepelBanned,   wire::EventKind::kAgentLost,
      wire::EventKind::kFault,             wire::EventKind::kHandover};
  f.out() << "robot_id";
  for (auto k : kKinds) f.out() << ',' << wire::EnumName(k);
  f.out() << ",collisions_robot,collisions_boundary,collisions_unknown,judged,unjudged,truth_boundary,truth_robot,"
             "boundary_as_robot,robot_as_boundary,misrecognition_rate,escape_episodes,escape_never,escape_mean_s,"
             "escape_max_s\n";
  for (const RobotResult& r : a.robots) {
    const auto& ev = r.events;
    f.out() << CsvField(r.agent.robot_id);
    for (auto k : kKinds) {
      auto it = ev.counts.find(wire::EnumName(k));
      f.out() << ',' << (it == ev.counts.end() ? 0 : it->second);
    }
    f.out() << ',' << ev.collisions_robot << ',' << ev.collisions_boundary << ',' << ev.collisions_unknown << ','
            << ev.judged << ',' << ev.unjudged << ',' << ev.truth_boundary << ',' << ev.truth_robot << ','
            << ev.boundary_as_robot << ',' << ev.robot_as_boundary << ',' << Num(ev.misrecognition_rate) << ','
            << ev.escapes.size() << ',' << ev.escapes_never << ',' << Num(ev.escape_mean_s) << ','
            << Num(ev.escape_max_s) << '\n';
  }
  f.Close();
}

// Rows per robot under one header line; `rows` writes one robot's rows.
void WriteRobotRowsCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files, const std::string& name,
                       const std::string& header, const std::function<void(std::ostream&, const RobotResult&)>& rows) {
  ReportFile f(dir, name, files);
  f.out() << header << '\n';
  for (const RobotResult& r : a.robots) rows(f.out(), r);
  f.Close();
}

void WriteCollisionsCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files) {
  WriteRobotRowsCsv(a, dir, files, "collisions.csv",
                    "robot_id,t_s,classified,judged,truth,misrecognised,x_m,y_m,nearest_robot_m",
                    [](std::ostream& o, const RobotResult& r) {
                      for (const auto& c : r.events.collisions) {
                        o << CsvField(r.agent.robot_id) << ',' << Num(c.t_s) << ','
                          << wire::EnumName(c.classified) << ',' << (c.judged ? 1 : 0) << ','
                          << (c.judged ? wire::EnumName(c.truth) : "") << ','
                          << (c.misrecognised() ? 1 : 0) << ',' << (c.judged ? Num(c.x_m) : "") << ','
                          << (c.judged ? Num(c.y_m) : "") << ',' << Num(c.nearest_robot_m) << '\n';
                      }
                    });
}

void WriteEscapesCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files) {
  WriteRobotRowsCsv(a, dir, files, "escapes.csv", "robot_id,start_s,escape_s,contacts,x_m,y_m",
                    [](std::ostream& o, const RobotResult& r) {
                      for (const auto& e : r.events.escapes) {
                        o << CsvField(r.agent.robot_id) << ',' << Num(e.start_s) << ',' << Num(e.escape_s) << ','
                          << e.contacts << ',' << Num(e.x_m) << ',' << Num(e.y_m) << '\n';
                      }
                    });
}

void WriteClocksCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files) {
  ReportFile f(dir, "clocks.csv", files);
  f.out() << "source,offset_ns,rate,samples\n";
  for (const auto& s : a.clock.Sources()) {
    f.out() << CsvField(s.source) << ',' << s.offset_ns << ',' << Num(s.rate) << ',' << s.samples << '\n';
  }
  f.Close();
}

// The largest table by far (every aligned sample): built in a 1 MiB buffer
// with fixed-point numbers instead of through the stream.
void WriteTrajectoriesCsv(const TrialAnalysis& a, const fs::path& dir, ReportFiles& files) {
  ReportFile f(dir, "trajectories.csv", files);
  std::string buf;
  buf.reserve(1 << 20);
  buf += "robot_id,t_s,truth_x_m,truth_y_m,odom_x_m,odom_y_m,se2_x_m,se2_y_m,sim2_x_m,sim2_y_m\n";
  for (const RobotResult& r : a.robots) {
    const std::string id = CsvField(r.agent.robot_id);
    for (const auto& p : r.alignment.aligned) {
      buf += id;
      // Fixed 0.1 mm / 0.1 ms resolution: far below mocap noise, and quick to write.
      for (double v : {p.t_s, p.truth_x_m, p.truth_y_m, p.odom_x_m, p.odom_y_m, p.se2_x_m, p.se2_y_m, p.sim2_x_m,
                       p.sim2_y_m}) {
        char num[40];
        num[0] = ',';
        const auto res = std::to_chars(num + 1, num + sizeof num, v, std::chars_format::fixed, 4);
        buf.append(num, res.ptr);
      }
      buf += '\n';
      if (buf.size() > (1 << 20) - 512) {
        f.out() << buf;
        buf.clear();
      }
    }
  }
  f.out() << buf;
  f.Close();
}

}  // namespace

void WriteCsvTables(const TrialAnalysis& a, const fs::path& dir, const ReportOptions& options, ReportFiles& files) {
  WriteCoverageCsv(a, dir, files);
  WriteAlignmentCsv(a, dir, files);
  WriteEventsCsv(a, dir, files);
  WriteCollisionsCsv(a, dir, files);
  WriteEscapesCsv(a, dir, files);
  WriteClocksCsv(a, dir, files);
  if (options.trajectories_csv) WriteTrajectoriesCsv(a, dir, files);
}

}  // namespace swarm::report
