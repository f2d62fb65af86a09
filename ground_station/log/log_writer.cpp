#include "ground_station/log/log_writer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <type_traits>
#include <utility>

#include <spdlog/spdlog.h>
#include <sqlite3.h>

#include "analysis/wire_samples.h"
#include "common/signals.h"
#include "ground_station/log/sqlite_db.h"
#include "spec/controller_params_io.h"

namespace swarm::log {

namespace {

int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool Finite(double v) { return std::isfinite(v); }

// Telemetry and mocap rows per multi-row INSERT: one statement step per 32
// rows instead of per row (measured: see README, recorder benchmark).
constexpr size_t kRowsPerInsert = 32;
// A transaction checks the clock every this many rows (a row takes ~3 us).
constexpr size_t kRowsPerTimeCheck = 256;
// Queue rows reserved up front (per buffer; two buffers swap). Address space
// only until used: ~1.3 s of backlog at 200 000 samples/s.
constexpr size_t kReservedRows = size_t{1} << 18;
// Rows between WAL checkpoints: ~64 MiB of WAL (a row takes ~90 bytes of
// database pages), what wal_autocheckpoint=16384 pages did before.
constexpr int64_t kRowsPerCheckpoint = 700'000;

template <typename E>
bool InRange(E v, E last) {
  const auto i = static_cast<int32_t>(v);
  return i >= 0 && i <= static_cast<int32_t>(last);
}

std::string ArenaJson(const spec::Arena& arena) {
  auto poly = [](const std::vector<spec::Point2>& pts) {
    std::string out = "[";
    for (size_t i = 0; i < pts.size(); ++i) {
      if (i) out += ',';
      out += '[';
      out += spec::JsonNumber(pts[i].x_m);
      out += ',';
      out += spec::JsonNumber(pts[i].y_m);
      out += ']';
    }
    out += ']';
    return out;
  };
  std::string out = "{\"outer\":";
  out += poly(arena.outer);
  out += ",\"holes\":[";
  for (size_t i = 0; i < arena.obstacles.size(); ++i) {
    if (i) out += ',';
    out += poly(arena.obstacles[i]);
  }
  out += "]}";
  return out;
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) {
    if (!out.empty()) out += ',';
    out += s;
  }
  return out;
}


}  // namespace

// The SQLite side: one connection and its prepared statements, used only by
// the writer thread.
class LogWriter::Impl {
 public:
  explicit Impl(const std::string& path) : db_(path, Database::Mode::kReadWriteCreate) {
    db_.Exec("PRAGMA journal_mode=WAL");
    db_.Exec("PRAGMA synchronous=NORMAL");
    db_.Exec("PRAGMA cache_size=-65536");  // 64 MiB page cache: big batches stay in memory
    // Checkpoint the WAL into the main file every ~64 MiB (16384 pages)
    // instead of every 4 MiB: fewer checkpoints of pages the next batch
    // rewrites anyway; the WAL file is truncated back to 64 MiB after one.
    // Durability is unchanged (a commit is in the WAL either way).
    // Checkpoints are run by the writer between transactions (Run), not by
    // the COMMIT that crosses the threshold: a 64 MiB checkpoint inside a
    // COMMIT made that transaction last 300+ ms.
    db_.Exec("PRAGMA wal_autocheckpoint=0");
    db_.Exec("PRAGMA journal_size_limit=67108864");
    const int64_t version = db_.UserVersion();
    if (version > kSchemaVersion) {
      throw LogError("log '" + path + "' has schema version " + std::to_string(version) +
                     ", newer than this recorder's " + std::to_string(kSchemaVersion));
    }
    Migrate(version);
    // schema.sql: the tables, then (after the "-- @indexes" marker) the
    // indexes, which are built at close.
    const std::string schema = kSchemaSql;
    const size_t marker = schema.find("-- @indexes");
    index_sql_ = marker == std::string::npos ? "" : schema.substr(marker);
    db_.Exec("BEGIN");
    db_.Exec(schema.substr(0, marker));
    db_.Exec("PRAGMA user_version=" + std::to_string(kSchemaVersion));
    db_.Exec("COMMIT");
    const char* telemetry_sql =
        "INSERT INTO telemetry(robot_id,trial_id,seq,t_ns,recv_ns,src_ns,x_m,y_m,yaw_rad,fsm_state,"
        "ir0,ir1,ir2,ir3,ir4,ir5,ir6,ir7,wheel_left_m_s,wheel_right_m_s,memory_size,memory_robot,"
        "memory_boundary,odom_distance_m,overruns,tick) VALUES";
    const char* mocap_sql = "INSERT INTO mocap(subject,frame,t_ns,recv_ns,src_ns,x_m,y_m,z_m,yaw_rad,occluded,qx,qy,qz,qw) VALUES";
    telemetry_ = db_.Prepare(InsertSql(telemetry_sql, kTelemetryColumns, 1));
    telemetry_multi_ = db_.Prepare(InsertSql(telemetry_sql, kTelemetryColumns, kRowsPerInsert));
    mocap_ = db_.Prepare(InsertSql(mocap_sql, kMocapColumns, 1));
    mocap_multi_ = db_.Prepare(InsertSql(mocap_sql, kMocapColumns, kRowsPerInsert));
    pending_telemetry_.reserve(kRowsPerInsert);
    pending_mocap_.reserve(kRowsPerInsert);
    events_ = db_.Prepare(
        "INSERT INTO events(robot_id,trial_id,seq,t_ns,recv_ns,src_ns,kind,x_m,y_m,yaw_rad,point_x_m,point_y_m,"
        "obstacle_kind,camera_class,sensor,angle_rad,memory_size,detail) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    status_ = db_.Prepare(
        "INSERT INTO status(robot_id,kind,state,trial_id,dds_vendor,mocap_subject,host,t_ns,recv_ns,src_ns,overruns,"
        "message,instance_id) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?)");
    agent_seen_ = db_.Prepare(
        "INSERT INTO agents(robot_id,kind,dds_vendor,mocap_subject,host,state,t_ns,recv_ns,first_seen_ns,last_seen_ns,"
        "instance_id) "
        "VALUES(?1,?2,?3,NULLIF(?4,''),?5,?6,?7,?8,?8,?8,?9) ON CONFLICT(robot_id) DO UPDATE SET kind=excluded.kind,"
        "dds_vendor=excluded.dds_vendor,mocap_subject=COALESCE(agents.mocap_subject,excluded.mocap_subject),"
        "host=excluded.host,state=excluded.state,t_ns=excluded.t_ns,recv_ns=excluded.recv_ns,"
        "first_seen_ns=COALESCE(agents.first_seen_ns,excluded.recv_ns),last_seen_ns=excluded.recv_ns,"
        "instance_id=excluded.instance_id");
    slot_ = db_.Prepare(
        "INSERT INTO agents(robot_id,slot,mocap_subject) VALUES(?1,?2,?3) ON CONFLICT(robot_id) DO UPDATE SET "
        "slot=excluded.slot,mocap_subject=excluded.mocap_subject");
    lost_ = db_.Prepare(
        "INSERT INTO agents(robot_id,state) VALUES(?,'LOST') ON CONFLICT(robot_id) DO UPDATE SET state='LOST'");
    commands_ = db_.Prepare(
        "INSERT INTO commands(trial_id,action,seq,t_ns,recv_ns,robot_ids,seed,duration_s,params_json) "
        "VALUES(?,?,?,?,?,?,?,?,?)");
    kind_ = db_.Prepare(
        "INSERT INTO agent_kinds(robot_id,kind,mocap_subject,t_ns,recv_ns,reason) VALUES(?,?,?,?,?,?)");
    coverage_ = db_.Prepare("INSERT INTO coverage(source,t_s,coverage,recv_ns) VALUES(?,?,?,?)");
    alignment_ = db_.Prepare(
        "INSERT INTO alignment(robot_id,source,scale,extent_ratio_x,extent_ratio_y,ate_rmse_m,drift_per_m,pairs,"
        "recv_ns) VALUES(?,?,?,?,?,?,?,?,?)");
    metric_ = db_.Prepare("INSERT INTO metrics(name,robot_id,value,recv_ns) VALUES(?,NULLIF(?,''),?,?)");
    stats_ = db_.Prepare(
        "INSERT INTO recorder_stats(topic,received,written,malformed,recv_ns) VALUES(?1,?2,?3,?4,?5) "
        "ON CONFLICT(topic) DO UPDATE SET received=excluded.received,written=excluded.written,"
        "malformed=excluded.malformed,recv_ns=excluded.recv_ns");
  }

  Database& db() { return db_; }
  const std::string& index_sql() const { return index_sql_; }

  // Brings an existing log of an older version up to this one (a continued
  // recording): the columns each version added (schema.sql "Versions").
  void Migrate(int64_t version) {
    if (version == 0 || version == kSchemaVersion) return;  // new file, or current
    static const char* const kAddedIn3 =
        "ALTER TABLE status ADD COLUMN instance_id INTEGER;"
        "ALTER TABLE agents ADD COLUMN instance_id INTEGER;"
        "ALTER TABLE trial ADD COLUMN missing_trial_stop TEXT;";
    db_.Exec("BEGIN");
    if (version < 3) db_.Exec(kAddedIn3);
    db_.Exec("COMMIT");
  }

  // Each returns true when the row was (or, for telemetry and mocap, will be)
  // written. Telemetry and mocap rows are validated here and inserted
  // kRowsPerInsert at a time by one multi-row statement (FlushPending).
  bool Insert(const Sample<wire::Telemetry>& s) {
    const wire::Telemetry& m = s.msg;
    if (m.robot_id.empty() || !Finite(m.pose.x_m) || !Finite(m.pose.y_m) || !Finite(m.pose.yaw_rad) ||
        !InRange(m.fsm_state, wire::FsmState::kStopped)) {
      return false;
    }
    pending_telemetry_.push_back(&s);
    if (pending_telemetry_.size() == kRowsPerInsert) rejected_ += FlushRows(pending_telemetry_, telemetry_multi_, telemetry_);
    return true;
  }

  // Binds telemetry row `s` as the row starting at parameter b + 1.
  static void Bind(Statement& q, int b, const Sample<wire::Telemetry>& s) {
    const wire::Telemetry& m = s.msg;
    q.BindText(b + 1, m.robot_id);
    q.BindText(b + 2, m.trial_id);
    q.BindInt(b + 3, m.seq);
    q.BindInt(b + 4, m.t_ns);
    q.BindInt(b + 5, s.times.recv_ns);
    q.BindInt(b + 6, s.times.src_ns);
    q.BindDouble(b + 7, m.pose.x_m);
    q.BindDouble(b + 8, m.pose.y_m);
    q.BindDouble(b + 9, m.pose.yaw_rad);
    q.BindText(b + 10, spec::FsmStateName(m.fsm_state));
    for (int i = 0; i < 8; ++i) q.BindInt(b + 11 + i, m.ir[i]);
    q.BindDouble(b + 19, m.wheel_left_m_s);
    q.BindDouble(b + 20, m.wheel_right_m_s);
    q.BindInt(b + 21, m.memory_size);
    q.BindInt(b + 22, m.memory_robot);
    q.BindInt(b + 23, m.memory_boundary);
    q.BindDouble(b + 24, m.odom_distance_m);
    q.BindInt(b + 25, m.overruns);
    q.BindInt(b + 26, static_cast<int64_t>(m.tick));
  }

  bool Insert(const Sample<wire::MocapPose>& s) {
    const wire::MocapPose& m = s.msg;
    if (m.subject.empty()) return false;
    const double qn = std::sqrt(m.qx * m.qx + m.qy * m.qy + m.qz * m.qz + m.qw * m.qw);
    const bool pose_ok = Finite(m.x_m) && Finite(m.y_m) && Finite(m.z_m) && Finite(qn) && qn > 1e-6;
    // A valid frame must carry a valid pose; an occluded one may carry anything
    // (stored as 0 when not finite: the columns are NOT NULL).
    if (!m.occluded && !pose_ok) return false;
    pending_mocap_.push_back(&s);
    if (pending_mocap_.size() == kRowsPerInsert) rejected_ += FlushRows(pending_mocap_, mocap_multi_, mocap_);
    return true;
  }

  static void Bind(Statement& q, int b, const Sample<wire::MocapPose>& s) {
    const wire::MocapPose& m = s.msg;
    const double qn = std::sqrt(m.qx * m.qx + m.qy * m.qy + m.qz * m.qz + m.qw * m.qw);
    const bool pose_ok = Finite(m.x_m) && Finite(m.y_m) && Finite(m.z_m) && Finite(qn) && qn > 1e-6;
    auto v = [&](double x) { return pose_ok ? x : 0.0; };
    q.BindText(b + 1, m.subject);
    q.BindInt(b + 2, static_cast<int64_t>(m.frame));
    q.BindInt(b + 3, m.t_ns);
    q.BindInt(b + 4, s.times.recv_ns);
    q.BindInt(b + 5, s.times.src_ns);
    q.BindDouble(b + 6, v(m.x_m));
    q.BindDouble(b + 7, v(m.y_m));
    q.BindDouble(b + 8, v(m.z_m));
    q.BindDouble(b + 9, pose_ok ? analysis::YawOf(m) : 0.0);
    q.BindInt(b + 10, m.occluded ? 1 : 0);
    q.BindDouble(b + 11, v(m.qx));
    q.BindDouble(b + 12, v(m.qy));
    q.BindDouble(b + 13, v(m.qz));
    q.BindDouble(b + 14, pose_ok ? m.qw : 1.0);
  }

  // Inserts the telemetry/mocap rows still pending (before COMMIT). Returns
  // how many of the rows counted as written by Insert() SQLite rejected
  // since the last call, per table.
  struct Rejected {
    int64_t telemetry = 0, mocap = 0;
    Rejected& operator+=(const Rejected& o) {
      telemetry += o.telemetry;
      mocap += o.mocap;
      return *this;
    }
  };
  Rejected FlushPending() {
    rejected_ += FlushRows(pending_telemetry_, telemetry_multi_, telemetry_);
    rejected_ += FlushRows(pending_mocap_, mocap_multi_, mocap_);
    return std::exchange(rejected_, Rejected{});
  }

  bool Insert(const Sample<wire::RobotEvent>& s) {
    const wire::RobotEvent& m = s.msg;
    if (m.robot_id.empty() || !InRange(m.kind, wire::EventKind::kFault) ||
        !InRange(m.obstacle_kind, wire::ObstacleKind::kBoundary) || !InRange(m.camera_class, wire::CameraClass::kNeither) ||
        !Finite(m.pose.x_m) || !Finite(m.pose.y_m) || !Finite(m.pose.yaw_rad)) {
      return false;
    }
    Statement& q = events_;
    q.BindText(1, m.robot_id);
    q.BindText(2, m.trial_id);
    q.BindInt(3, m.seq);
    q.BindInt(4, m.t_ns);
    q.BindInt(5, s.times.recv_ns);
    q.BindInt(6, s.times.src_ns);
    q.BindText(7, spec::EventKindName(m.kind));
    q.BindDouble(8, m.pose.x_m);
    q.BindDouble(9, m.pose.y_m);
    q.BindDouble(10, m.pose.yaw_rad);
    q.BindDouble(11, m.point_x_m);
    q.BindDouble(12, m.point_y_m);
    q.BindText(13, spec::ObstacleKindName(m.obstacle_kind));
    q.BindText(14, spec::CameraClassName(m.camera_class));
    q.BindInt(15, m.sensor);
    q.BindDouble(16, m.angle_rad);
    q.BindInt(17, m.memory_size);
    q.BindText(18, m.detail);
    return Done(q);
  }

  bool Insert(const Sample<wire::AgentStatus>& s) {
    const wire::AgentStatus& m = s.msg;
    if (m.robot_id.empty() || !InRange(m.kind, wire::AgentKind::kSim) || !InRange(m.state, wire::AgentState::kFault)) {
      return false;
    }
    Statement& q = status_;
    q.BindText(1, m.robot_id);
    q.BindText(2, spec::AgentKindName(m.kind));
    q.BindText(3, spec::AgentStateName(m.state));
    q.BindText(4, m.trial_id);
    q.BindText(5, m.dds_vendor);
    q.BindText(6, m.mocap_subject);
    q.BindText(7, m.host);
    q.BindInt(8, m.t_ns);
    q.BindInt(9, s.times.recv_ns);
    q.BindInt(10, s.times.src_ns);
    q.BindInt(11, m.overruns);
    q.BindText(12, m.message);
    q.BindInt(13, static_cast<int64_t>(m.instance_id));
    if (!Done(q)) return false;
    Statement& a = agent_seen_;
    a.BindText(1, m.robot_id);
    a.BindText(2, spec::AgentKindName(m.kind));
    a.BindText(3, m.dds_vendor);
    a.BindText(4, m.mocap_subject);
    a.BindText(5, m.host);
    a.BindText(6, spec::AgentStateName(m.state));
    a.BindInt(7, m.t_ns);
    a.BindInt(8, s.times.recv_ns);
    a.BindInt(9, static_cast<int64_t>(m.instance_id));
    return Done(a);
  }

  bool Insert(const Sample<wire::TrialCommand>& s) {
    const wire::TrialCommand& m = s.msg;
    if (m.trial_id.empty() || !InRange(m.action, wire::TrialAction::kAbort)) return false;
    Statement& q = commands_;
    const std::string ids = Join(m.robot_ids);
    const std::string params = spec::ControllerParamsJson(m.params);
    q.BindText(1, m.trial_id);
    q.BindText(2, spec::TrialActionName(m.action));
    q.BindInt(3, m.seq);
    q.BindInt(4, m.t_ns);
    q.BindInt(5, s.times.recv_ns);
    q.BindText(6, ids);
    q.BindInt(7, static_cast<int64_t>(m.seed));
    q.BindDouble(8, m.duration_s);
    q.BindText(9, params);
    return Done(q);
  }

  bool Insert(const TrialRow& r) {
    const spec::TrialInfo& t = r.info;
    Statement q = db_.Prepare(
        "INSERT INTO trial(trial_id,spec_path,spec_text,params_json,seed,dds_vendor,domain_id,sim_speed,duration_s,"
        "stop_coverage,arena_json,x_min_m,y_min_m,x_max_m,y_max_m,created_ns) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?) "
        "ON CONFLICT(trial_id) DO NOTHING");
    const std::string params = spec::ControllerParamsJson(t.params);
    const std::string arena = ArenaJson(t.arena);
    q.BindText(1, t.trial_id);
    q.BindText(2, t.spec_path);
    q.BindText(3, t.spec_text);
    q.BindText(4, params);
    q.BindInt(5, static_cast<int64_t>(t.seed));
    q.BindText(6, t.dds_vendor);
    q.BindInt(7, t.domain_id);
    if (t.sim_speed) q.BindDouble(8, *t.sim_speed);
    q.BindDouble(9, t.duration_s);
    if (t.stop_coverage > 0) q.BindDouble(10, t.stop_coverage);
    q.BindText(11, arena);
    q.BindDouble(12, t.arena.x_min_m);
    q.BindDouble(13, t.arena.y_min_m);
    q.BindDouble(14, t.arena.x_max_m);
    q.BindDouble(15, t.arena.y_max_m);
    q.BindInt(16, r.created_ns);
    if (!Done(q)) return false;
    Statement p = db_.Prepare("INSERT OR REPLACE INTO trial_params(name,value) VALUES(?,?)");
    const auto fields = spec::ControllerParamsFields(t.params);
    for (const auto& [name, value] : fields) {
      p.BindText(1, name);
      p.BindText(2, value);
      Done(p);
    }
    db_.Exec("DELETE FROM arena");
    Statement v = db_.Prepare("INSERT INTO arena(polygon,vertex,x_m,y_m) VALUES(?,?,?,?)");
    auto put = [&](int polygon, const std::vector<spec::Point2>& pts) {
      for (size_t i = 0; i < pts.size(); ++i) {
        v.BindInt(1, polygon);
        v.BindInt(2, static_cast<int64_t>(i));
        v.BindDouble(3, pts[i].x_m);
        v.BindDouble(4, pts[i].y_m);
        Done(v);
      }
    };
    put(0, t.arena.outer);
    for (size_t i = 0; i < t.arena.obstacles.size(); ++i) put(static_cast<int>(i + 1), t.arena.obstacles[i]);
    return true;
  }

  bool Insert(const std::unique_ptr<TrialRow>& r) { return Insert(*r); }
  bool Insert(const StartRow& r) {
    Statement q = db_.Prepare("UPDATE trial SET start_ns=?");
    q.BindInt(1, r.start_ns);
    return Done(q);
  }
  bool Insert(const StopRow& r) {
    Statement q = db_.Prepare("UPDATE trial SET stop_ns=?, stop_reason=?");
    q.BindInt(1, r.stop_ns);
    q.BindText(2, r.reason);
    return Done(q);
  }
  bool Insert(const MissingStopsRow& r) {
    Statement q = db_.Prepare("UPDATE trial SET missing_trial_stop=NULLIF(?,'')");
    q.BindText(1, r.robot_ids);
    return Done(q);
  }
  bool Insert(const SlotRow& r) {
    slot_.BindText(1, r.robot_id);
    slot_.BindText(2, spec::SlotModeName(r.slot));
    slot_.BindText(3, r.mocap_subject);
    return Done(slot_);
  }
  bool Insert(const LostRow& r) {
    lost_.BindText(1, r.robot_id);
    Done(lost_);
    return StationEvent(r.robot_id, r.t_ns, r.recv_ns, "AGENT_LOST", r.detail);
  }
  bool Insert(const KindRow& r) {
    kind_.BindText(1, r.robot_id);
    kind_.BindText(2, r.kind);
    kind_.BindText(3, r.mocap_subject);
    kind_.BindInt(4, r.t_ns);
    kind_.BindInt(5, r.recv_ns);
    kind_.BindText(6, r.reason);
    if (!Done(kind_)) return false;
    return r.handover_detail.empty() || StationEvent(r.robot_id, r.t_ns, r.recv_ns, "HANDOVER", r.handover_detail);
  }
  // An events row of the ground station's own (seq 0, no trial id, t_ns since START).
  bool StationEvent(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const char* kind,
                    const std::string& detail) {
    Statement& q = events_;
    q.BindText(1, robot_id);
    q.BindText(2, "");
    q.BindInt(3, 0);
    q.BindInt(4, t_ns);
    q.BindInt(5, recv_ns);
    q.BindInt(6, 0);
    q.BindText(7, kind);
    q.BindInt(15, -1);
    q.BindText(18, detail);
    return Done(q);
  }
  bool Insert(const CoverageRow& r) {
    coverage_.BindText(1, r.source);
    coverage_.BindDouble(2, r.t_s);
    coverage_.BindDouble(3, r.coverage);
    coverage_.BindInt(4, r.recv_ns);
    return Done(coverage_);
  }
  bool Insert(const AlignmentRow& r) {
    Statement& q = alignment_;
    q.BindText(1, r.a.robot_id);
    q.BindText(2, r.a.source);
    q.BindDouble(3, r.a.scale);
    q.BindDouble(4, r.a.extent_ratio_x);
    q.BindDouble(5, r.a.extent_ratio_y);
    q.BindDouble(6, r.a.ate_rmse_m);
    q.BindDouble(7, r.a.drift_per_m);
    q.BindInt(8, r.a.pairs);
    q.BindInt(9, r.recv_ns);
    return Done(q);
  }
  bool Insert(const MetricRow& r) {
    metric_.BindText(1, r.name);
    metric_.BindText(2, r.robot_id);
    metric_.BindDouble(3, r.value);
    metric_.BindInt(4, r.recv_ns);
    return Done(metric_);
  }

  void WriteStats(const WriterStats& s, int64_t now_ns) {
    auto put = [&](const char* topic, const TopicStats& t) {
      stats_.BindText(1, topic);
      stats_.BindInt(2, t.received);
      stats_.BindInt(3, t.written);
      stats_.BindInt(4, t.malformed);
      stats_.BindInt(5, now_ns);
      Done(stats_);
    };
    put("swarm/telemetry", s.telemetry);
    put("mocap/pose", s.mocap);
    put("swarm/events", s.events);
    put("swarm/status", s.status);
    put("swarm/trial", s.commands);
  }

 private:
  // Steps an INSERT/UPDATE; false (row not written: SQLite statements are
  // atomic) when SQLite rejects it.
  bool Done(Statement& q) {
    const int rc = q.TryStep();
    q.Reset();
    if (rc != SQLITE_DONE) {
      spdlog::warn("log: row rejected by SQLite: {}", db_.ErrorMessage());
      return false;
    }
    return true;
  }

  // Inserts `rows` (then clears it): all of them by the multi-row statement
  // when there are exactly kRowsPerInsert, else (or when SQLite rejects the
  // multi-row statement, which is atomic) one by one, so that exactly the
  // rows SQLite refuses are left out. Returns the refused count.
  template <typename T>
  Rejected FlushRows(std::vector<const Sample<T>*>& rows, Statement& multi, Statement& single) {
    int64_t refused = 0;
    bool one_by_one = rows.size() != kRowsPerInsert;
    if (!one_by_one) {
      for (size_t r = 0; r < rows.size(); ++r) Bind(multi, static_cast<int>(r) * ColumnsOf<T>(), *rows[r]);
      one_by_one = !Done(multi);
    }
    if (one_by_one) {
      for (const Sample<T>* row : rows) {
        Bind(single, 0, *row);
        if (!Done(single)) ++refused;
      }
    }
    rows.clear();
    Rejected out;
    (std::is_same_v<T, wire::Telemetry> ? out.telemetry : out.mocap) = refused;
    return out;
  }
  template <typename T>
  static constexpr int ColumnsOf() {
    return std::is_same_v<T, wire::Telemetry> ? kTelemetryColumns : kMocapColumns;
  }

  // "PREFIX(?,...,?),(?,...,?)..." with `rows` tuples of `columns` parameters.
  static std::string InsertSql(const char* prefix, int columns, int rows) {
    std::string tuple = "(";
    for (int c = 0; c < columns; ++c) tuple += c ? ",?" : "?";
    tuple += ')';
    std::string sql = prefix;
    for (int r = 0; r < rows; ++r) {
      if (r) sql += ',';
      sql += tuple;
    }
    return sql;
  }

  static constexpr int kTelemetryColumns = 26;
  static constexpr int kMocapColumns = 14;

  Database db_;
  std::string index_sql_;
  Statement telemetry_multi_, mocap_multi_;
  std::vector<const Sample<wire::Telemetry>*> pending_telemetry_;
  std::vector<const Sample<wire::MocapPose>*> pending_mocap_;
  Rejected rejected_;
  Statement telemetry_, mocap_, events_, status_, agent_seen_, slot_, lost_, kind_, commands_, coverage_, alignment_,
      metric_, stats_;
};

LogWriter::LogWriter(LogWriterOptions options) : options_(std::move(options)) {
  const std::filesystem::path dir = std::filesystem::path(options_.path).parent_path();
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw LogError("cannot create the log directory '" + dir.string() + "': " + ec.message());
  }
  impl_ = std::make_unique<Impl>(options_.path);
  queue_.reserve(kReservedRows);
  thread_ = std::thread([this] { Run(); });
  deadline_flush_ = std::make_unique<common::ShutdownFlush>("closing the log " + options_.path, [this] { Close(); });
}

LogWriter::~LogWriter() { Close(); }

void LogWriter::Push(Row row) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_) return;
  if (queue_.empty()) {
    oldest_queued_ns_ = SteadyNowNs();
    wake_.notify_one();
  }
  queue_.push_back(std::move(row));
  ++pushed_;
  if (queue_.size() > stats_.max_queue) stats_.max_queue = queue_.size();
}

void LogWriter::Append(const wire::Telemetry& s, const RecvTimes& t) { Push(Sample<wire::Telemetry>{s, t}); }
void LogWriter::Append(const wire::MocapPose& s, const RecvTimes& t) { Push(Sample<wire::MocapPose>{s, t}); }
void LogWriter::Append(const wire::RobotEvent& s, const RecvTimes& t) { Push(Sample<wire::RobotEvent>{s, t}); }
void LogWriter::Append(const wire::AgentStatus& s, const RecvTimes& t) { Push(Sample<wire::AgentStatus>{s, t}); }
void LogWriter::Append(const wire::TrialCommand& s, const RecvTimes& t) { Push(Sample<wire::TrialCommand>{s, t}); }
void LogWriter::WriteTrial(const spec::TrialInfo& info, int64_t created_ns) {
  Push(std::make_unique<TrialRow>(TrialRow{info, created_ns}));
}
void LogWriter::MarkStart(int64_t start_ns) { Push(StartRow{start_ns}); }
void LogWriter::MarkStop(int64_t stop_ns, const std::string& reason) { Push(StopRow{stop_ns, reason}); }
void LogWriter::MarkMissingTrialStops(const std::vector<std::string>& robot_ids) {
  Push(MissingStopsRow{Join(robot_ids)});
}
void LogWriter::WriteSlot(const std::string& robot_id, spec::SlotMode slot, const std::string& mocap_subject) {
  Push(SlotRow{robot_id, slot, mocap_subject});
}
void LogWriter::WriteAgentLost(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const std::string& detail) {
  Push(LostRow{robot_id, t_ns, recv_ns, detail});
}
void LogWriter::WriteAgentKind(const std::string& robot_id, const std::string& kind, const std::string& mocap_subject,
                               int64_t t_ns, int64_t recv_ns, const std::string& reason) {
  Push(KindRow{robot_id, kind, mocap_subject, t_ns, recv_ns, reason, ""});
}
void LogWriter::WriteHandover(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const std::string& kind,
                              const std::string& mocap_subject, const std::string& reason, const std::string& detail) {
  Push(KindRow{robot_id, kind, mocap_subject, t_ns, recv_ns, reason, detail.empty() ? "{}" : detail});
}
void LogWriter::WriteCoverage(const std::string& source, double t_s, double coverage, int64_t recv_ns) {
  Push(CoverageRow{source, t_s, coverage, recv_ns});
}
void LogWriter::WriteAlignment(const Alignment& a, int64_t recv_ns) { Push(AlignmentRow{a, recv_ns}); }
void LogWriter::WriteMetric(const std::string& name, const std::string& robot_id, double value, int64_t recv_ns) {
  Push(MetricRow{name, robot_id, value, recv_ns});
}

void LogWriter::Flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!thread_.joinable()) return;
  const uint64_t target = pushed_;
  flush_requested_ = true;
  wake_.notify_one();
  flushed_.wait(lock, [&] { return done_ >= target || !thread_.joinable(); });
}

void LogWriter::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_) return;
    closing_ = true;
    wake_.notify_one();
  }
  if (thread_.joinable()) thread_.join();
  try {
    impl_->db().Exec(impl_->index_sql());
    // Fold the WAL back into the main file so the log is a single file again.
    impl_->db().Exec("PRAGMA wal_checkpoint(TRUNCATE)");
  } catch (const LogError& e) {
    spdlog::warn("log: checkpoint on close failed: {}", e.what());
  }
  impl_.reset();
  flushed_.notify_all();
}

WriterStats LogWriter::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

namespace {

void AddTopicStats(WriterStats& to, const WriterStats& delta) {
  for (auto [t, d] : {std::pair{&to.telemetry, &delta.telemetry}, {&to.mocap, &delta.mocap},
                      {&to.events, &delta.events}, {&to.status, &delta.status}, {&to.commands, &delta.commands}}) {
    t->received += d->received;
    t->written += d->written;
    t->malformed += d->malformed;
  }
}

}  // namespace

void LogWriter::Run() {
  WriterStats topic_totals;  // what the log's recorder_stats says; writer thread only
  int64_t rows_since_checkpoint = 0;
  std::vector<Row> batch;
  // Room for a backlog of kReservedRows without growing the queue: a
  // producer grows it while holding the mutex (moving every queued row),
  // which stalls the DDS thread that pushes.
  batch.reserve(kReservedRows);
  for (;;) {
    uint64_t target = 0;
    bool last = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      for (;;) {
        if (closing_ || flush_requested_) break;
        if (queue_.empty()) {
          wake_.wait(lock);
          continue;
        }
        const auto deadline = std::chrono::steady_clock::time_point(
            std::chrono::nanoseconds(oldest_queued_ns_ + options_.max_commit_interval_ns));
        if (std::chrono::steady_clock::now() >= deadline) break;
        wake_.wait_until(lock, deadline);
      }
      batch.swap(queue_);
      oldest_queued_ns_ = 0;
      flush_requested_ = false;
      target = pushed_;
      last = closing_;
    }
    // One transaction per at most max_commit_interval_ns of writing: a
    // backlog (the queue grew while a commit ran) is split, so no
    // transaction holds more than ~100 ms of work and a kill loses at most
    // the rows of the transaction in progress.
    // The COMMIT that follows writes the transaction's pages to the WAL,
    // measured at ~30 % of the insert time: inserting stops at 70 % of the
    // interval so BEGIN..COMMIT stays within it.
    const int64_t insert_budget_ns = options_.max_commit_interval_ns * 7 / 10;
    size_t begin = 0;
    while (begin < batch.size()) {
      const int64_t transaction_start_ns = SteadyNowNs();
      size_t end = begin;
      WriterStats delta;
      int64_t written = 0;
      try {
        impl_->db().Exec("BEGIN");
        while (end < batch.size()) {
          std::visit(
              [&](const auto& r) {
                using R = std::decay_t<decltype(r)>;
                TopicStats* t = nullptr;
                if constexpr (std::is_same_v<R, Sample<wire::Telemetry>>) t = &delta.telemetry;
                if constexpr (std::is_same_v<R, Sample<wire::MocapPose>>) t = &delta.mocap;
                if constexpr (std::is_same_v<R, Sample<wire::RobotEvent>>) t = &delta.events;
                if constexpr (std::is_same_v<R, Sample<wire::AgentStatus>>) t = &delta.status;
                if constexpr (std::is_same_v<R, Sample<wire::TrialCommand>>) t = &delta.commands;
                const bool ok = impl_->Insert(r);
                if (ok) ++written;
                if (t) {
                  ++t->received;
                  ++(ok ? t->written : t->malformed);
                }
              },
              batch[end]);
          ++end;
          if ((end - begin) % kRowsPerTimeCheck == 0 &&
              SteadyNowNs() - transaction_start_ns >= insert_budget_ns) {
            break;
          }
        }
        const Impl::Rejected rejected = impl_->FlushPending();
        delta.telemetry.written -= rejected.telemetry;
        delta.telemetry.malformed += rejected.telemetry;
        delta.mocap.written -= rejected.mocap;
        delta.mocap.malformed += rejected.mocap;
        written -= rejected.telemetry + rejected.mocap;
        // No lock inside the transaction: producers hold the queue's mutex
        // while they push (and grow) the queue.
        WriterStats total = topic_totals;
        AddTopicStats(total, delta);
        impl_->WriteStats(total, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
        impl_->db().Exec("COMMIT");
      } catch (const LogError& e) {
        spdlog::error("log: commit of {} rows failed: {}", end - begin, e.what());
        try {
          impl_->db().Exec("ROLLBACK");
        } catch (const LogError&) {
        }
        written = 0;
        // Nothing of the transaction is in the log: every sample in it counts
        // as received and malformed (not written).
        for (TopicStats* t : {&delta.telemetry, &delta.mocap, &delta.events, &delta.status, &delta.commands}) {
          t->written = 0;
          t->malformed = t->received;
        }
        if (end == begin) end = batch.size();  // BEGIN failed: give the rows up
      }
      AddTopicStats(topic_totals, delta);
      begin = end;
      const int64_t transaction_ns = SteadyNowNs() - transaction_start_ns;
      int64_t committed = 0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        AddTopicStats(stats_, delta);
        stats_.max_transaction_ns = std::max(stats_.max_transaction_ns, transaction_ns);
        ++stats_.commits;
        stats_.rows_committed += written;
        committed = stats_.rows_committed;
      }
      if (options_.on_commit) options_.on_commit(committed);
      // Fold the WAL into the database every ~64 MiB of rows, after the
      // commit (readers keep reading; a PASSIVE checkpoint never waits).
      rows_since_checkpoint += written;
      if (rows_since_checkpoint >= kRowsPerCheckpoint) {
        rows_since_checkpoint = 0;
        try {
          impl_->db().Exec("PRAGMA wal_checkpoint(PASSIVE)");
        } catch (const LogError& e) {
          spdlog::warn("log: checkpoint failed: {}", e.what());
        }
      }
    }
    batch.clear();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = target;
      flushed_.notify_all();
      if (last && queue_.empty()) return;
    }
  }
}

}  // namespace swarm::log
