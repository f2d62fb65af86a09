// The SQLite side of LogWriter: one read-write connection to a trial log and
// a writer per table (its SQL, validation and binding: log_tables.cpp). Used
// only by LogWriter's writer thread, which decides the transactions
// (log_writer.h); this class never begins or commits one except to apply the
// schema when it opens.
//
// Opening applies the connection settings (WAL, synchronous=NORMAL, no
// automatic checkpoints: LogWriter runs them between transactions), brings a
// log of an older schema version up to kSchemaVersion and creates the tables
// (schema.sql); the indexes are built at close (BuildIndexes).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ground_station/log/log_rows.h"
#include "ground_station/log/log_writer.h"
#include "ground_station/log/sqlite_db.h"

namespace swarm::log {

class LogTables {
 public:
  // Throws LogError naming the path (missing directory, not SQLite, a newer
  // schema version).
  explicit LogTables(const std::string& path);
  ~LogTables();

  // Writes one queued row (inside the caller's transaction). True when it
  // was written, or, for telemetry and mocap, validated and held for a
  // multi-row INSERT: FlushPending says which of those SQLite then refused.
  // False: malformed (empty key, non-finite pose, enumerator out of range)
  // or refused by SQLite; nothing of it is in the log.
  bool Insert(const queued::Row& row);

  // Rows of telemetry and mocap that Insert() counted but SQLite refused.
  struct Rejected {
    int64_t telemetry = 0, mocap = 0;
    Rejected& operator+=(const Rejected& o);
  };
  // Inserts the held telemetry and mocap rows (call before COMMIT); what was
  // refused since the last call.
  Rejected FlushPending();

  // recorder_stats: one row per topic, `now_ns` on the recorder clock.
  void WriteStats(const WriterStats& stats, int64_t now_ns);

  Database& db() { return db_; }
  // Creates schema.sql's indexes (the part after "-- @indexes").
  void BuildIndexes();

 private:
  struct Tables;  // the per-table writers

  Database db_;
  std::string index_sql_;
  std::unique_ptr<Tables> tables_;
};

}  // namespace swarm::log
