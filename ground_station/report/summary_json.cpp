// summary.json: the analysis in one JSON document (keys documented in
// analysis/README.md "summary.json").
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

#include "common/json_writer.h"
#include "ground_station/report/report.h"
#include "ground_station/report/report_text.h"
#include "idl/wire_names.h"

namespace swarm::report {
namespace {

using analysis::AlignmentStatus;
using analysis::RobotResult;
using analysis::TrialAnalysis;
using json::JsonWriter;

// A robot handed over to a sim stand-in: where its track changes, and the
// alignment of each stretch (the error model changes at a hand-over).
void WriteSegmentsJson(JsonWriter& j, const RobotResult& r) {
  if (r.segments.empty()) return;
  j.Key("segments").BeginArray();
  for (const analysis::SegmentResult& s : r.segments) {
    j.BeginObject();
    j.Field("kind", wire::EnumName(s.segment.kind));
    j.Field("mocap_subject", s.segment.mocap_subject);
    j.Field("reason", s.segment.reason);
    j.Field("t_start_s", s.t_start_s);
    j.Field("t_end_s", s.t_end_s);
    if (s.start_W) {
      j.Key("start_W").BeginArray().Number(s.start_W->x_m).Number(s.start_W->y_m).EndArray();
    } else {
      j.Key("start_W").Null();
    }
    j.Field("scale", s.alignment.scale);
    j.Field("scale_whole", s.alignment.scale_whole);
    j.Field("extent_ratio_x", s.alignment.extent_ratio_x);
    j.Field("extent_ratio_y", s.alignment.extent_ratio_y);
    j.Field("ate_rmse_m", s.alignment.ate_rmse_m);
    j.Field("status", analysis::ToString(s.alignment.status));
    j.IntField("pairs", static_cast<int64_t>(s.alignment.pairs));
    j.EndObject();
  }
  j.EndArray();
}

void WriteAlignmentJson(JsonWriter& j, const RobotResult& r) {
  const analysis::RobotAlignment& al = r.alignment;
  // The four keys of docs/design.md section 9 ("Analysis definitions") first.
  j.Field("scale", al.scale);
  j.Field("extent_ratio_x", al.extent_ratio_x);
  j.Field("extent_ratio_y", al.extent_ratio_y);
  j.Field("ate_rmse_m", al.ate_rmse_m);
  j.Field("head_extent_ratio_x", al.head_extent_ratio_x);
  j.Field("head_extent_ratio_y", al.head_extent_ratio_y);
  j.IntField("head_points", static_cast<int64_t>(al.head_points));
  j.Field("scale_whole", al.scale_whole);
  j.IntField("scale_windows", static_cast<int64_t>(al.scale_windows));
  j.Field("ate_rmse_sim2_m", al.ate_rmse_sim2_m);
  j.Field("drift_per_m", al.drift_per_m);
  j.Field("final_error_m", al.final_error_m);
  j.Field("status", analysis::ToString(al.status));
  j.Field("detail", al.detail);
  j.IntField("pairs", static_cast<int64_t>(al.pairs));
  j.IntField("odom_samples", static_cast<int64_t>(al.odom_samples));
  j.IntField("odom_invalid", static_cast<int64_t>(r.odom_invalid));
  j.IntField("truth_samples", static_cast<int64_t>(al.truth_samples));
  j.IntField("truth_occluded", static_cast<int64_t>(r.truth_occluded));
  const bool ok = al.status == AlignmentStatus::kOk;
  j.Key("se2").BeginObject();
  j.Field("rotation_rad", ok ? std::optional<double>(al.se2.rotation_rad) : std::nullopt);
  j.Field("tx_m", ok ? std::optional<double>(al.se2.tx_m) : std::nullopt);
  j.Field("ty_m", ok ? std::optional<double>(al.se2.ty_m) : std::nullopt);
  j.EndObject();
  j.Key("sim2").BeginObject();
  j.Field("scale", ok ? std::optional<double>(al.sim2.scale) : std::nullopt);
  j.Field("rotation_rad", ok ? std::optional<double>(al.sim2.rotation_rad) : std::nullopt);
  j.Field("tx_m", ok ? std::optional<double>(al.sim2.tx_m) : std::nullopt);
  j.Field("ty_m", ok ? std::optional<double>(al.sim2.ty_m) : std::nullopt);
  j.EndObject();
  // Extents and path lengths, m: truth in the mocap frame, odometry after the SE(2) rotation.
  const std::pair<std::string_view, double> lengths_m[] = {
      {"truth_extent_x_m", al.truth_extent_x_m}, {"truth_extent_y_m", al.truth_extent_y_m},
      {"odom_extent_x_m", al.odom_extent_x_m},   {"odom_extent_y_m", al.odom_extent_y_m},
      {"truth_path_m", al.truth_path_m},         {"odom_path_m", al.odom_path_m}};
  for (const auto& [key, v] : lengths_m) j.Field(key, v);
}

void WriteEventsJson(JsonWriter& j, const analysis::RobotEventStats& ev) {
  j.Key("collisions").BeginObject();
  j.IntField("robot", static_cast<int64_t>(ev.collisions_robot));
  j.IntField("boundary", static_cast<int64_t>(ev.collisions_boundary));
  j.IntField("unknown", static_cast<int64_t>(ev.collisions_unknown));
  j.EndObject();
  j.Key("misrecognition").BeginObject();
  j.IntField("judged", static_cast<int64_t>(ev.judged));
  j.IntField("unjudged", static_cast<int64_t>(ev.unjudged));
  j.IntField("truth_boundary", static_cast<int64_t>(ev.truth_boundary));
  j.IntField("truth_robot", static_cast<int64_t>(ev.truth_robot));
  j.IntField("boundary_as_robot", static_cast<int64_t>(ev.boundary_as_robot));
  j.IntField("robot_as_boundary", static_cast<int64_t>(ev.robot_as_boundary));
  j.Field("rate", ev.misrecognition_rate);
  j.EndObject();
  j.Key("escape").BeginObject();
  j.IntField("episodes", static_cast<int64_t>(ev.escapes.size()));
  j.IntField("never", static_cast<int64_t>(ev.escapes_never));
  j.Field("mean_s", ev.escape_mean_s);
  j.Field("max_s", ev.escape_max_s);
  j.EndObject();
  j.Key("events").BeginObject();
  for (const auto& [kind, count] : ev.counts) j.IntField(kind, static_cast<int64_t>(count));
  j.EndObject();
}

// The arena's bounds (m, mocap frame) and outer polygon.
void WriteArenaJson(JsonWriter& j, const TrialAnalysis& a) {
  j.Key("arena").BeginObject();
  j.Field("x_min_m", a.bounds.x_min_m);
  j.Field("y_min_m", a.bounds.y_min_m);
  j.Field("x_max_m", a.bounds.x_max_m);
  j.Field("y_max_m", a.bounds.y_max_m);
  j.Key("polygon").BeginArray();
  for (const auto& p : a.arena.vertices) j.BeginArray().Number(p.x_m).Number(p.y_m).EndArray();
  j.EndArray();
  j.EndObject();
}

void WriteRobotsJson(JsonWriter& j, const TrialAnalysis& a) {
  j.Key("robots").BeginObject();
  for (const RobotResult& r : a.robots) {
    j.Key(r.agent.robot_id).BeginObject();
    WriteAlignmentJson(j, r);
    j.Field("kind", wire::EnumName(r.agent.kind));
    j.Field("dds_vendor", r.agent.dds_vendor);
    j.Field("mocap_subject", r.agent.Subject());
    WriteEventsJson(j, r.events);
    WriteSegmentsJson(j, r);
    j.EndObject();
  }
  j.EndObject();
}

void WriteCoverageJson(JsonWriter& j, const TrialAnalysis& a) {
  j.Key("coverage").BeginObject();
  j.Field("cell_m", a.coverage->cell_m());
  j.IntField("arena_cells", static_cast<int64_t>(a.coverage->arena_cells()));
  j.IntField("covered_cells", static_cast<int64_t>(a.coverage->covered_cells()));
  j.Field("wall_clearance_m", a.coverage->wall_clearance_m());
  j.IntField("coverable_cells", static_cast<int64_t>(a.coverage->coverable_cells()));
  j.IntField("covered_coverable_cells", static_cast<int64_t>(a.coverage->covered_coverable_cells()));
  j.IntField("series_points", static_cast<int64_t>(a.coverage->series().size()));
  j.EndObject();
}

// The clock rule and every source's offset (ns) and rate.
void WriteClockJson(JsonWriter& j, const TrialAnalysis& a) {
  j.Key("clock").BeginObject();
  j.Field("rule", a.clock.shared() ? "shared_source_clock" : "recorder_aligned");
  j.IntField("start_recv_ns", a.clock.start_recv_ns());
  j.Key("sources").BeginArray();
  for (const auto& s : a.clock.Sources()) {
    j.BeginObject();
    j.Field("source", s.source);
    j.IntField("offset_ns", s.offset_ns);
    j.Field("rate", s.rate);
    j.IntField("samples", static_cast<int64_t>(s.samples));
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
}

void WriteTrialJson(JsonWriter& j, const spec::TrialInfo& trial) {
  j.Key("trial").BeginObject();
  j.Field("spec_path", trial.spec_path);
  j.Field("dds_vendor", trial.dds_vendor);
  j.IntField("seed", static_cast<int64_t>(trial.seed));
  j.Field("sim_speed", trial.sim_speed);
  j.Field("stop_reason", trial.stop_reason);
  j.Field("log_file", trial.log_file);
  j.Key("params").BeginObject();
  for (const auto& [k, v] : trial.logged_params) j.Field(k, v);
  j.EndObject();
  j.EndObject();
}

}  // namespace

std::string SummaryJson(const TrialAnalysis& a, const spec::TrialInfo& trial) {
  JsonWriter j(JsonWriter::Layout::kIndented);
  j.BeginObject();
  j.IntField("summary_version", 1);
  j.Field("trial_id", trial.trial_id);
  j.Field("t95_s", a.t95_s);
  j.Field("coverage_final", a.coverage_final);
  j.Field("coverage_whole_final", a.coverage_whole_final);
  j.BoolField("coverage_levelled_off", a.coverage_levelled_off);
  WriteArenaJson(j, a);
  WriteRobotsJson(j, a);
  j.Field("duration_s", a.duration_s);
  WriteCoverageJson(j, a);
  WriteClockJson(j, a);
  j.Key("ignored_subjects").BeginArray();
  for (const auto& s : a.ignored_subjects) j.String(s);
  j.EndArray();
  WriteTrialJson(j, trial);
  j.EndObject();
  return j.str();
}

}  // namespace swarm::report
