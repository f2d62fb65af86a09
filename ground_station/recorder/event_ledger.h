// EventLedger: which robot events the log already has, by (robot_id,
// trial_id, seq), and which robots' TRIAL_STOP is among them.
//
// swarm/events is transient-local (docs/design.md section 4): a writer sends
// its history again to every reader that matches it, so a recorder that
// matches late, matches again after a partition or resumes a log receives
// events it may already hold. The ledger lets each one into the log once.
// Pure logic, thread-safe.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ground_station/log/log_reader.h"
#include "idl/wire_types.h"

namespace swarm::recorder {

using log::EventKey;

class EventLedger {
 public:
  // True the first time (robot_id, trial_id, seq) is offered, false for a
  // repeat. Wakes WaitForTrialStops when it is a first TRIAL_STOP.
  bool Admit(const wire::RobotEvent& event);
  // Events already in a log that is being continued.
  void Seed(const std::vector<EventKey>& keys);

  bool HasTrialStop(const std::string& robot_id, const std::string& trial_id) const;
  // Waits up to `bound` until every robot of `robot_ids` has a TRIAL_STOP for
  // `trial_id`; returns those that still have none (empty: all in).
  std::vector<std::string> WaitForTrialStops(const std::string& trial_id, const std::vector<std::string>& robot_ids,
                                             std::chrono::milliseconds bound) const;

  // Offers so far (since construction or the last Seed), read under one lock:
  // admitted + repeats is every event offered.
  struct Counts {
    // Events let into the log.
    int64_t admitted = 0;
    // Events refused as repeats of ones already in.
    int64_t repeats = 0;
  };
  Counts counts() const;
  int64_t admitted() const { return counts().admitted; }
  int64_t repeats() const { return counts().repeats; }

 private:
  // One robot in one trial. Seqs run from 0 per trial and mostly arrive in
  // order: those below `contiguous` are all in; the few above it in `above`.
  struct Stream {
    uint32_t contiguous = 0;
    std::set<uint32_t> above;
    bool trial_stop = false;
  };
  bool AdmitLocked(const std::string& robot_id, const std::string& trial_id, uint32_t seq, bool is_trial_stop);
  std::vector<std::string> MissingLocked(const std::string& trial_id, const std::vector<std::string>& robot_ids) const;

  mutable std::mutex mutex_;
  mutable std::condition_variable trial_stop_;
  std::map<std::pair<std::string, std::string>, Stream> streams_;  // (robot_id, trial_id)
  Counts counts_;
};

}  // namespace swarm::recorder
