// The trial log writer: one SQLite file per trial (schema: schema.sql).
// This class is the queue and the transaction policy; the SQL of each table
// (statements, validation, binding) is LogTables' (log_tables.h).
//
// Producers (DDS reader callbacks, the orchestrator) call the Append*/Mark*
// methods from any thread; they only copy the row into an in-memory queue and
// never block on disk. One writer thread drains the queue in transactions that
// are committed at most `max_commit_interval_ns` (100 ms) after the oldest
// queued row arrived, using prepared statements. Under a backlog (rows
// arriving faster than SQLite takes them) a transaction still ends after
// ~`max_commit_interval_ns` of writing, and WAL checkpoints run between
// transactions, so BEGIN..COMMIT stays near the interval (measured 94-109 ms
// for 100 ms). The database is in WAL mode with synchronous=NORMAL: every
// commit survives the process being killed
// (SIGKILL included), and readers (LogReader) see committed rows while the
// writer writes. An OS crash or power loss may lose the last commits.
//
// A sample that cannot be written whole (empty key, non-finite pose,
// enumerator out of range, SQLite rejecting the row) is counted as malformed
// in recorder_stats and not written at all.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ground_station/log/log_rows.h"
#include "idl/wire_types.h"
#include "spec/trial_info.h"
#include "spec/trial_spec.h"

namespace swarm::common {
class ShutdownFlush;
}

namespace swarm::log {

class LogTables;

// The schema version this writer creates (PRAGMA user_version).
constexpr int kSchemaVersion = 3;

// The schema text (schema.sql, compiled in).
extern const char* const kSchemaSql;

struct LogWriterOptions {
  std::string path;                          // created (with its directory) if missing
  int64_t max_commit_interval_ns = 100'000'000;  // a queued row is committed within this
  // Called on the writer thread after each commit with the total rows
  // committed so far (tests and the SIGKILL test use it).
  std::function<void(int64_t rows_committed)> on_commit;
};

// Per-topic counters (recorder_stats).
struct TopicStats {
  int64_t received = 0;
  int64_t written = 0;
  int64_t malformed = 0;
};

struct WriterStats {
  TopicStats telemetry, mocap, events, status, commands;
  int64_t commits = 0;
  int64_t rows_committed = 0;  // every table, including trial/agents/metrics rows
  size_t max_queue = 0;        // deepest queue seen (rows)
  int64_t max_transaction_ns = 0;  // longest BEGIN..COMMIT seen (steady clock)
};

class LogWriter {
 public:
  // Creates or opens the log at options.path, applies the schema. Throws
  // LogError (ground_station/log/sqlite_db.h) naming the path.
  explicit LogWriter(LogWriterOptions options);
  ~LogWriter();  // Close()
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // Samples from DDS (thread-safe, non-blocking).
  void Append(const wire::Telemetry& sample, const RecvTimes& times);
  void Append(const wire::MocapPose& sample, const RecvTimes& times);
  void Append(const wire::RobotEvent& sample, const RecvTimes& times);
  void Append(const wire::AgentStatus& sample, const RecvTimes& times);
  void Append(const wire::TrialCommand& sample, const RecvTimes& times);

  // Trial bookkeeping (thread-safe, queued in order with the samples).
  void WriteTrial(const spec::TrialInfo& info, int64_t created_ns);
  void MarkStart(int64_t start_ns);
  void MarkStop(int64_t stop_ns, const std::string& reason);
  // Robots whose TRIAL_STOP had not arrived when recording ended (empty:
  // all had; trial.missing_trial_stop).
  void MarkMissingTrialStops(const std::vector<std::string>& robot_ids);
  // A spec slot: creates/updates the agents row's slot and mocap subject.
  void WriteSlot(const std::string& robot_id, spec::SlotMode slot, const std::string& mocap_subject);
  // An agent lost liveliness: agents.state = 'LOST' plus an AGENT_LOST event
  // (t_ns: ns since start on the recorder clock).
  void WriteAgentLost(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const std::string& detail);
  // Who robot_id is from trial time t_ns (ns since start, recorder clock)
  // on: its kind ('REAL' | 'SIM') and the mocap subject of its truth
  // (agent_kinds). `reason`: 'start' at START, else why it changed. A
  // hand-over also writes a HANDOVER event with `detail` (JSON).
  void WriteAgentKind(const std::string& robot_id, const std::string& kind, const std::string& mocap_subject,
                      int64_t t_ns, int64_t recv_ns, const std::string& reason);
  void WriteHandover(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const std::string& kind,
                     const std::string& mocap_subject, const std::string& reason, const std::string& detail);
  void WriteCoverage(const std::string& source, double t_s, double coverage, int64_t recv_ns);
  using Alignment = AlignmentResult;
  void WriteAlignment(const Alignment& a, int64_t recv_ns);
  void WriteMetric(const std::string& name, const std::string& robot_id, double value, int64_t recv_ns);

  // Blocks until everything queued before the call is committed.
  void Flush();
  // Flushes, stops the writer thread, checkpoints and closes. Idempotent.
  // The process's shutdown deadline (common/signals.h) calls it too, so a
  // process stuck on its way out still leaves a closed log.
  void Close();

  WriterStats stats() const;
  const std::string& path() const { return options_.path; }

 private:
  using Row = queued::Row;
  // What the writer thread took from the queue.
  struct Taken {
    uint64_t target = 0;  // rows pushed when it took them: done once they are written
    bool last = false;    // closing: nothing more will be queued
  };
  // One transaction's outcome.
  struct Transaction {
    size_t end = 0;        // rows [begin, end) of the batch are done
    WriterStats delta;     // their recorder_stats counts
    int64_t written = 0;   // rows in the log
    int64_t duration_ns = 0;
  };

  void Push(Row row);
  // Writer thread:
  void Run();
  Taken TakeBatch(std::vector<Row>& batch);
  void WriteBatch(const std::vector<Row>& batch);
  Transaction WriteTransaction(const std::vector<Row>& batch, size_t begin);
  void Committed(const Transaction& t);

  LogWriterOptions options_;
  std::unique_ptr<LogTables> tables_;  // SQLite side, used only by the writer thread
  WriterStats topic_totals_;           // what the log's recorder_stats says; writer thread only
  int64_t rows_since_checkpoint_ = 0;  // writer thread only

  mutable std::mutex mutex_;
  std::condition_variable wake_;     // writer: rows queued, flush or close
  std::condition_variable flushed_;  // Flush(): a commit finished
  std::vector<Row> queue_;
  int64_t oldest_queued_ns_ = 0;    // steady clock of the oldest queued row, 0 = empty
  uint64_t pushed_ = 0;             // rows pushed so far
  uint64_t done_ = 0;               // rows committed (or rejected) so far
  bool flush_requested_ = false;
  bool closing_ = false;
  WriterStats stats_;
  std::thread thread_;
  // Last: removed first on destruction, waiting for a Close() it is running.
  std::unique_ptr<common::ShutdownFlush> deadline_flush_;
};

}  // namespace swarm::log
