// The recorder: subscribes to every swarm topic on one DDS participant and
// hands each sample, with its DDS source time and the receive time, to a
// LogWriter. Observers (the orchestrator, the live monitor) get the same
// samples on the DDS callback thread: they must be quick.
//
// Topics recorded: swarm/trial, swarm/status, swarm/telemetry, swarm/events,
// mocap/pose. (sim/* topics are simulator internals and are not recorded.)
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "ground_station/log/log_writer.h"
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

class Recorder {
 public:
  // `writer` may be null (observe only, e.g. `swarm-gs agents`). Both
  // `participant` and `writer` must outlive the Recorder.
  Recorder(dds::Participant& participant, log::LogWriter* writer, RecorderObservers observers = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Whether liveliness losses are written to the log as AGENT_LOST (the
  // orchestrator turns this on once the trial runs). `start_ns` (recorder
  // clock) is the origin of the events' t_ns; a negative value turns it off
  // again (agents leaving after STOP are not losses).
  void LogAgentLoss(int64_t start_ns);

 private:
  struct Readers;
  log::LogWriter* writer_;
  RecorderObservers observers_;
  std::atomic<int64_t> loss_start_ns_{-1};
  std::unique_ptr<Readers> readers_;
};

// CLOCK_REALTIME now, ns since the epoch (the recorder clock).
int64_t RecorderNowNs();

}  // namespace swarm::recorder
