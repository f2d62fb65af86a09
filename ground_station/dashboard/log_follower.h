// LogFollower: keeps a TrialModel in step with a trial log that may still be
// growing. Each Poll() reads, through the recorder library's read-only
// LogReader, every row committed since the previous poll and feeds it to the
// model ("rows with id > the last id seen": the log's ids only grow).
//
// The model's trial clock (analysis::TrialClock) is estimated from the log's
// first samples. When that estimate would change (the first data arrives, an
// agent's kind changes the clock rule, START gets its time, or a new source
// appears in a recorder-aligned trial) the model is rebuilt from the start of
// the log and the epoch increases: the page then reloads.
//
// Thread use: one thread calls Poll(); readers lock mutex() and read model()
// and epoch(). Rows are read from SQLite outside the lock; only feeding the
// model holds it, chunk by chunk, so a large finished log never stalls the page.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "ground_station/dashboard/trial_model.h"
#include "ground_station/log/log_reader.h"

namespace swarm::dashboard {

struct FollowerOptions {
  ModelOptions model;
  int clock_sample_rows = 20000;   // first rows of telemetry and of mocap the clock is estimated from
  int chunk_rows = 20000;          // rows per table read and fed per lock
  int max_rows_per_poll = 400000;  // then the poll returns; the next one goes on

  std::string Validate() const;
};

class LogFollower {
 public:
  // Opens `path` read-only. Throws log::LogError naming the file when it is
  // missing, not SQLite, or not a trial log of a known schema version.
  LogFollower(const std::string& path, const FollowerOptions& options);
  ~LogFollower();

  // Reads what was committed since the last poll. Returns true when the
  // model changed; `more` is set when rows are left for the next poll.
  // Errors reading the log (a locked or corrupt file) come back in `error`.
  bool Poll(bool* more, std::string* error);

  std::mutex& mutex() const { return mutex_; }
  // Under mutex(): never null after the first Poll().
  const TrialModel* model() const { return model_.get(); }
  uint64_t epoch() const { return epoch_; }
  const std::string& log_path() const { return path_; }

 private:
  struct Chunk {
    log::Page<analysis::OdomSample> odom;
    log::Page<analysis::TruthSample> truth;
    log::Page<analysis::EventSample> events;
    bool full = false;
  };
  Chunk ReadChunk();
  bool PollOnce(bool* more);
  void Rebuild(const std::optional<log::TrialRow>& trial, const std::vector<log::AgentRow>& agents,
               const Chunk& incoming);
  bool NeedsRebuild(const std::optional<log::TrialRow>& trial, const std::vector<log::AgentRow>& agents,
                    const Chunk& incoming) const;
  void ReadMemorySizes();
  static std::string KindSignature(const std::vector<log::AgentRow>& agents);

  std::string path_;
  FollowerOptions options_;
  std::unique_ptr<log::LogReader> reader_;
  // A second read-only connection for what LogReader does not offer: the
  // commit counter (PRAGMA data_version) and telemetry's memory_size.
  std::unique_ptr<log::Database> db_;
  mutable std::mutex mutex_;
  std::unique_ptr<TrialModel> model_;
  uint64_t epoch_ = 0;
  int64_t data_version_ = -1;
  bool catching_up_ = false;
  int64_t last_odom_id_ = 0, last_truth_id_ = 0, last_event_id_ = 0;
  // What the current clock was estimated from.
  bool clock_has_data_ = false;
  bool clock_shared_ = false;
  bool clock_had_start_ = false;
  std::string clock_kinds_;
  std::set<std::string> clock_robots_, clock_subjects_;
  bool finished_aligned_ = false;
  // The model was built before the trial row (and its arena) was committed.
  bool arena_known_ = false;
};

}  // namespace swarm::dashboard
