// The recorder: subscribes to every swarm topic on one DDS participant and
// hands each sample, with its DDS source time and the receive time, to a
// LogWriter. Observers (the orchestrator, the live monitor) get the same
// samples on the DDS callback thread: they must be quick.
//
// Topics recorded: swarm/trial, swarm/status, swarm/telemetry, swarm/events,
// mocap/pose. (sim/* topics are simulator internals and are not recorded.)
//
// Events go through an EventLedger: each (robot_id, trial_id, seq) reaches
// the log and the observers once, however often transient-local history
// delivers it. At the trial's end DrainEvents waits (bounded) for every
// robot's TRIAL_STOP, the last reliable sample each robot sends.
#pragma once

#include <atomic>
#include <functional>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ground_station/log/log_writer.h"
#include "ground_station/recorder/event_ledger.h"
#include "swarm_dds/participant.h"

namespace swarm::recorder {

// Optional per-sample hooks, all called on DDS threads.
struct RecorderObservers {
  std::function<void(const wire::AgentStatus&, const dds::SampleInfo&)> on_status;
  // An agent's status instance lost liveliness (or was unregistered).
  std::function<void(const std::string& robot_id)> on_agent_lost;
  std::function<void(const wire::Telemetry&, const dds::SampleInfo&)> on_telemetry;
  std::function<void(const wire::MocapPose&, const dds::SampleInfo&)> on_mocap;
  std::function<void(const wire::RobotEvent&, const dds::SampleInfo&)> on_event;
  std::function<void(const wire::TrialCommand&, const dds::SampleInfo&)> on_command;
};

struct RecorderOptions {
  // Only this trial's events are recorded (empty: every trial's, until
  // FollowTrial). Transient-local writers also send what long-lived agents
  // wrote in earlier trials.
  std::string trial_id;
  // Events the log already holds (a continued log): not recorded again.
  std::vector<EventKey> logged_events;
};

class Recorder {
 public:
  // `writer` may be null (observe only, e.g. `swarm-gs agents`). Both
  // `participant` and `writer` must outlive the Recorder.
  Recorder(dds::Participant& participant, log::LogWriter* writer, RecorderObservers observers = {},
           RecorderOptions options = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Whether liveliness losses are written to the log as AGENT_LOST (the
  // orchestrator turns this on once the trial runs). `start_ns` (recorder
  // clock) is the origin of the events' t_ns; a negative value turns it off
  // again (agents leaving after STOP are not losses).
  void LogAgentLoss(int64_t start_ns);

  // From now on only `trial_id`'s events are recorded.
  void FollowTrial(const std::string& trial_id);

  // Waits up to `bound` until each of `robot_ids` has its TRIAL_STOP of
  // `trial_id` in (and so, reliable delivery being in order, every earlier
  // event); returns the robots whose TRIAL_STOP is still missing.
  std::vector<std::string> DrainEvents(const std::string& trial_id, const std::vector<std::string>& robot_ids,
                                       std::chrono::milliseconds bound) const;

  const EventLedger& events() const { return ledger_; }

 private:
  struct Readers;
  bool Followed(const wire::RobotEvent& event) const;

  log::LogWriter* writer_;
  RecorderObservers observers_;
  EventLedger ledger_;
  mutable std::mutex trial_mutex_;
  std::string trial_id_;  // guarded by trial_mutex_
  std::atomic<int64_t> loss_start_ns_{-1};
  std::unique_ptr<Readers> readers_;
};

}  // namespace swarm::recorder
