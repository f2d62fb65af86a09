#include "ground_station/cli/record_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include <spdlog/fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "common/clock.h"
#include "common/signals.h"
#include "ground_station/log/log_reader.h"
#include "ground_station/log/log_writer.h"
#include "ground_station/log/sqlite_db.h"
#include "ground_station/orchestrator/trial_runner.h"
#include "ground_station/recorder/recorder.h"
#include "spec/spec_loader.h"
#include "swarm_dds/participant.h"

namespace swarm::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// How long the end of a trial waits for the robots' TRIAL_STOP events.
constexpr auto kDrainBound = std::chrono::milliseconds(5000);

class RecordRun {
 public:
  explicit RecordRun(const RecordArgs& a) : a_(a) {}

  int Run() {
    if (const int rc = Prepare(); rc != orchestrator::kExitOk) return rc;
    log::LogWriter writer({path_});
    writer_ = &writer;
    auto participant = dds::Participant::Create(common::MakeParticipantOptions(a_.dds, "swarm-gs"));
    {
      std::lock_guard<std::mutex> lock(m_);
      if (!trial_.empty()) WriteTrialRow(nullptr, common::RealtimeNowNs());
    }
    spdlog::info("recording domain {} ({}) into {}{}", a_.dds.domain, a_.dds.dds, path_,
                 a_.resume ? " (continued)" : "");
    std::string reason;
    {
      recorder::RecorderOptions options;
      options.trial_id = trial_;
      options.logged_events = std::move(logged_events_);
      recorder::Recorder rec(*participant, &writer, Observers(), std::move(options));
      {
        std::lock_guard<std::mutex> lock(m_);
        rec_ = &rec;
        if (!trial_.empty()) rec.FollowTrial(trial_);  // adopted while the readers were being created
      }
      reason = Watch();
      if (reason == "external") Drain(rec);
      std::lock_guard<std::mutex> lock(m_);
      rec_ = nullptr;
    }
    return Finish(writer, reason);
  }

 private:
  // Paths, the spec, and what a continued log already holds.
  int Prepare() {
    path_ = a_.out.empty() ? "runs/record-" + common::UtcStamp() + "/log.db" : a_.out;
    if (a_.resume) {
      if (a_.out.empty()) return Error("--resume needs the log to continue (-o LOG)");
      if (!fs::exists(path_)) return Error("'" + path_ + "' does not exist: nothing to resume");
      if (const int rc = ReadResumedLog(); rc != orchestrator::kExitOk) return rc;
    } else if (fs::exists(path_)) {
      return Error("'" + path_ + "' already exists (one log per trial; --resume continues it)");
    }
    if (!a_.spec_path.empty()) {
      try {
        spec_ = spec::LoadTrialSpec(a_.spec_path);
      } catch (const spec::SpecError& e) {
        std::cerr << "swarm-gs record: invalid spec: " << e.what() << "\n";
        return orchestrator::kExitBadSpec;
      }
      if (robots_.empty()) {
        for (const spec::RobotSlot& slot : spec_->robots) robots_.push_back(slot.id);
      }
    }
    if (trial_.empty()) trial_ = a_.trial_id;
    return orchestrator::kExitOk;
  }

  int ReadResumedLog() {
    try {
      log::LogReader reader(path_);
      if (const auto t = reader.Trial()) {
        if (!a_.trial_id.empty() && a_.trial_id != t->trial_id) {
          return Error("'" + path_ + "' is the log of trial '" + t->trial_id + "', not of --trial " + a_.trial_id);
        }
        trial_ = t->trial_id;
        trial_written_ = true;
        start_marked_ = t->start_ns.has_value();
      }
      for (const log::AgentRow& agent : reader.Agents()) {
        if (!agent.slot.empty()) robots_.push_back(agent.info.robot_id);
      }
      logged_events_ = reader.EventKeys();
    } catch (const log::LogError& e) {
      return Error(std::string("cannot resume: ") + e.what());
    }
    return orchestrator::kExitOk;
  }

  recorder::RecorderObservers Observers() {
    recorder::RecorderObservers obs;
    obs.on_command = [this](const wire::TrialCommand& c, const dds::SampleInfo& i) { OnCommand(c, i.receive_ns); };
    obs.on_status = [this](const wire::AgentStatus& s, const dds::SampleInfo&) {
      std::lock_guard<std::mutex> lock(m_);
      lost_.erase(s.robot_id);
      // A trial already running (its ground station gone): the agents say which.
      const bool ours = robots_.empty() || std::count(robots_.begin(), robots_.end(), s.robot_id) > 0;
      if (trial_.empty() && s.state == wire::AgentState::kRunning && !s.trial_id.empty() && ours) {
        Adopt(s.trial_id, common::RealtimeNowNs());
      }
    };
    obs.on_agent_lost = [this](const std::string& id) {
      std::lock_guard<std::mutex> lock(m_);
      lost_.insert(id);
    };
    return obs;
  }

  void OnCommand(const wire::TrialCommand& c, int64_t recv_ns) {
    std::lock_guard<std::mutex> lock(m_);
    if (!a_.trial_id.empty() && c.trial_id != a_.trial_id) return;
    if (trial_.empty()) Adopt(c.trial_id, recv_ns);
    if (c.trial_id != trial_) return;
    if (robots_.empty()) robots_ = c.robot_ids;
    WriteTrialRow(&c, recv_ns);
    if (c.action == wire::TrialAction::kStart && !start_marked_) {
      writer_->MarkStart(recv_ns);
      start_marked_ = true;
    }
    if ((c.action == wire::TrialAction::kStop || c.action == wire::TrialAction::kAbort) && !stop_marked_) {
      stop_marked_ = true;
      writer_->MarkStop(recv_ns, "external");
      stop_command_ = true;
    }
  }

  // Holding m_: the trial is known from now on.
  void Adopt(const std::string& trial_id, int64_t recv_ns) {
    trial_ = trial_id;
    spdlog::info("recording trial {}", trial_);
    if (rec_) rec_->FollowTrial(trial_);
    WriteTrialRow(nullptr, recv_ns);
  }

  // Holding m_: the trial row, once: what the spec says (arena, slots) and,
  // when a command is at hand, what the command says.
  void WriteTrialRow(const wire::TrialCommand* c, int64_t recv_ns) {
    if (trial_written_ || (!c && !spec_)) return;
    spec::TrialInfo info = spec_ ? spec::TrialInfoFromSpec(*spec_, trial_) : spec::TrialInfo{};
    info.trial_id = trial_;
    info.dds_vendor = a_.dds.dds;
    info.domain_id = a_.dds.domain;
    if (c) {
      info.params = c->params;
      info.seed = c->seed;
      info.duration_s = c->duration_s;
    }
    writer_->WriteTrial(info, recv_ns);
    if (spec_) {
      for (const spec::RobotSlot& slot : spec_->robots) writer_->WriteSlot(slot.id, slot.mode, slot.mocap_subject);
    } else {
      for (const std::string& id : c->robot_ids) writer_->WriteSlot(id, spec::SlotMode::kAuto, id);
    }
    trial_written_ = true;
  }

  // Until a reason to end: the trial's STOP ('external'), every robot's
  // TRIAL_STOP ('finished'), --duration or a signal ('interrupted').
  std::string Watch() {
    const auto deadline = a_.duration_s > 0 ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                                  std::chrono::duration<double>(a_.duration_s))
                                            : Clock::time_point::max();
    while (!common::WaitForStop(std::chrono::milliseconds(100))) {
      if (Clock::now() >= deadline) return "interrupted";
      if (!a_.until_stop) continue;
      std::lock_guard<std::mutex> lock(m_);
      if (stop_command_) return "external";
      if (!trial_.empty() && !robots_.empty() && AllTrialStopsIn()) return "finished";
    }
    return "interrupted";
  }

  // Holding m_.
  bool AllTrialStopsIn() const {
    const std::vector<std::string> expected = Expected();
    return std::all_of(expected.begin(), expected.end(),
                       [&](const std::string& id) { return rec_->events().HasTrialStop(id, trial_); });
  }

  // Holding m_: the robots whose TRIAL_STOP is still to come (lost ones never send it).
  std::vector<std::string> Expected() const {
    std::vector<std::string> out;
    for (const std::string& id : robots_) {
      if (!lost_.count(id)) out.push_back(id);
    }
    return out;
  }

  // After the trial's STOP: the robots' last reliable events, bounded (and
  // cut short by a signal).
  void Drain(const recorder::Recorder& rec) {
    std::string trial;
    std::vector<std::string> expected;
    {
      std::lock_guard<std::mutex> lock(m_);
      trial = trial_;
      expected = Expected();
    }
    std::vector<std::string> missing = expected;
    const auto deadline = Clock::now() + kDrainBound;
    while (!missing.empty() && Clock::now() < deadline && !common::StopRequested()) {
      missing = rec.DrainEvents(trial, expected, std::chrono::milliseconds(100));
    }
    writer_->MarkMissingTrialStops(missing);
    if (!missing.empty()) {
      spdlog::warn("TRIAL_STOP not in the log after {} s from: {} (their last events may be missing)",
                   std::chrono::duration<double>(kDrainBound).count(), fmt::join(missing, ","));
    }
  }

  int Finish(log::LogWriter& writer, const std::string& reason) {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (trial_written_ && !stop_marked_) writer.MarkStop(common::RealtimeNowNs(), reason);
      if (trial_.empty()) spdlog::warn("no trial seen: the log has no trial row");
      else if (!trial_written_) spdlog::warn("trial {}: no TrialCommand seen and no --spec: the log has no trial row", trial_);
    }
    const log::WriterStats s = writer.stats();
    writer.Close();
    std::cout << "log: " << path_ << " (telemetry " << s.telemetry.written << ", mocap " << s.mocap.written
              << ", events " << s.events.written << ", malformed "
              << s.telemetry.malformed + s.mocap.malformed + s.events.malformed << ")\n";
    return orchestrator::kExitOk;
  }

  static int Error(const std::string& message) {
    std::cerr << "swarm-gs record: " << message << "\n";
    return orchestrator::kExitError;
  }

  const RecordArgs& a_;
  std::string path_;
  std::optional<spec::TrialSpec> spec_;
  std::vector<log::EventKey> logged_events_;  // of a continued log, handed to the recorder
  log::LogWriter* writer_ = nullptr;

  // Shared with the DDS callbacks.
  std::mutex m_;
  recorder::Recorder* rec_ = nullptr;
  std::string trial_;
  std::vector<std::string> robots_;  // the trial's robots: the spec's, the log's slots or the command's
  std::set<std::string> lost_;
  bool trial_written_ = false, start_marked_ = false, stop_marked_ = false, stop_command_ = false;
};

}  // namespace

int Record(const RecordArgs& args) { return RecordRun(args).Run(); }

}  // namespace swarm::cli
