#include "ground_station/log/log_reader.h"

#include <filesystem>
#include <type_traits>

#include "ground_station/log/log_writer.h"
#include "idl/wire_names.h"
#include "spec/controller_params_io.h"

namespace swarm::log {

namespace {

// The columns each Read*Since row reads: `id`, then the record's fields
// (analysis/samples.h), each from the column of its name.
#define SWARM_COLUMN(type, name, init) "," #name
const char* const kTruthSelect = "SELECT id" SWARM_RECORD_FIELDS_TruthSample(SWARM_COLUMN) " FROM mocap ";
const char* const kOdomSelect = "SELECT id" SWARM_RECORD_FIELDS_OdomSample(SWARM_COLUMN) " FROM telemetry ";
const char* const kEventSelect = "SELECT id" SWARM_RECORD_FIELDS_EventSample(SWARM_COLUMN) " FROM events ";
#undef SWARM_COLUMN

const char* const kTables[] = {"trial",  "arena",    "trial_params", "agents",    "status",  "telemetry",
                               "mocap",  "events",   "commands",     "coverage",  "alignment", "metrics",
                               "recorder_stats"};

}  // namespace

LogReader::LogReader(const std::string& path) : db_([&] {
  // SQLite would create an empty file for a missing path only in write mode;
  // read-only fails with a vaguer message, so check first.
  if (!std::filesystem::exists(path)) throw LogError("no log at '" + path + "'");
  return path;
}(), Database::Mode::kReadOnly) {
  try {
    schema_version_ = db_.UserVersion();
  } catch (const LogError& e) {
    throw LogError("'" + path + "' is not a trial log: " + e.what());
  }
  if (schema_version_ < 1) throw LogError("'" + path + "' is not a trial log (user_version 0)");
  const std::string page = "WHERE id>? ORDER BY id LIMIT ?";
  truth_ = db_.Prepare(kTruthSelect + page);
  odom_ = db_.Prepare(kOdomSelect + page);
  events_ = db_.Prepare(kEventSelect + page);
}

LogReader::~LogReader() = default;

std::optional<TrialRow> LogReader::Trial() {
  // Columns added after version 1 are read only from logs that have them.
  const std::string v3 = schema_version_ >= 3 ? "missing_trial_stop" : "NULL";
  Statement q = db_.Prepare(
      "SELECT trial_id,spec_path,spec_text,params_json,seed,dds_vendor,domain_id,sim_speed,duration_s,stop_coverage,"
      "x_min_m,y_min_m,x_max_m,y_max_m,created_ns,start_ns,stop_ns,stop_reason," + v3 + " FROM trial ORDER BY id LIMIT 1");
  if (!q.Step()) return std::nullopt;
  TrialRow t;
  t.trial_id = q.ColumnText(0);
  t.spec_path = q.ColumnText(1);
  t.spec_text = q.ColumnText(2);
  t.params_json = q.ColumnText(3);
  t.seed = q.ColumnInt(4);
  t.dds_vendor = q.ColumnText(5);
  t.domain_id = static_cast<int>(q.ColumnInt(6));
  if (!q.ColumnIsNull(7)) t.sim_speed = q.ColumnDouble(7);
  t.duration_s = q.ColumnDouble(8);
  if (!q.ColumnIsNull(9)) t.stop_coverage = q.ColumnDouble(9);
  t.x_min_m = q.ColumnDouble(10);
  t.y_min_m = q.ColumnDouble(11);
  t.x_max_m = q.ColumnDouble(12);
  t.y_max_m = q.ColumnDouble(13);
  t.created_ns = q.ColumnInt(14);
  if (!q.ColumnIsNull(15)) t.start_ns = q.ColumnInt(15);
  if (!q.ColumnIsNull(16)) t.stop_ns = q.ColumnInt(16);
  t.stop_reason = q.ColumnText(17);
  t.missing_trial_stop = q.ColumnText(18);
  return t;
}

analysis::ArenaPolygon LogReader::Arena() {
  analysis::ArenaPolygon arena;
  Statement q = db_.Prepare("SELECT polygon,x_m,y_m FROM arena ORDER BY polygon,vertex");
  while (q.Step()) {
    const int64_t polygon = q.ColumnInt(0);
    const Point2 p{q.ColumnDouble(1), q.ColumnDouble(2)};
    if (polygon == 0) {
      arena.vertices.push_back(p);
    } else {
      if (static_cast<int64_t>(arena.holes.size()) < polygon) arena.holes.resize(polygon);
      arena.holes[polygon - 1].push_back(p);
    }
  }
  return arena;
}

std::vector<AgentRow> LogReader::Agents() {
  std::vector<AgentRow> out;
  const std::string v3 = schema_version_ >= 3 ? "instance_id" : "NULL";
  Statement q = db_.Prepare("SELECT robot_id,kind,dds_vendor,mocap_subject,slot,state,host,first_seen_ns,last_seen_ns," +
                            v3 + " FROM agents ORDER BY robot_id");
  while (q.Step()) {
    AgentRow a;
    a.info.robot_id = q.ColumnText(0);
    // An agent never seen but in the spec was meant to be simulated or real:
    // 'SIM' unless the slot said real.
    const std::string kind = q.ColumnText(1);
    a.slot = q.ColumnText(4);
    a.info.kind = kind == "REAL" || (kind.empty() && a.slot == "real") ? wire::AgentKind::kReal : wire::AgentKind::kSim;
    a.info.dds_vendor = q.ColumnText(2);
    a.info.mocap_subject = q.ColumnText(3);
    a.state = q.ColumnText(5);
    a.host = q.ColumnText(6);
    a.first_seen_ns = q.ColumnInt(7);
    a.last_seen_ns = q.ColumnInt(8);
    a.instance_id = static_cast<uint64_t>(q.ColumnInt(9));
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<analysis::AgentSegment> LogReader::AgentSegments() {
  std::vector<analysis::AgentSegment> out;
  if (schema_version_ < 2) return out;
  Statement q = db_.Prepare("SELECT robot_id,kind,mocap_subject,t_ns,reason FROM agent_kinds ORDER BY id");
  while (q.Step()) {
    analysis::AgentSegment s;
    s.robot_id = q.ColumnText(0);
    s.kind = q.ColumnText(1) == "REAL" ? wire::AgentKind::kReal : wire::AgentKind::kSim;
    s.mocap_subject = q.ColumnText(2);
    s.t_ns = q.ColumnInt(3);
    s.reason = q.ColumnText(4);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> LogReader::TrialParams() {
  std::vector<std::pair<std::string, std::string>> out;
  Statement q = db_.Prepare("SELECT name,value FROM trial_params ORDER BY id");
  while (q.Step()) out.emplace_back(q.ColumnText(0), q.ColumnText(1));
  return out;
}

namespace {

// One column into a field of its type: enums from their names, the sensor's
// NULL as -1 (no sensor).
void Read(Statement& q, int i, std::string& v) { v = q.ColumnText(i); }
void Read(Statement& q, int i, double& v) { v = q.ColumnDouble(i); }
void Read(Statement& q, int i, bool& v) { v = q.ColumnInt(i) != 0; }
void Read(Statement& q, int i, int16_t& v) { v = static_cast<int16_t>(q.ColumnIsNull(i) ? -1 : q.ColumnInt(i)); }
template <typename T>
  requires std::is_integral_v<T>
void Read(Statement& q, int i, T& v) {
  v = static_cast<T>(q.ColumnInt(i));
}
// Enumerators are stored by name (wire::EnumName); an unknown name leaves v as it was.
template <typename E>
  requires std::is_enum_v<E>
void Read(Statement& q, int i, E& v) {
  if (const auto e = wire::NamesOf(v).Parse(q.ColumnText(i))) v = *e;
}

// The rows of kTruthSelect, kOdomSelect and kEventSelect: columns 1, 2, ...
// (0 is the id) into the record's fields, in order.
#define SWARM_READ_COLUMN(type, name, init) Read(q, ++i, s.name);
#define SWARM_RECORD_ROW(Record)                 \
  analysis::Record Record##Row(Statement& q) {   \
    analysis::Record s;                          \
    int i = 0;                                   \
    SWARM_RECORD_FIELDS_##Record(SWARM_READ_COLUMN) \
    return s;                                    \
  }
SWARM_RECORD_ROW(TruthSample)
SWARM_RECORD_ROW(OdomSample)
SWARM_RECORD_ROW(EventSample)
#undef SWARM_RECORD_ROW
#undef SWARM_READ_COLUMN

}  // namespace

namespace {

// The rows of a prepared "... WHERE id>? ORDER BY id LIMIT ?" statement.
template <typename T>
Page<T> PageOf(Statement& q, T (*row)(Statement&), int64_t after_id, int64_t limit) {
  Page<T> page;
  page.last_id = after_id;
  q.BindInt(1, after_id);
  q.BindInt(2, limit);
  while (q.Step()) {
    page.last_id = q.ColumnInt(0);
    page.rows.push_back(row(q));
  }
  q.Reset();
  return page;
}

}  // namespace

Page<analysis::TruthSample> LogReader::TruthSince(int64_t after_id, int64_t limit) {
  return PageOf(truth_, TruthSampleRow, after_id, limit);
}

Page<analysis::OdomSample> LogReader::OdomSince(int64_t after_id, int64_t limit) {
  return PageOf(odom_, OdomSampleRow, after_id, limit);
}

Page<analysis::EventSample> LogReader::EventsSince(int64_t after_id, int64_t limit) {
  return PageOf(events_, EventSampleRow, after_id, limit);
}

std::vector<CoveragePoint> LogReader::Coverage(const std::string& source) {
  std::vector<CoveragePoint> out;
  Statement q = db_.Prepare("SELECT t_s,coverage FROM coverage WHERE source=? ORDER BY id");
  q.BindText(1, source);
  while (q.Step()) out.push_back({q.ColumnDouble(0), q.ColumnDouble(1)});
  return out;
}

std::vector<EventKey> LogReader::EventKeys() {
  std::vector<EventKey> out;
  Statement q = db_.Prepare("SELECT robot_id,trial_id,seq,kind FROM events WHERE kind NOT IN ('AGENT_LOST','HANDOVER') ORDER BY id");
  while (q.Step()) {
    out.push_back({q.ColumnText(0), q.ColumnText(1), static_cast<uint32_t>(q.ColumnInt(2)), q.ColumnText(3) == "TRIAL_STOP"});
  }
  return out;
}

namespace {

// Runs `read` in one read transaction: every table from the same snapshot.
template <typename Read>
void InOneSnapshot(Database& db, Read&& read) {
  db.Exec("BEGIN");
  try {
    read();
  } catch (...) {
    db.Exec("COMMIT");
    throw;
  }
  db.Exec("COMMIT");
}

}  // namespace

analysis::TrialData LogReader::ReadTrialData() {
  analysis::TrialData data;
  InOneSnapshot(db_, [&] {
    data.arena = Arena();
    for (AgentRow& a : Agents()) data.agents.push_back(std::move(a.info));
    data.segments = AgentSegments();
    data.truth = TruthSince(0).rows;
    data.odom = OdomSince(0).rows;
    data.events = EventsSince(0).rows;
    if (const auto t = Trial(); t && t->start_ns) data.start_recv_ns = *t->start_ns;
  });
  return data;
}

RobotHistory LogReader::ReadRobotHistory(const std::string& robot_id, const std::string& subject) {
  RobotHistory h;
  InOneSnapshot(db_, [&] {
    Statement e = db_.Prepare(std::string(kEventSelect) + "WHERE robot_id=? ORDER BY id");
    e.BindText(1, robot_id);
    while (e.Step()) h.events.push_back(EventSampleRow(e));
    Statement o = db_.Prepare(std::string(kOdomSelect) + "WHERE robot_id=? ORDER BY t_ns DESC, id DESC LIMIT 1");
    o.BindText(1, robot_id);
    if (o.Step()) h.last_odom = OdomSampleRow(o);
    Statement t =
        db_.Prepare(std::string(kTruthSelect) + "WHERE subject=? AND occluded=0 ORDER BY t_ns DESC, id DESC LIMIT 1");
    t.BindText(1, subject);
    if (t.Step()) h.last_truth = TruthSampleRow(t);
  });
  return h;
}

int64_t LogReader::Count(const std::string& table) {
  bool known = false;
  for (const char* t : kTables) known = known || table == t;
  if (!known) throw LogError("no table '" + table + "' in the log schema");
  Statement q = db_.Prepare("SELECT COUNT(*) FROM " + table);
  return q.Step() ? q.ColumnInt(0) : 0;
}

}  // namespace swarm::log
