#include "ground_station/dashboard/trial_json.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/trial_analysis.h"
#include "common/clock.h"
#include "common/json_writer.h"
#include "idl/wire_names.h"
#include "spec/controller_params_io.h"

namespace swarm::dashboard {
namespace {

using json::JsonWriter;

// A document of one resource: an object whose first key is the resource's
// stamp (the page asks for `after=<stamp>` next time).
void BeginDocument(JsonWriter& w, uint64_t stamp) {
  w.BeginObject();
  w.Key("stamp").Int(static_cast<int64_t>(stamp));
}

std::string EndDocument(JsonWriter& w) {
  w.EndObject();
  return w.Take();
}

std::string Base64(const std::vector<uint8_t>& bytes) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += kTable[(v >> 6) & 63];
    out += kTable[v & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = uint32_t{bytes[i]} << 16;
    if (i + 1 < bytes.size()) v |= uint32_t{bytes[i + 1]} << 8;
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

void WriteTransform(JsonWriter& w, const analysis::Transform2& t) {
  w.BeginObject();
  w.Key("scale").Fixed(t.scale, 6).Key("rotation_rad").Fixed(t.rotation_rad, 6);
  w.Key("tx_m").Fixed(t.tx_m, 5).Key("ty_m").Fixed(t.ty_m, 5);
  w.EndObject();
}

void WriteOptional(JsonWriter& w, const char* key, const std::optional<double>& v, int decimals) {
  w.Key(key);
  if (v) {
    w.Fixed(*v, decimals);
  } else {
    w.Null();
  }
}

// Bounds, outer polygon and holes (m, mocap frame), and why it is unusable, if it is.
void WriteArena(JsonWriter& w, const TrialModel& m) {
  const analysis::ArenaPolygon& arena = m.arena();
  const analysis::ArenaBounds b = analysis::BoundsOf(arena);
  w.Key("arena").BeginObject();
  w.Key("x_min_m").Fixed(b.x_min_m, 4).Key("y_min_m").Fixed(b.y_min_m, 4);
  w.Key("x_max_m").Fixed(b.x_max_m, 4).Key("y_max_m").Fixed(b.y_max_m, 4);
  w.Key("outer").BeginArray();
  for (const auto& p : arena.vertices) w.BeginArray().Fixed(p.x_m, 4).Fixed(p.y_m, 4).EndArray();
  w.EndArray();
  w.Key("holes").BeginArray();
  for (const auto& hole : arena.holes) {
    w.BeginArray();
    for (const auto& p : hole) w.BeginArray().Fixed(p.x_m, 4).Fixed(p.y_m, 4).EndArray();
    w.EndArray();
  }
  w.EndArray();
  w.Key("error").String(m.arena_error());
  w.EndObject();
}

void WriteStateNames(JsonWriter& w, const TrialModel& m) {
  w.Key("fsm_states").BeginArray();
  for (const auto& s : m.state_names()) w.String(s);
  w.EndArray();
}

// The coverage map in blocks of `block` x `block` grid cells, two bytes a
// block, little-endian: 0 = coverable and not covered, 0xFFFF = outside the
// arena, 0xFFFE = the wall-clearance band (arena, not coverable), else 1 +
// first-covered time in `t_unit_s` (the earliest coverable cell in the block).
std::vector<uint8_t> EncodeMapCells(const TrialModel& m, int block, int cols, int rows, double t_unit_s) {
  const analysis::CoverageGrid& grid = *m.grid();
  std::vector<uint8_t> bytes(static_cast<size_t>(cols) * static_cast<size_t>(rows) * 2);
  for (int bj = 0; bj < rows; ++bj) {
    for (int bi = 0; bi < cols; ++bi) {
      bool in_arena = false, coverable = false;
      float first = -1.0f;
      for (int j = bj * block; j < std::min(grid.rows(), (bj + 1) * block); ++j) {
        for (int i = bi * block; i < std::min(grid.cols(), (bi + 1) * block); ++i) {
          if (!grid.InArena(i, j)) continue;
          in_arena = true;
          if (!grid.Coverable(i, j)) continue;
          coverable = true;
          const float f = m.FirstCoveredS(i, j);
          if (f >= 0.0f && (first < 0.0f || f < first)) first = f;
        }
      }
      uint16_t v = in_arena ? 0xFFFE : 0xFFFF;
      if (coverable) {
        v = first < 0.0f ? 0
                         : static_cast<uint16_t>(std::min(65533.0, 1.0 + std::floor(first / t_unit_s)));
      }
      const size_t k = (static_cast<size_t>(bj) * static_cast<size_t>(cols) + static_cast<size_t>(bi)) * 2;
      bytes[k] = static_cast<uint8_t>(v & 0xFF);
      bytes[k + 1] = static_cast<uint8_t>(v >> 8);
    }
  }
  return bytes;
}

// Points with a stamp newer than `after`, flat [t_s, x_m, y_m, t_s, x_m,
// y_m, ...]: a third of the bytes of objects.
void WritePoints(JsonWriter& w, const char* key, const std::vector<PathPoint>& pts, uint64_t after) {
  const auto first =
      std::upper_bound(pts.begin(), pts.end(), after, [](uint64_t a, const PathPoint& p) { return a < p.stamp; });
  w.Key(key).BeginArray();
  for (auto it = first; it != pts.end(); ++it) w.Fixed(common::NsToS(it->t_ns), 2).Fixed(it->x_m, 4).Fixed(it->y_m, 4);
  w.EndArray();
}

// A time (s, two decimals), or null when there is none.
void WriteSecondsOrNull(JsonWriter& w, bool has, double s) {
  if (has) {
    w.Fixed(s, 2);
  } else {
    w.Null();
  }
}

// Where the robot's track changes hands (a sim stand-in took over).
void WriteHandovers(JsonWriter& w, const TrialModel::Robot& r) {
  w.Key("handovers").BeginArray();
  for (const TrialModel::Robot::Handover& h : r.handovers) {
    w.BeginObject();
    w.Key("t_s").Fixed(common::NsToS(h.t_ns), 2);
    w.Key("from").String(h.from);
    w.Key("to").String(h.to);
    w.Key("x_m").Number(h.x_m);
    w.Key("y_m").Number(h.y_m);
    w.EndObject();
  }
  w.EndArray();
}

void WriteAlignment(JsonWriter& w, const TrialModel::Robot& r) {
  const analysis::RobotAlignment& a = r.alignment;
  const bool ok = a.status == analysis::AlignmentStatus::kOk;
  w.Key("alignment").BeginObject();
  w.Key("status").String(r.aligned_once ? analysis::ToString(a.status) : "pending");
  w.Key("detail").String(a.detail);
  w.Key("pairs").Int(static_cast<int64_t>(a.pairs));
  WriteOptional(w, "scale", a.scale, 4);
  WriteOptional(w, "scale_error", a.scale ? std::optional<double>(*a.scale - 1.0) : std::nullopt, 4);
  WriteOptional(w, "scale_whole", a.scale_whole, 4);
  WriteOptional(w, "extent_ratio_x", a.extent_ratio_x, 4);
  WriteOptional(w, "extent_ratio_y", a.extent_ratio_y, 4);
  WriteOptional(w, "ate_rmse_m", a.ate_rmse_m, 4);
  WriteOptional(w, "drift_per_m", a.drift_per_m, 4);
  w.Key("se2");
  if (ok) {
    WriteTransform(w, a.se2);
  } else {
    w.Null();
  }
  w.Key("sim2");
  if (ok) {
    WriteTransform(w, a.sim2);
  } else {
    w.Null();
  }
  w.EndObject();
}

void WriteRobot(JsonWriter& w, const TrialModel& m, const std::string& id, const TrialModel::Robot& r) {
  const std::optional<log::TrialRow>& trial = m.trial();
  const int64_t start_ns = trial && trial->start_ns ? *trial->start_ns : 0;
  w.BeginObject();
  w.Key("robot_id").String(id);
  w.Key("kind").String(r.in_agents ? wire::EnumName(r.agent.info.kind) : "");
  w.Key("dds_vendor").String(r.agent.info.dds_vendor);
  w.Key("slot").String(r.agent.slot);
  w.Key("mocap_subject").String(r.agent.info.mocap_subject.empty() ? id : r.agent.info.mocap_subject);
  w.Key("state").String(r.agent.state);
  const int64_t last_seen_ns = std::max(r.agent.last_seen_ns, r.last_recv_ns);
  w.Key("last_seen_s");  // recorder clock, s since START
  WriteSecondsOrNull(w, last_seen_ns > 0 && start_ns > 0, common::NsToS(last_seen_ns - start_ns));
  w.Key("age_s");  // how long before the log's newest row this robot was last heard
  WriteSecondsOrNull(w, last_seen_ns > 0, common::NsToS(m.max_recv_ns() - last_seen_ns));
  w.Key("fsm_state").String(r.fsm_state);
  w.Key("memory_size");
  if (r.memory_size >= 0) {
    w.Int(r.memory_size);
  } else {
    w.Null();
  }
  WriteHandovers(w, r);
  w.Key("collisions").Int(r.collisions);
  w.Key("collisions_robot").Int(r.collisions_robot);
  w.Key("collisions_boundary").Int(r.collisions_boundary);
  w.Key("telemetry_rows").Int(r.telemetry_rows).Key("truth_rows").Int(r.truth_rows);
  WriteAlignment(w, r);
  w.EndObject();
}

}  // namespace

std::string TrialJson(const TrialModel& m) {
  const std::optional<log::TrialRow>& trial = m.trial();
  const analysis::CoverageOptions& coverage = m.options().coverage;
  JsonWriter w;
  w.BeginObject();
  w.Key("schema_version").Int(m.schema_version());
  w.Key("trial_id").String(trial ? trial->trial_id : "");
  w.Key("live").Bool(m.live());
  w.Key("stop_reason").String(trial ? trial->stop_reason : "");
  w.Key("clock").String(m.clock().shared() ? "shared_source_clock" : "recorder_aligned");
  w.Key("t_end_s").Fixed(common::NsToS(m.t_end_ns()), 3);
  w.Key("coverage_target").Fixed(coverage.target, 4);
  w.Key("robot_radius_m").Fixed(coverage.robot_radius_m, 4);
  w.Key("wall_clearance_m").Fixed(coverage.wall_clearance_m, 4);
  WriteArena(w, m);
  w.Key("robots").BeginArray();
  for (const auto& [id, r] : m.robots()) w.String(id);
  w.EndArray();
  WriteStateNames(w, m);
  return EndDocument(w);
}

std::string CoverageJson(const TrialModel& m, uint64_t after) {
  const std::vector<TrialModel::CoverageItem>& series = m.coverage_series();
  JsonWriter w;
  BeginDocument(w, m.stamps().coverage);
  w.Key("target").Fixed(m.options().coverage.target, 4);
  WriteOptional(w, "t95_s", m.t95_s(), 3);
  w.Key("coverage_now").Fixed(m.coverage_now(), 5);
  w.Key("total_points").Int(static_cast<int64_t>(series.size()));
  // Items are in stamp order: binary search the first newer one.
  const auto first = std::upper_bound(series.begin(), series.end(), after,
                                      [](uint64_t a, const TrialModel::CoverageItem& c) { return a < c.stamp; });
  w.Key("t_s").BeginArray();
  for (auto it = first; it != series.end(); ++it) w.Fixed(it->t_s, 3);
  w.EndArray();
  w.Key("c").BeginArray();
  for (auto it = first; it != series.end(); ++it) w.Fixed(it->coverage, 5);
  w.EndArray();
  return EndDocument(w);
}

std::string CoverageMapJson(const TrialModel& m) {
  JsonWriter w;
  BeginDocument(w, m.stamps().coverage);
  const analysis::CoverageGrid* grid = m.grid();
  if (!grid) {
    w.Key("cols").Int(0).Key("rows").Int(0).Key("error").String(m.arena_error().empty() ? "no arena" : m.arena_error());
    return EndDocument(w);
  }
  // Block factor so that the map has at most max_map_cells cells.
  const int64_t cells = int64_t{grid->cols()} * grid->rows();
  int block = 1;
  while (cells / (int64_t{block} * block) > m.options().max_map_cells) ++block;
  const int cols = (grid->cols() + block - 1) / block;
  const int rows = (grid->rows() + block - 1) / block;
  const double t_max_s = std::max(common::NsToS(m.t_end_ns()), 1.0);
  const double t_unit_s = std::max(0.1, t_max_s / 65000.0);
  w.Key("cols").Int(cols).Key("rows").Int(rows);
  w.Key("x0_m").Fixed(grid->x0_m(), 5).Key("y0_m").Fixed(grid->y0_m(), 5);
  w.Key("cell_m").Fixed(grid->cell_m() * block, 5);
  w.Key("t_unit_s").Fixed(t_unit_s, 6);
  w.Key("coverage_now").Fixed(m.coverage_now(), 5);
  w.Key("encoding").String("base64 uint16 little-endian, row-major from (x0_m, y0_m); 0 uncovered, 65534 wall-clearance band, 65535 outside");
  w.Key("cells").String(Base64(EncodeMapCells(m, block, cols, rows, t_unit_s)));
  return EndDocument(w);
}

std::string TracksJson(const TrialModel& m, uint64_t after, const std::string& robot) {
  JsonWriter w;
  BeginDocument(w, m.stamps().tracks);
  w.Key("robots").BeginObject();
  for (const auto& [id, r] : m.robots()) {
    if (!robot.empty() && id != robot) continue;
    w.Key(id).BeginObject();
    WritePoints(w, "truth", r->truth.points(), after);
    WritePoints(w, "odom", r->odom.points(), after);
    w.Key("truth_head");
    if (r->truth.head()) {
      const PathPoint& h = *r->truth.head();
      w.BeginArray().Fixed(common::NsToS(h.t_ns), 3).Fixed(h.x_m, 4).Fixed(h.y_m, 4).Fixed(h.yaw_rad, 4).EndArray();
    } else {
      w.Null();
    }
    w.Key("truth_raw").Int(r->truth.raw_count()).Key("odom_raw").Int(r->odom.raw_count());
    w.EndObject();
  }
  w.EndObject();
  return EndDocument(w);
}

std::string RobotsJson(const TrialModel& m) {
  JsonWriter w;
  BeginDocument(w, m.stamps().robots);
  w.Key("robots").BeginArray();
  for (const auto& [id, r] : m.robots()) WriteRobot(w, m, id, *r);
  w.EndArray();
  return EndDocument(w);
}

std::string FsmJson(const TrialModel& m, int bins, std::optional<double> t0_s, std::optional<double> t1_s) {
  const int64_t t0_ns = t0_s ? static_cast<int64_t>(*t0_s * 1e9) : 0;
  const int64_t t1_ns = t1_s ? static_cast<int64_t>(*t1_s * 1e9) : std::max<int64_t>(m.t_end_ns(), 1);
  JsonWriter w;
  BeginDocument(w, m.stamps().fsm);
  w.Key("t0_s").Fixed(common::NsToS(t0_ns), 3).Key("t1_s").Fixed(common::NsToS(t1_ns), 3).Key("bins").Int(bins);
  w.Key("states").BeginArray();
  for (const auto& s : m.state_names()) w.String(s);
  w.EndArray();
  w.Key("robots").BeginObject();
  for (const auto& [id, r] : m.robots()) {
    w.Key(id).BeginArray();
    for (int v : r->fsm.Binned(t0_ns, t1_ns, bins)) w.Int(v);
    w.EndArray();
  }
  w.EndObject();
  return EndDocument(w);
}

std::string EventsJson(const TrialModel& m, int64_t after_id, int limit, const std::string& robot) {
  const std::vector<TrialModel::EventItem>& events = m.events();
  JsonWriter w;
  BeginDocument(w, m.stamps().events);
  w.Key("total").Int(m.events_total());
  w.Key("last_id").Int(events.empty() ? 0 : events.back().id);
  // The newest `limit` matching events after `after_id`, oldest first.
  std::vector<const TrialModel::EventItem*> picked;
  for (auto it = events.rbegin(); it != events.rend() && static_cast<int>(picked.size()) < limit; ++it) {
    if (it->id <= after_id) break;
    if (!robot.empty() && it->row.robot_id != robot) continue;
    picked.push_back(&*it);
  }
  std::reverse(picked.begin(), picked.end());
  w.Key("events").BeginArray();
  for (const TrialModel::EventItem* e : picked) {
    w.BeginObject();
    w.Key("id").Int(e->id).Key("robot_id").String(e->row.robot_id).Key("seq").Int(e->row.seq);
    w.Key("t_s").Fixed(common::NsToS(e->t_ns), 3).Key("kind").String(wire::EnumName(e->row.kind));
    w.Key("obstacle_kind").String(wire::EnumName(e->row.obstacle_kind));
    w.Key("camera_class").String(wire::EnumName(e->row.camera_class));
    w.Key("sensor").Int(e->row.sensor).Key("detail").String(e->row.detail);
    w.EndObject();
  }
  w.EndArray();
  return EndDocument(w);
}

std::string UpdateJson(const TrialModel& m, uint64_t epoch) {
  const ResourceStamps& s = m.stamps();
  JsonWriter w;
  w.BeginObject();
  w.Key("epoch").Int(static_cast<int64_t>(epoch));
  w.Key("live").Bool(m.live());
  w.Key("t_end_s").Fixed(common::NsToS(m.t_end_ns()), 3);
  w.Key("coverage_now").Fixed(m.coverage_now(), 5);
  w.Key("stamps").BeginObject();
  w.Key("coverage").Int(static_cast<int64_t>(s.coverage));
  w.Key("tracks").Int(static_cast<int64_t>(s.tracks));
  w.Key("robots").Int(static_cast<int64_t>(s.robots));
  w.Key("events").Int(static_cast<int64_t>(s.events));
  w.Key("fsm").Int(static_cast<int64_t>(s.fsm));
  w.Key("trial").Int(static_cast<int64_t>(s.trial));
  w.EndObject();
  return EndDocument(w);
}

}  // namespace swarm::dashboard
