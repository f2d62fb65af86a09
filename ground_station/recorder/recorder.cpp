#include "ground_station/recorder/recorder.h"

#include <chrono>

#include "common/clock.h"

namespace swarm::recorder {

namespace {

log::RecvTimes Times(const dds::SampleInfo& info) {
  return {info.receive_ns != 0 ? info.receive_ns : common::RealtimeNowNs(), info.source_timestamp_ns};
}

}  // namespace

struct Recorder::Readers {
  std::unique_ptr<dds::Reader<wire::TrialCommand>> trial;
  std::unique_ptr<dds::Reader<wire::AgentStatus>> status;
  std::unique_ptr<dds::Reader<wire::Telemetry>> telemetry;
  std::unique_ptr<dds::Reader<wire::RobotEvent>> events;
  std::unique_ptr<dds::Reader<wire::MocapPose>> mocap;
};

Recorder::Recorder(dds::Participant& participant, log::LogWriter* writer, RecorderObservers observers,
                   RecorderOptions options)
    : writer_(writer), observers_(std::move(observers)), trial_id_(options.trial_id),
      readers_(std::make_unique<Readers>()) {
  ledger_.Seed(options.logged_events);
  // Each callback: log first (the log is the record), then observe.
  // The sample streams are read with KEEP_ALL history: a keep-last reader
  // would overwrite samples of one robot that arrive together (a batching
  // writer packs several per datagram) before the callback takes them.
  dds::ReaderOptions record_all;
  record_all.keep_all = true;
  readers_->telemetry = std::make_unique<dds::Reader<wire::Telemetry>>(
      participant, dds::ReaderCallbacks<wire::Telemetry>{[this](const wire::Telemetry& s, const dds::SampleInfo& i) {
        if (writer_) writer_->Append(s, Times(i));
        if (observers_.on_telemetry) observers_.on_telemetry(s, i);
      }},
      record_all);
  readers_->mocap = std::make_unique<dds::Reader<wire::MocapPose>>(
      participant, dds::ReaderCallbacks<wire::MocapPose>{[this](const wire::MocapPose& s, const dds::SampleInfo& i) {
        if (writer_) writer_->Append(s, Times(i));
        if (observers_.on_mocap) observers_.on_mocap(s, i);
      }},
      record_all);
  readers_->events = std::make_unique<dds::Reader<wire::RobotEvent>>(
      participant, dds::ReaderCallbacks<wire::RobotEvent>{[this](const wire::RobotEvent& s, const dds::SampleInfo& i) {
        if (!Followed(s) || !ledger_.Admit(s)) return;
        if (writer_) writer_->Append(s, Times(i));
        if (observers_.on_event) observers_.on_event(s, i);
      }},
      record_all);
  readers_->trial = std::make_unique<dds::Reader<wire::TrialCommand>>(
      participant,
      dds::ReaderCallbacks<wire::TrialCommand>{[this](const wire::TrialCommand& s, const dds::SampleInfo& i) {
        if (writer_) writer_->Append(s, Times(i));
        if (observers_.on_command) observers_.on_command(s, i);
      }});
  dds::ReaderCallbacks<wire::AgentStatus> status;
  status.on_sample = [this](const wire::AgentStatus& s, const dds::SampleInfo& i) {
    if (writer_) writer_->Append(s, Times(i));
    if (observers_.on_status) observers_.on_status(s, i);
  };
  status.on_instance_lost = [this](const std::string& robot_id) {
    const int64_t start = loss_start_ns_.load();
    if (writer_ && start >= 0) {  // logging on (trial running)
      const int64_t now = common::RealtimeNowNs();
      writer_->WriteAgentLost(robot_id, now - start, now, "liveliness lost (no status writer alive)");
    }
    if (observers_.on_agent_lost) observers_.on_agent_lost(robot_id);
  };
  readers_->status = std::make_unique<dds::Reader<wire::AgentStatus>>(participant, std::move(status));
}

Recorder::~Recorder() {
  // Readers first: no callback may run into a half-destroyed Recorder.
  readers_.reset();
}

void Recorder::LogAgentLoss(int64_t start_ns) { loss_start_ns_.store(start_ns); }

void Recorder::FollowTrial(const std::string& trial_id) {
  std::lock_guard<std::mutex> lock(trial_mutex_);
  trial_id_ = trial_id;
}

bool Recorder::Followed(const wire::RobotEvent& event) const {
  std::lock_guard<std::mutex> lock(trial_mutex_);
  return trial_id_.empty() || event.trial_id == trial_id_;
}

std::vector<std::string> Recorder::DrainEvents(const std::string& trial_id, const std::vector<std::string>& robot_ids,
                                               std::chrono::milliseconds bound) const {
  return ledger_.WaitForTrialStops(trial_id, robot_ids, bound);
}

}  // namespace swarm::recorder
