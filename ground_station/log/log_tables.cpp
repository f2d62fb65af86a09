#include "ground_station/log/log_tables.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>
#include <sqlite3.h>

#include "analysis/wire_samples.h"
#include "common/strings.h"
#include "idl/wire_names.h"
#include "spec/controller_params_io.h"

namespace swarm::log {

namespace {

using queued::Sample;

bool Finite(double v) { return std::isfinite(v); }
bool FinitePose(const wire::Pose2D& p) { return Finite(p.x_m) && Finite(p.y_m) && Finite(p.yaw_rad); }

template <typename E>
bool InRange(E v, E last) {
  const auto i = static_cast<int32_t>(v);
  return i >= 0 && i <= static_cast<int32_t>(last);
}

// Telemetry and mocap rows per multi-row INSERT: one statement step per 32
// rows instead of per row (measured: see README, recorder benchmark).
constexpr size_t kRowsPerInsert = 32;

// Steps an INSERT/UPDATE; false (row not written: SQLite statements are
// atomic) when SQLite rejects it.
bool Done(Database& db, Statement& q) {
  const int rc = q.TryStep();
  q.Reset();
  if (rc != SQLITE_DONE) {
    spdlog::warn("log: row rejected by SQLite: {}", db.ErrorMessage());
    return false;
  }
  return true;
}

// A wire sample's columns in its table: the fields in IDL order (the list
// of idl/wire_fields.h), a nested pose as its own x_m, y_m, yaw_rad, the IR
// array as ir0..ir7, enums as their names (schema.sql).
template <typename T>
void AddColumns(std::string& cols, const char* name, const T& v) {
  auto add = [&cols](const std::string& column) { cols += (cols.empty() ? "" : ",") + column; };
  if constexpr (std::is_same_v<T, wire::Pose2D>) {
    wire::ForEachField(v, [&cols](const char* n, const auto& f) { AddColumns(cols, n, f); });
  } else if constexpr (std::is_same_v<T, wire::IrReadings>) {
    for (size_t i = 0; i < v.size(); ++i) add(name + std::to_string(i));
  } else {
    add(name);
  }
}

template <typename T>
std::string SampleColumns() {
  std::string cols;
  wire::ForEachField(T{}, [&cols](const char* n, const auto& f) { AddColumns(cols, n, f); });
  return cols;
}

// Binds `v` to the columns AddColumns names, from parameter ++i on.
template <typename T>
void BindColumns(Statement& q, int& i, const T& v) {
  if constexpr (std::is_same_v<T, wire::Pose2D>) {
    wire::ForEachField(v, [&](const char*, const auto& f) { BindColumns(q, i, f); });
  } else if constexpr (std::is_same_v<T, wire::IrReadings>) {
    for (uint16_t r : v) q.BindInt(++i, r);
  } else if constexpr (std::is_same_v<T, bool>) {
    q.BindInt(++i, v ? 1 : 0);
  } else if constexpr (std::is_enum_v<T>) {
    q.BindText(++i, wire::EnumName(v));
  } else if constexpr (std::is_integral_v<T>) {
    q.BindInt(++i, static_cast<int64_t>(v));
  } else if constexpr (std::is_floating_point_v<T>) {
    q.BindDouble(++i, v);
  } else {
    q.BindText(++i, v);
  }
}

// Binds `values` to parameters 1, 2, ...
template <typename... V>
void BindValues(Statement& q, const V&... values) {
  int i = 0;
  (BindColumns(q, i, values), ...);
}

// Binds `values` to parameters 1, 2, ... and steps the statement.
template <typename... V>
bool InsertValues(Database& db, Statement& q, const V&... values) {
  BindValues(q, values...);
  return Done(db, q);
}

// Binds sample `s` from parameter b + 1 on: its fields, then recv_ns, src_ns.
template <typename T>
int BindSample(Statement& q, int b, const Sample<T>& s) {
  wire::ForEachField(s.msg, [&](const char*, const auto& f) { BindColumns(q, b, f); });
  q.BindInt(++b, s.times.recv_ns);
  q.BindInt(++b, s.times.src_ns);
  return b;
}

// "PREFIX(?,...,?),(?,...,?)..." with `rows` tuples of `columns` parameters.
std::string InsertSql(const std::string& prefix, int columns, int rows) {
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

int ColumnCount(const std::string& columns) { return 1 + static_cast<int>(std::count(columns.begin(), columns.end(), ',')); }

std::string InsertPrefix(const char* table, const std::string& columns) {
  return std::string("INSERT INTO ") + table + "(" + columns + ") VALUES";
}

// The one-row INSERT of `columns` into `table`.
std::string InsertSql(const char* table, const std::string& columns) {
  return InsertSql(InsertPrefix(table, columns), ColumnCount(columns), 1);
}

// --- telemetry and mocap: validated, then inserted kRowsPerInsert at a time --

bool Valid(const wire::Telemetry& m) {
  return !m.robot_id.empty() && FinitePose(m.pose) && InRange(m.fsm_state, wire::FsmState::kStopped);
}
int BindRow(Statement& q, int b, const Sample<wire::Telemetry>& s) { return BindSample(q, b, s); }

bool MocapPoseOk(const wire::MocapPose& m) {
  const double qn = std::sqrt(m.qx * m.qx + m.qy * m.qy + m.qz * m.qz + m.qw * m.qw);
  return Finite(m.x_m) && Finite(m.y_m) && Finite(m.z_m) && Finite(qn) && qn > 1e-6;
}
// A valid frame must carry a valid pose; an occluded one may carry anything
// (stored as the identity pose when not finite: the columns are NOT NULL).
bool Valid(const wire::MocapPose& m) { return !m.subject.empty() && (m.occluded || MocapPoseOk(m)); }
int BindRow(Statement& q, int b, const Sample<wire::MocapPose>& s) {
  const bool pose_ok = MocapPoseOk(s.msg);
  wire::ForEachField(s.msg, [&](const char* name, const auto& f) {
    // The doubles of a mocap pose are its position and quaternion.
    if constexpr (std::is_same_v<std::decay_t<decltype(f)>, double>) {
      if (!pose_ok) {
        q.BindDouble(++b, std::string_view(name) == "qw" ? 1.0 : 0.0);
        return;
      }
    }
    BindColumns(q, b, f);
  });
  q.BindInt(++b, s.times.recv_ns);
  q.BindInt(++b, s.times.src_ns);
  q.BindDouble(++b, pose_ok ? analysis::YawOf(s.msg) : 0.0);
  return b;
}

template <typename T>
class BatchedTable {
 public:
  // `extra`: columns after the sample's and recv_ns, src_ns.
  BatchedTable(Database& db, const char* table, const std::string& extra) : db_(db) {
    const std::string cols = SampleColumns<T>() + ",recv_ns,src_ns" + extra;
    columns_ = ColumnCount(cols);
    single_ = db.Prepare(InsertSql(InsertPrefix(table, cols), columns_, 1));
    multi_ = db.Prepare(InsertSql(InsertPrefix(table, cols), columns_, kRowsPerInsert));
    pending_.reserve(kRowsPerInsert);
  }

  // Validates and holds `s` (it lives in the writer's batch until the
  // commit); false if malformed. Returns the rows SQLite refused in
  // `refused` when the held rows were inserted.
  bool Insert(const Sample<T>& s, int64_t& refused) {
    if (!Valid(s.msg)) return false;
    pending_.push_back(&s);
    if (pending_.size() == kRowsPerInsert) refused += Flush();
    return true;
  }

  // Inserts the held rows: all of them by the multi-row statement when there
  // are exactly kRowsPerInsert, else (or when SQLite rejects the multi-row
  // statement, which is atomic) one by one, so that exactly the rows SQLite
  // refuses are left out. Returns the refused count.
  int64_t Flush() {
    int64_t refused = 0;
    bool one_by_one = pending_.size() != kRowsPerInsert;
    if (!one_by_one) {
      for (size_t r = 0; r < pending_.size(); ++r) BindRow(multi_, static_cast<int>(r) * columns_, *pending_[r]);
      one_by_one = !Done(db_, multi_);
    }
    if (one_by_one) {
      for (const Sample<T>* row : pending_) {
        BindRow(single_, 0, *row);
        if (!Done(db_, single_)) ++refused;
      }
    }
    pending_.clear();
    return refused;
  }

 private:
  Database& db_;
  int columns_ = 0;
  Statement single_, multi_;
  std::vector<const Sample<T>*> pending_;
};

// --- events: the robots' and the ground station's own ------------------------

class EventsTable {
 public:
  explicit EventsTable(Database& db)
      : db_(db),
        robot_(db.Prepare(InsertSql("events", SampleColumns<wire::RobotEvent>() + ",recv_ns,src_ns"))),
        station_(db.Prepare("INSERT INTO events(robot_id,trial_id,seq,t_ns,recv_ns,src_ns,kind,sensor,detail) "
                            "VALUES(?,'',0,?,?,0,?,-1,?)")) {}

  bool Insert(const Sample<wire::RobotEvent>& s) {
    const wire::RobotEvent& m = s.msg;
    if (m.robot_id.empty() || !InRange(m.kind, wire::EventKind::kFault) ||
        !InRange(m.obstacle_kind, wire::ObstacleKind::kBoundary) ||
        !InRange(m.camera_class, wire::CameraClass::kNeither) || !FinitePose(m.pose)) {
      return false;
    }
    BindSample(robot_, 0, s);
    return Done(db_, robot_);
  }

  // An events row of the ground station's own (seq 0, no trial id, t_ns
  // since START on the recorder clock; the pose and point columns NULL).
  bool InsertStation(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const char* kind,
                     const std::string& detail) {
    return InsertValues(db_, station_, robot_id, t_ns, recv_ns, kind, detail);
  }

 private:
  Database& db_;
  Statement robot_, station_;
};

// --- status, and the agents row it keeps current ------------------------------

class StatusTable {
 public:
  explicit StatusTable(Database& db)
      : db_(db),
        status_(db.Prepare(InsertSql("status", SampleColumns<wire::AgentStatus>() + ",recv_ns,src_ns"))),
        agent_seen_(db.Prepare(
            "INSERT INTO agents(robot_id,kind,dds_vendor,mocap_subject,host,state,t_ns,recv_ns,first_seen_ns,"
            "last_seen_ns,instance_id) "
            "VALUES(?1,?2,?3,NULLIF(?4,''),?5,?6,?7,?8,?8,?8,?9) ON CONFLICT(robot_id) DO UPDATE SET "
            "kind=excluded.kind,dds_vendor=excluded.dds_vendor,"
            "mocap_subject=COALESCE(agents.mocap_subject,excluded.mocap_subject),"
            "host=excluded.host,state=excluded.state,t_ns=excluded.t_ns,recv_ns=excluded.recv_ns,"
            "first_seen_ns=COALESCE(agents.first_seen_ns,excluded.recv_ns),last_seen_ns=excluded.recv_ns,"
            "instance_id=excluded.instance_id")) {}

  bool Insert(const Sample<wire::AgentStatus>& s) {
    const wire::AgentStatus& m = s.msg;
    if (m.robot_id.empty() || !InRange(m.kind, wire::AgentKind::kSim) ||
        !InRange(m.state, wire::AgentState::kFault)) {
      return false;
    }
    BindSample(status_, 0, s);
    if (!Done(db_, status_)) return false;
    return InsertValues(db_, agent_seen_, m.robot_id, m.kind, m.dds_vendor, m.mocap_subject, m.host, m.state, m.t_ns,
                        s.times.recv_ns, m.instance_id);
  }

 private:
  Database& db_;
  Statement status_, agent_seen_;
};

// --- commands: the trial commands as sent (parameters as JSON, ids joined) ----

class CommandsTable {
 public:
  explicit CommandsTable(Database& db)
      : db_(db),
        q_(db.Prepare("INSERT INTO commands(trial_id,action,seq,t_ns,recv_ns,robot_ids,seed,duration_s,params_json) "
                      "VALUES(?,?,?,?,?,?,?,?,?)")) {}

  bool Insert(const Sample<wire::TrialCommand>& s) {
    const wire::TrialCommand& m = s.msg;
    if (m.trial_id.empty() || !InRange(m.action, wire::TrialAction::kAbort)) return false;
    return InsertValues(db_, q_, m.trial_id, m.action, m.seq, m.t_ns, s.times.recv_ns,
                        common::JoinWithCommas(m.robot_ids), m.seed, m.duration_s,
                        spec::ControllerParamsJson(m.params));
  }

 private:
  Database& db_;
  Statement q_;
};

// --- the trial row, its parameters and arena, and its start / stop marks -----

std::string ArenaJson(const spec::Arena& arena) {
  auto poly = [](const std::vector<Point2>& pts) {
    std::string out = "[";
    for (size_t i = 0; i < pts.size(); ++i) {
      if (i) out += ',';
      out += '[' + spec::JsonNumber(pts[i].x_m) + ',' + spec::JsonNumber(pts[i].y_m) + ']';
    }
    return out + ']';
  };
  std::string out = "{\"outer\":" + poly(arena.outer) + ",\"holes\":[";
  for (size_t i = 0; i < arena.obstacles.size(); ++i) {
    if (i) out += ',';
    out += poly(arena.obstacles[i]);
  }
  return out + "]}";
}

class TrialTable {
 public:
  explicit TrialTable(Database& db) : db_(db) {}

  // The trial row (kept when one is there), trial_params and arena.
  bool Insert(const queued::Trial& r) {
    const spec::TrialInfo& t = r.info;
    Statement q = db_.Prepare(
        "INSERT INTO trial(trial_id,spec_path,spec_text,params_json,seed,dds_vendor,domain_id,sim_speed,duration_s,"
        "stop_coverage,arena_json,x_min_m,y_min_m,x_max_m,y_max_m,created_ns) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?) "
        "ON CONFLICT(trial_id) DO NOTHING");
    const std::string params = spec::ControllerParamsJson(t.params);
    const std::string arena = ArenaJson(t.arena);
    BindValues(q, t.trial_id, t.spec_path, t.spec_text, params, t.seed, t.dds_vendor, t.domain_id,
               t.sim_speed.value_or(0.0), t.duration_s, t.stop_coverage, arena, t.arena.x_min_m, t.arena.y_min_m,
               t.arena.x_max_m, t.arena.y_max_m, r.created_ns);
    if (!t.sim_speed) q.BindNull(8);             // no sim
    if (!(t.stop_coverage > 0)) q.BindNull(10);  // no coverage stop
    if (!Done(db_, q)) return false;
    InsertParams(t.params);
    InsertArena(t.arena);
    return true;
  }

  bool Insert(const queued::Start& r) {
    Statement q = db_.Prepare("UPDATE trial SET start_ns=?");
    return InsertValues(db_, q, r.start_ns);
  }
  bool Insert(const queued::Stop& r) {
    Statement q = db_.Prepare("UPDATE trial SET stop_ns=?, stop_reason=?");
    return InsertValues(db_, q, r.stop_ns, r.reason);
  }
  bool Insert(const queued::MissingStops& r) {
    Statement q = db_.Prepare("UPDATE trial SET missing_trial_stop=NULLIF(?,'')");
    return InsertValues(db_, q, common::JoinWithCommas(r.robot_ids));
  }

 private:
  void InsertParams(const wire::ControllerParams& params) {
    Statement p = db_.Prepare("INSERT OR REPLACE INTO trial_params(name,value) VALUES(?,?)");
    for (const auto& [name, value] : spec::ControllerParamsFields(params)) {
      InsertValues(db_, p, name, value);
    }
  }

  void InsertArena(const spec::Arena& arena) {
    db_.Exec("DELETE FROM arena");
    Statement v = db_.Prepare("INSERT INTO arena(polygon,vertex,x_m,y_m) VALUES(?,?,?,?)");
    auto put = [&](int polygon, const std::vector<Point2>& pts) {
      for (size_t i = 0; i < pts.size(); ++i) {
        InsertValues(db_, v, polygon, i, pts[i].x_m, pts[i].y_m);
      }
    };
    put(0, arena.outer);
    for (size_t i = 0; i < arena.obstacles.size(); ++i) put(static_cast<int>(i + 1), arena.obstacles[i]);
  }

  Database& db_;
};

// --- agents: spec slots, lost agents and who each robot is (agent_kinds) -----

class AgentsTable {
 public:
  AgentsTable(Database& db, EventsTable& events)
      : db_(db),
        events_(events),
        slot_(db.Prepare("INSERT INTO agents(robot_id,slot,mocap_subject) VALUES(?1,?2,?3) ON CONFLICT(robot_id) "
                         "DO UPDATE SET slot=excluded.slot,mocap_subject=excluded.mocap_subject")),
        lost_(db.Prepare("INSERT INTO agents(robot_id,state) VALUES(?,'LOST') ON CONFLICT(robot_id) DO UPDATE SET "
                         "state='LOST'")),
        kind_(db.Prepare(
            "INSERT INTO agent_kinds(robot_id,kind,mocap_subject,t_ns,recv_ns,reason) VALUES(?,?,?,?,?,?)")) {}

  bool Insert(const queued::Slot& r) {
    return InsertValues(db_, slot_, r.robot_id, spec::kSlotModeNames.Name(r.slot), r.mocap_subject);
  }
  bool Insert(const queued::Lost& r) {
    InsertValues(db_, lost_, r.robot_id);
    return events_.InsertStation(r.robot_id, r.t_ns, r.recv_ns, "AGENT_LOST", r.detail);
  }
  bool Insert(const queued::Kind& r) {
    if (!InsertValues(db_, kind_, r.robot_id, r.kind, r.mocap_subject, r.t_ns, r.recv_ns, r.reason)) return false;
    return r.handover_detail.empty() ||
           events_.InsertStation(r.robot_id, r.t_ns, r.recv_ns, "HANDOVER", r.handover_detail);
  }

 private:
  Database& db_;
  EventsTable& events_;
  Statement slot_, lost_, kind_;
};

// --- what the ground station computes: coverage, alignment, metrics ----------

class ResultsTables {
 public:
  explicit ResultsTables(Database& db)
      : db_(db),
        coverage_(db.Prepare("INSERT INTO coverage(source,t_s,coverage,recv_ns) VALUES(?,?,?,?)")),
        alignment_(db.Prepare("INSERT INTO alignment(robot_id,source,scale,extent_ratio_x,extent_ratio_y,"
                              "ate_rmse_m,drift_per_m,pairs,recv_ns) VALUES(?,?,?,?,?,?,?,?,?)")),
        metric_(db.Prepare("INSERT INTO metrics(name,robot_id,value,recv_ns) VALUES(?,NULLIF(?,''),?,?)")) {}

  bool Insert(const queued::Coverage& r) {
    return InsertValues(db_, coverage_, r.source, r.t_s, r.coverage, r.recv_ns);
  }
  bool Insert(const queued::Alignment& r) {
    const AlignmentResult& a = r.a;
    return InsertValues(db_, alignment_, a.robot_id, a.source, a.scale, a.extent_ratio_x, a.extent_ratio_y,
                        a.ate_rmse_m, a.drift_per_m, a.pairs, r.recv_ns);
  }
  bool Insert(const queued::Metric& r) {
    return InsertValues(db_, metric_, r.name, r.robot_id, r.value, r.recv_ns);
  }

 private:
  Database& db_;
  Statement coverage_, alignment_, metric_;
};

}  // namespace

struct LogTables::Tables {
  explicit Tables(Database& db)
      : telemetry(db, "telemetry", ""),
        mocap(db, "mocap", ",yaw_rad"),
        events(db),
        status(db),
        commands(db),
        trial(db),
        agents(db, events),
        results(db),
        stats(db.Prepare("INSERT INTO recorder_stats(topic,received,written,malformed,recv_ns) "
                         "VALUES(?1,?2,?3,?4,?5) ON CONFLICT(topic) DO UPDATE SET received=excluded.received,"
                         "written=excluded.written,malformed=excluded.malformed,recv_ns=excluded.recv_ns")) {}

  bool Insert(const Sample<wire::Telemetry>& s) { return telemetry.Insert(s, rejected.telemetry); }
  bool Insert(const Sample<wire::MocapPose>& s) { return mocap.Insert(s, rejected.mocap); }
  bool Insert(const Sample<wire::RobotEvent>& s) { return events.Insert(s); }
  bool Insert(const Sample<wire::AgentStatus>& s) { return status.Insert(s); }
  bool Insert(const Sample<wire::TrialCommand>& s) { return commands.Insert(s); }
  bool Insert(const std::unique_ptr<queued::Trial>& r) { return trial.Insert(*r); }
  // Every other row goes to the table writer that has an Insert for it.
  template <typename R>
  bool Insert(const R& r) {
    if constexpr (requires { trial.Insert(r); }) {
      return trial.Insert(r);
    } else if constexpr (requires { agents.Insert(r); }) {
      return agents.Insert(r);
    } else {
      return results.Insert(r);
    }
  }

  BatchedTable<wire::Telemetry> telemetry;
  BatchedTable<wire::MocapPose> mocap;
  EventsTable events;
  StatusTable status;
  CommandsTable commands;
  TrialTable trial;
  AgentsTable agents;
  ResultsTables results;
  Statement stats;
  Rejected rejected;  // by telemetry / mocap since the last FlushPending
};

LogTables::Rejected& LogTables::Rejected::operator+=(const Rejected& o) {
  telemetry += o.telemetry;
  mocap += o.mocap;
  return *this;
}

LogTables::LogTables(const std::string& path) : db_(path, Database::Mode::kReadWriteCreate) {
  db_.Exec("PRAGMA journal_mode=WAL");
  db_.Exec("PRAGMA synchronous=NORMAL");
  db_.Exec("PRAGMA cache_size=-65536");  // 64 MiB page cache: big batches stay in memory
  // Checkpoint the WAL into the main file every ~64 MiB instead of every
  // 4 MiB: fewer checkpoints of pages the next batch rewrites anyway; the WAL
  // file is truncated back to 64 MiB after one. Durability is unchanged (a
  // commit is in the WAL either way). Checkpoints are run by the writer
  // between transactions (LogWriter), not by the COMMIT that crosses the
  // threshold: a 64 MiB checkpoint inside a COMMIT made that transaction last
  // 300+ ms.
  db_.Exec("PRAGMA wal_autocheckpoint=0");
  db_.Exec("PRAGMA journal_size_limit=67108864");
  const int64_t version = db_.UserVersion();
  if (version > kSchemaVersion) {
    throw LogError("log '" + path + "' has schema version " + std::to_string(version) +
                   ", newer than this recorder's " + std::to_string(kSchemaVersion));
  }
  // A log of an older version (a continued recording) gets the columns each
  // version added (schema.sql "Versions").
  if (version != 0 && version < 3) {
    db_.Exec("BEGIN");
    db_.Exec("ALTER TABLE status ADD COLUMN instance_id INTEGER;"
             "ALTER TABLE agents ADD COLUMN instance_id INTEGER;"
             "ALTER TABLE trial ADD COLUMN missing_trial_stop TEXT;");
    db_.Exec("COMMIT");
  }
  // schema.sql: the tables, then (after the "-- @indexes" marker) the
  // indexes, which are built at close.
  const std::string schema = kSchemaSql;
  const size_t marker = schema.find("-- @indexes");
  index_sql_ = marker == std::string::npos ? "" : schema.substr(marker);
  db_.Exec("BEGIN");
  db_.Exec(schema.substr(0, marker));
  db_.Exec("PRAGMA user_version=" + std::to_string(kSchemaVersion));
  db_.Exec("COMMIT");
  tables_ = std::make_unique<Tables>(db_);
}

LogTables::~LogTables() = default;

bool LogTables::Insert(const queued::Row& row) {
  return std::visit([this](const auto& r) { return tables_->Insert(r); }, row);
}

LogTables::Rejected LogTables::FlushPending() {
  tables_->rejected.telemetry += tables_->telemetry.Flush();
  tables_->rejected.mocap += tables_->mocap.Flush();
  return std::exchange(tables_->rejected, Rejected{});
}

void LogTables::WriteStats(const WriterStats& s, int64_t now_ns) {
  Statement& q = tables_->stats;
  for (const auto& [topic, t] : {std::pair{"swarm/telemetry", &s.telemetry}, {"mocap/pose", &s.mocap},
                                 {"swarm/events", &s.events}, {"swarm/status", &s.status},
                                 {"swarm/trial", &s.commands}}) {
    InsertValues(db_, q, topic, t->received, t->written, t->malformed, now_ns);
  }
}

void LogTables::BuildIndexes() { db_.Exec(index_sql_); }

}  // namespace swarm::log
