#include "ground_station/log/log_writer.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <type_traits>
#include <utility>

#include <spdlog/spdlog.h>

#include "common/clock.h"
#include "common/signals.h"
#include "ground_station/log/log_tables.h"
#include "ground_station/log/sqlite_db.h"

namespace swarm::log {

namespace {

// A transaction checks the clock every this many rows (a row takes ~3 us).
constexpr size_t kRowsPerTimeCheck = 256;
// Queue rows reserved up front (per buffer; two buffers swap). Address space
// only until used: ~1.3 s of backlog at 200 000 samples/s.
constexpr size_t kReservedRows = size_t{1} << 18;
// Rows between WAL checkpoints: ~64 MiB of WAL (a row takes ~90 bytes of
// database pages), what wal_autocheckpoint=16384 pages did before.
constexpr int64_t kRowsPerCheckpoint = 700'000;

void AddTopicStats(WriterStats& to, const WriterStats& delta) {
  for (auto [t, d] : {std::pair{&to.telemetry, &delta.telemetry}, {&to.mocap, &delta.mocap},
                      {&to.events, &delta.events}, {&to.status, &delta.status}, {&to.commands, &delta.commands}}) {
    t->received += d->received;
    t->written += d->written;
    t->malformed += d->malformed;
  }
}

// The recorder_stats counters a queued row counts in (samples only).
TopicStats* TopicOf(WriterStats& s, const queued::Sample<wire::Telemetry>&) { return &s.telemetry; }
TopicStats* TopicOf(WriterStats& s, const queued::Sample<wire::MocapPose>&) { return &s.mocap; }
TopicStats* TopicOf(WriterStats& s, const queued::Sample<wire::RobotEvent>&) { return &s.events; }
TopicStats* TopicOf(WriterStats& s, const queued::Sample<wire::AgentStatus>&) { return &s.status; }
TopicStats* TopicOf(WriterStats& s, const queued::Sample<wire::TrialCommand>&) { return &s.commands; }
template <typename R>
TopicStats* TopicOf(WriterStats&, const R&) {
  return nullptr;
}

}  // namespace

LogWriter::LogWriter(LogWriterOptions options) : options_(std::move(options)) {
  const std::filesystem::path dir = std::filesystem::path(options_.path).parent_path();
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw LogError("cannot create the log directory '" + dir.string() + "': " + ec.message());
  }
  tables_ = std::make_unique<LogTables>(options_.path);
  queue_.reserve(kReservedRows);
  thread_ = std::thread([this] { Run(); });
  deadline_flush_ = std::make_unique<common::ShutdownFlush>("closing the log " + options_.path, [this] { Close(); });
}

LogWriter::~LogWriter() { Close(); }

void LogWriter::Push(Row row) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_) return;
  if (queue_.empty()) {
    oldest_queued_ns_ = common::MonotonicNowNs();
    wake_.notify_one();
  }
  queue_.push_back(std::move(row));
  ++pushed_;
  if (queue_.size() > stats_.max_queue) stats_.max_queue = queue_.size();
}

void LogWriter::Append(const wire::Telemetry& s, const RecvTimes& t) { Push(queued::Sample<wire::Telemetry>{s, t}); }
void LogWriter::Append(const wire::MocapPose& s, const RecvTimes& t) { Push(queued::Sample<wire::MocapPose>{s, t}); }
void LogWriter::Append(const wire::RobotEvent& s, const RecvTimes& t) { Push(queued::Sample<wire::RobotEvent>{s, t}); }
void LogWriter::Append(const wire::AgentStatus& s, const RecvTimes& t) { Push(queued::Sample<wire::AgentStatus>{s, t}); }
void LogWriter::Append(const wire::TrialCommand& s, const RecvTimes& t) { Push(queued::Sample<wire::TrialCommand>{s, t}); }
void LogWriter::WriteTrial(const spec::TrialInfo& info, int64_t created_ns) {
  Push(std::make_unique<queued::Trial>(queued::Trial{info, created_ns}));
}
void LogWriter::MarkStart(int64_t start_ns) { Push(queued::Start{start_ns}); }
void LogWriter::MarkStop(int64_t stop_ns, const std::string& reason) { Push(queued::Stop{stop_ns, reason}); }
void LogWriter::MarkMissingTrialStops(const std::vector<std::string>& robot_ids) {
  Push(queued::MissingStops{robot_ids});
}
void LogWriter::WriteSlot(const std::string& robot_id, spec::SlotMode slot, const std::string& mocap_subject) {
  Push(queued::Slot{robot_id, slot, mocap_subject});
}
void LogWriter::WriteAgentLost(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const std::string& detail) {
  Push(queued::Lost{robot_id, t_ns, recv_ns, detail});
}
void LogWriter::WriteAgentKind(const std::string& robot_id, const std::string& kind, const std::string& mocap_subject,
                               int64_t t_ns, int64_t recv_ns, const std::string& reason) {
  Push(queued::Kind{robot_id, kind, mocap_subject, t_ns, recv_ns, reason, ""});
}
void LogWriter::WriteHandover(const std::string& robot_id, int64_t t_ns, int64_t recv_ns, const std::string& kind,
                              const std::string& mocap_subject, const std::string& reason, const std::string& detail) {
  Push(queued::Kind{robot_id, kind, mocap_subject, t_ns, recv_ns, reason, detail.empty() ? "{}" : detail});
}
void LogWriter::WriteCoverage(const std::string& source, double t_s, double coverage, int64_t recv_ns) {
  Push(queued::Coverage{source, t_s, coverage, recv_ns});
}
void LogWriter::WriteAlignment(const Alignment& a, int64_t recv_ns) { Push(queued::Alignment{a, recv_ns}); }
void LogWriter::WriteMetric(const std::string& name, const std::string& robot_id, double value, int64_t recv_ns) {
  Push(queued::Metric{name, robot_id, value, recv_ns});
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
    tables_->BuildIndexes();
    // Fold the WAL back into the main file so the log is a single file again.
    tables_->db().Exec("PRAGMA wal_checkpoint(TRUNCATE)");
  } catch (const LogError& e) {
    spdlog::warn("log: checkpoint on close failed: {}", e.what());
  }
  tables_.reset();
  flushed_.notify_all();
}

WriterStats LogWriter::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void LogWriter::Run() {
  std::vector<Row> batch;
  // Room for a backlog of kReservedRows without growing the queue: a
  // producer grows it while holding the mutex (moving every queued row),
  // which stalls the DDS thread that pushes.
  batch.reserve(kReservedRows);
  for (;;) {
    const Taken taken = TakeBatch(batch);
    WriteBatch(batch);
    batch.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = taken.target;
    flushed_.notify_all();
    if (taken.last && queue_.empty()) return;
  }
}

// Waits until the oldest queued row is max_commit_interval_ns old, or a
// flush or close is asked for, then swaps the queue into `batch`.
LogWriter::Taken LogWriter::TakeBatch(std::vector<Row>& batch) {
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
  return Taken{pushed_, closing_};
}

// One transaction per at most max_commit_interval_ns of writing: a backlog
// (the queue grew while a commit ran) is split, so no transaction holds more
// than ~100 ms of work and a kill loses at most the rows of the transaction
// in progress.
void LogWriter::WriteBatch(const std::vector<Row>& batch) {
  size_t begin = 0;
  while (begin < batch.size()) {
    const Transaction t = WriteTransaction(batch, begin);
    Committed(t);
    begin = t.end;
  }
}

// Writes rows from `begin` on until the insert budget is used, then the
// recorder_stats rows, and commits. On a failure nothing of it is in the log.
LogWriter::Transaction LogWriter::WriteTransaction(const std::vector<Row>& batch, size_t begin) {
  // The COMMIT writes the transaction's pages to the WAL, measured at ~30 %
  // of the insert time: inserting stops at 70 % of the interval so
  // BEGIN..COMMIT stays within it.
  const int64_t insert_budget_ns = options_.max_commit_interval_ns * 7 / 10;
  const int64_t start_ns = common::MonotonicNowNs();
  Transaction t;
  t.end = begin;
  try {
    tables_->db().Exec("BEGIN");
    while (t.end < batch.size()) {
      const Row& row = batch[t.end];
      const bool ok = tables_->Insert(row);
      if (ok) ++t.written;
      if (TopicStats* s = std::visit([&t](const auto& r) { return TopicOf(t.delta, r); }, row)) {
        ++s->received;
        ++(ok ? s->written : s->malformed);
      }
      ++t.end;
      if ((t.end - begin) % kRowsPerTimeCheck == 0 && common::MonotonicNowNs() - start_ns >= insert_budget_ns) break;
    }
    const LogTables::Rejected rejected = tables_->FlushPending();
    t.delta.telemetry.written -= rejected.telemetry;
    t.delta.telemetry.malformed += rejected.telemetry;
    t.delta.mocap.written -= rejected.mocap;
    t.delta.mocap.malformed += rejected.mocap;
    t.written -= rejected.telemetry + rejected.mocap;
    // No lock inside the transaction: producers hold the queue's mutex while
    // they push (and grow) the queue.
    WriterStats total = topic_totals_;
    AddTopicStats(total, t.delta);
    tables_->WriteStats(total, common::RealtimeNowNs());
    tables_->db().Exec("COMMIT");
  } catch (const LogError& e) {
    spdlog::error("log: commit of {} rows failed: {}", t.end - begin, e.what());
    try {
      tables_->db().Exec("ROLLBACK");
    } catch (const LogError&) {
    }
    t.written = 0;
    // Every sample of the transaction counts as received and malformed.
    for (TopicStats* s : {&t.delta.telemetry, &t.delta.mocap, &t.delta.events, &t.delta.status, &t.delta.commands}) {
      s->written = 0;
      s->malformed = s->received;
    }
    if (t.end == begin) t.end = batch.size();  // BEGIN failed: give the rows up
  }
  t.duration_ns = common::MonotonicNowNs() - start_ns;
  return t;
}

// After a transaction (committed or rolled back): the counters, on_commit,
// and every ~64 MiB of rows a WAL checkpoint (readers keep reading; a
// PASSIVE checkpoint never waits).
void LogWriter::Committed(const Transaction& t) {
  AddTopicStats(topic_totals_, t.delta);
  int64_t committed = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    AddTopicStats(stats_, t.delta);
    stats_.max_transaction_ns = std::max(stats_.max_transaction_ns, t.duration_ns);
    ++stats_.commits;
    stats_.rows_committed += t.written;
    committed = stats_.rows_committed;
  }
  if (options_.on_commit) options_.on_commit(committed);
  rows_since_checkpoint_ += t.written;
  if (rows_since_checkpoint_ < kRowsPerCheckpoint) return;
  rows_since_checkpoint_ = 0;
  try {
    tables_->db().Exec("PRAGMA wal_checkpoint(PASSIVE)");
  } catch (const LogError& e) {
    spdlog::warn("log: checkpoint failed: {}", e.what());
  }
}

}  // namespace swarm::log
