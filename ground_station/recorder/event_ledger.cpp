#include "ground_station/recorder/event_ledger.h"

namespace swarm::recorder {

bool EventLedger::Admit(const wire::RobotEvent& event) {
  const bool is_stop = event.kind == wire::EventKind::kTrialStop;
  bool admitted = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    admitted = AdmitLocked(event.robot_id, event.trial_id, event.seq, is_stop);
  }
  if (admitted && is_stop) trial_stop_.notify_all();
  return admitted;
}

void EventLedger::Seed(const std::vector<EventKey>& keys) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const EventKey& k : keys) AdmitLocked(k.robot_id, k.trial_id, k.seq, k.is_trial_stop);
    counts_ = {};
  }
  trial_stop_.notify_all();
}

bool EventLedger::AdmitLocked(const std::string& robot_id, const std::string& trial_id, uint32_t seq,
                              bool is_trial_stop) {
  Stream& s = streams_[{robot_id, trial_id}];
  if (seq < s.contiguous || (seq > s.contiguous && !s.above.insert(seq).second)) {
    ++counts_.repeats;
    return false;
  }
  if (seq == s.contiguous) {
    ++s.contiguous;
    while (!s.above.empty() && *s.above.begin() == s.contiguous) {
      s.above.erase(s.above.begin());
      ++s.contiguous;
    }
  }
  if (is_trial_stop) s.trial_stop = true;
  ++counts_.admitted;
  return true;
}

bool EventLedger::HasTrialStop(const std::string& robot_id, const std::string& trial_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = streams_.find({robot_id, trial_id});
  return it != streams_.end() && it->second.trial_stop;
}

std::vector<std::string> EventLedger::MissingLocked(const std::string& trial_id,
                                                    const std::vector<std::string>& robot_ids) const {
  std::vector<std::string> missing;
  for (const std::string& id : robot_ids) {
    const auto it = streams_.find({id, trial_id});
    if (it == streams_.end() || !it->second.trial_stop) missing.push_back(id);
  }
  return missing;
}

std::vector<std::string> EventLedger::WaitForTrialStops(const std::string& trial_id,
                                                        const std::vector<std::string>& robot_ids,
                                                        std::chrono::milliseconds bound) const {
  std::unique_lock<std::mutex> lock(mutex_);
  trial_stop_.wait_for(lock, bound, [&] { return MissingLocked(trial_id, robot_ids).empty(); });
  return MissingLocked(trial_id, robot_ids);
}

EventLedger::Counts EventLedger::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

}  // namespace swarm::recorder
