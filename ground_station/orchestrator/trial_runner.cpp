#include "ground_station/orchestrator/trial_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <set>
#include <thread>

#include <spdlog/spdlog.h>

#include "common/clock.h"
#include "common/signals.h"
#include "common/strings.h"
#include "ground_station/keys/keys.h"
#include "ground_station/log/log_reader.h"
#include "ground_station/log/log_writer.h"
#include "ground_station/log/sqlite_db.h"
#include "ground_station/orchestrator/agent_directory.h"
#include "ground_station/orchestrator/live_monitor.h"
#include "ground_station/orchestrator/report_runner.h"
#include "ground_station/orchestrator/silence_watch.h"
#include "ground_station/orchestrator/sim_process.h"
#include "ground_station/orchestrator/stand_in.h"
#include "ground_station/recorder/recorder.h"
#include "idl/wire_names.h"
#include "spec/analysis_options.h"
#include "spec/controller_params_io.h"
#include "swarm_dds/participant.h"

namespace swarm::orchestrator {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(50);

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Waits until `done()` or the timeout or a stop request; true if done.
template <typename F>
bool WaitFor(F done, double timeout_s, const std::function<bool()>& stop) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (done()) return true;
    if ((stop && stop()) || Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kPoll);
  }
}

// Store the report's results in the log (metrics tables).
void StoreResults(log::LogWriter& writer, const analysis::TrialAnalysis& a) {
  const int64_t now = common::RealtimeNowNs();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (a.coverage) {
    for (const analysis::CoveragePoint& p : a.coverage->series()) writer.WriteCoverage("report", p.t_s, p.coverage, now);
  }
  writer.WriteMetric("t95_s", "", a.t95_s.value_or(nan), now);
  writer.WriteMetric("coverage_final", "", a.coverage_final, now);
  writer.WriteMetric("coverage_whole_final", "", a.coverage_whole_final, now);
  writer.WriteMetric("duration_s", "", a.duration_s, now);
  for (const analysis::RobotResult& r : a.robots) {
    const analysis::RobotAlignment& al = r.alignment;
    log::LogWriter::Alignment row;
    row.robot_id = r.agent.robot_id;
    row.source = "report";
    row.scale = al.scale.value_or(nan);
    row.extent_ratio_x = al.extent_ratio_x.value_or(nan);
    row.extent_ratio_y = al.extent_ratio_y.value_or(nan);
    row.ate_rmse_m = al.ate_rmse_m.value_or(nan);
    row.drift_per_m = al.drift_per_m.value_or(nan);
    row.pairs = static_cast<int64_t>(al.pairs);
    writer.WriteAlignment(row, now);
  }
}

}  // namespace

std::vector<std::string> SimAgentsArgs(const std::string& spec_file, const std::vector<std::string>& robot_ids,
                                       const std::string& speed, const std::string& vendor, int domain,
                                       const std::string& dds_config, const std::string& log_level,
                                       const std::string& security_dir) {
  std::vector<std::string> args = {"--spec", spec_file, "--robots", common::JoinWithCommas(robot_ids)};
  if (!speed.empty()) {
    args.push_back("--speed");
    args.push_back(speed);
  }
  for (const std::string& a : {std::string("--dds"), vendor, std::string("--domain"), std::to_string(domain),
                               std::string("--log-level"), log_level}) {
    args.push_back(a);
  }
  if (!dds_config.empty()) {
    args.push_back("--dds-config");
    args.push_back(dds_config);
  }
  if (!security_dir.empty()) {
    args.push_back("--security");
    args.push_back(security_dir);
  }
  return args;
}

namespace {

// One trial run: the phases of RunTrial (trial_runner.h) as methods over
// explicit state, with one teardown path (Teardown). Each phase returns false
// when the run ends there, having set result_ and how to tear down
// (stop_reason_, send_stop_).
class TrialRun {
 public:
  TrialRun(const RunOptions& options, const std::function<bool()>& stop_requested, RunObserver* observer)
      : options_(options), spec_(options.spec), stop_requested_(stop_requested), observer_(observer) {
    for (const spec::RobotSlot& slot : spec_.robots) robot_ids_.push_back(slot.id);
  }

  RunResult Run() {
    if (!OpenLog()) return result_;  // nothing opened: nothing to tear down
    const bool started = Discover() && PlanTheSlots() && StartSim() && PrepareAndStart();
    if (started) Watch();
    Teardown(started);
    return result_;
  }

 private:
  // A sim_agents process: the trial's own, or one started for a hand-over.
  struct SimWorld {
    std::unique_ptr<SimProcess> process;
    std::vector<std::string> robot_ids;  // the robots it simulates
    std::string log_file;
    bool handled = false;  // its death has been dealt with
    bool standin = false;  // started for a hand-over
    Clock::time_point started = Clock::now();
  };

  // --- phases ------------------------------------------------------------------------

  // The identity folder sim_agents runs as in a secured trial (spec
  // dds.security), issued when missing; empty when the trial is unsecured.
  std::string SimIdentity() const {
    if (spec_.dds.security_dir.empty()) return {};
    return keys::EnsureIdentity(spec_.dds.security_dir, kSimIdentity, keys::Role::kSim);
  }

  // Run directory, log (trial row, slots, spec copy), DDS participant, recorder.
  bool OpenLog() {
    result_.trial_id = options_.trial_id.empty() ? spec_.name + "-" + common::UtcStamp() : options_.trial_id;
    result_.run_dir = (fs::path(options_.runs_dir) / result_.trial_id).string();
    result_.log_path = spec_.log_path.empty() ? (fs::path(result_.run_dir) / "log.db").string() : spec_.log_path;
    if (fs::exists(result_.log_path)) {
      return Fail(kExitError,
                  "log '" + result_.log_path + "' already exists: one log per trial (remove it or change log_path)");
    }
    std::error_code ec;
    fs::create_directories(result_.run_dir, ec);
    if (ec) return Fail(kExitError, "cannot create '" + result_.run_dir + "': " + ec.message());
    try {
      writer_ = std::make_unique<log::LogWriter>(log::LogWriterOptions{result_.log_path});
      dds::ParticipantOptions po;
      po.vendor = dds::ParseVendor(spec_.dds.vendor);
      po.domain_id = spec_.dds.domain;
      po.name = "swarm-gs";
      po.config_file = options_.dds_config.empty() ? spec_.dds.config_file : options_.dds_config;
      if (!spec_.dds.security_dir.empty()) {
        po.security_dir =
            keys::EnsureIdentity(spec_.dds.security_dir, kGroundStationIdentity, keys::Role::kGroundStation);
      }
      participant_ = dds::Participant::Create(po);
    } catch (const std::exception& e) {
      writer_.reset();
      return Fail(kExitError, e.what());
    }
    writer_->WriteTrial(spec::TrialInfoFromSpec(spec_, result_.trial_id), common::RealtimeNowNs());
    for (const spec::RobotSlot& slot : spec_.robots) writer_->WriteSlot(slot.id, slot.mode, slot.mocap_subject);
    {
      std::ofstream copy(fs::path(result_.run_dir) / "spec.yaml");
      copy << spec_.text;
    }
    spdlog::info("trial {}: log {}", result_.trial_id, result_.log_path);
    if (observer_) observer_->OnLogOpened(result_.log_path, result_.run_dir);
    StartRecording();
    return true;
  }

  // Waits for agents of the real/auto slots (or briefly, to see one claiming a sim slot).
  bool Discover() {
    const bool wants_agents = std::any_of(spec_.robots.begin(), spec_.robots.end(),
                                          [](const spec::RobotSlot& s) { return s.mode != spec::SlotMode::kSim; });
    if (wants_agents) {
      spdlog::info("waiting up to {} s for agents of the real/auto slots", spec_.discovery_timeout_s);
      const auto t0 = Clock::now();
      if (WaitFor([&] { return AllAgentSlotsClaimed(spec_, directory_.Snapshot()); }, spec_.discovery_timeout_s,
                  stop_requested_)) {
        // Every slot claimed: listen a little longer, so a second agent
        // claiming the same id (started at the same time) is seen too.
        const double left_s = spec_.discovery_timeout_s - Seconds(Clock::now() - t0);
        WaitFor([] { return false; }, std::clamp(left_s, 0.0, 1.0), stop_requested_);
      }
    } else {
      // Still listen briefly: a live agent claiming a sim slot's id must be refused.
      WaitFor([] { return false; }, std::min(1.0, spec_.discovery_timeout_s), stop_requested_);
    }
    if (stop_requested_()) return Interrupted(false);
    return true;
  }

  // Who fills which slot (agent_directory.h); refuses a missing real slot etc.
  bool PlanTheSlots() {
    plan_ = PlanSlots(spec_, directory_.Snapshot());
    for (const std::string& w : plan_.warnings) spdlog::warn("{}", w);
    if (!plan_.errors.empty()) {
      for (size_t i = 0; i + 1 < plan_.errors.size(); ++i) spdlog::error("{}", plan_.errors[i]);
      EndWith("refused", false);
      return Fail(kExitAgents, plan_.errors.back());
    }
    spdlog::info("slots: {} agent(s) [{}], {} simulated [{}]", plan_.agent_ids.size(),
                 common::JoinWithCommas(plan_.agent_ids), plan_.sim_ids.size(), common::JoinWithCommas(plan_.sim_ids));
    return true;
  }

  // sim_agents for the slots left, until their robots are on the wire.
  bool StartSim() {
    if (plan_.sim_ids.empty()) return true;
    // With real robots in the trial the world must run in real time.
    if (!plan_.agent_ids.empty() && spec_.sim.time_factor != 1.0) {
      spdlog::warn("mixed trial (agents {}): the sim runs at speed 1, not the spec's {}",
                   common::JoinWithCommas(plan_.agent_ids),
                   spec_.sim.time_factor > 0 ? spec::JsonNumber(spec_.sim.time_factor) : std::string("max"));
    }
    std::string sim_identity;
    try {
      sim_identity = SimIdentity();
    } catch (const std::exception& e) {
      EndWith("error", false);
      return Fail(kExitSimAgents, std::string("sim agents: ") + e.what());
    }
    SimProcessOptions so;
    so.executable = options_.sim_agents_exe;
    so.args = SimAgentsArgs((fs::path(result_.run_dir) / "spec.yaml").string(), plan_.sim_ids, SimSpeedArg(),
                            spec_.dds.vendor, spec_.dds.domain, options_.dds_config, options_.log_level,
                            sim_identity);
    so.output_file = (fs::path(result_.run_dir) / "sim_agents.log").string();
    spdlog::info("starting {}", CommandLine(so));
    try {
      sims_.push_back(SimWorld{std::make_unique<SimProcess>(so), plan_.sim_ids, so.output_file});
    } catch (const std::exception& e) {
      EndWith("error", false);
      return Fail(kExitSimAgents, std::string("sim agents: ") + e.what());
    }
    SimProcess* sim = sims_.back().process.get();
    const bool up = WaitFor(
        [&] {
          for (const std::string& id : plan_.sim_ids) {
            const auto a = directory_.Find(id);
            if (!a || !a->alive) return false;
          }
          return true;
        },
        options_.sim_start_timeout_s, stop_requested_);
    if (up) return true;
    const bool died = !sim->Running();
    const std::string how = died ? sim->exit_description() : "still running";
    if (stop_requested_()) return Interrupted(false);
    EndWith("error", false);
    return Fail(kExitSimAgents, "sim agents [" + common::JoinWithCommas(plan_.sim_ids) +
                                    "] did not appear on the wire within " +
                                    spec::JsonNumber(options_.sim_start_timeout_s) + " s (sim_agents " + how +
                                    "; see " + so.output_file + ")");
  }

  // Live monitor, PREPARE, READY (FAULT refuses), START.
  bool PrepareAndStart() {
    all_sim_ = plan_.agent_ids.empty() ||
               std::all_of(plan_.agent_ids.begin(), plan_.agent_ids.end(), [&](const std::string& id) {
                 const auto a = directory_.Find(id);
                 return a && a->status.kind == wire::AgentKind::kSim;
               });
    std::map<std::string, std::string> subjects;
    for (const spec::RobotSlot& slot : spec_.robots) {
      subjects[slot.mocap_subject] = slot.id;
      subjects[sim::StandInSubject(slot.mocap_subject)] = slot.id;  // a stand-in's truth covers too
      subject_[slot.id] = slot.mocap_subject;
    }
    try {
      live_ = std::make_unique<LiveMonitor>(spec_.arena.Floor(), spec::AnalysisOptionsFor(spec_).coverage,
                                            subjects, all_sim_);
    } catch (const std::exception& e) {
      EndWith("error", false);
      return Fail(kExitError, std::string("live coverage: ") + e.what());
    }
    monitor_.store(live_.get());

    Command(wire::TrialAction::kPrepare);
    bool fault = false;
    const bool ready = WaitFor(
        [&] {
          for (const std::string& id : robot_ids_) {
            const auto a = directory_.Find(id);
            if (a && a->status.state == wire::AgentState::kFault) fault = true;
            if (!a || a->status.trial_id != result_.trial_id || a->status.state != wire::AgentState::kReady) return false;
          }
          return true;
        },
        options_.ready_timeout_s, stop_requested_);
    if (fault) {
      std::string detail;
      for (const std::string& id : robot_ids_) {
        const auto a = directory_.Find(id);
        if (a && a->status.state == wire::AgentState::kFault) detail += " " + id + ": " + a->status.message + ";";
      }
      EndWith("refused", true);
      return Fail(kExitAgents, "agents in FAULT after PREPARE:" + detail);
    }
    if (!ready && !stop_requested_()) {
      std::string missing;
      for (const std::string& id : robot_ids_) {
        const auto a = directory_.Find(id);
        if (!a || a->status.state != wire::AgentState::kReady) missing += " " + id;
      }
      spdlog::warn("not READY within {} s:{}; starting anyway", options_.ready_timeout_s, missing);
    }
    start_ns_ = common::RealtimeNowNs();
    live_->Start(start_ns_);
    writer_->MarkStart(start_ns_);
    rec_->LogAgentLoss(start_ns_);
    for (const std::string& id : robot_ids_) {
      const auto a = directory_.Find(id);
      writer_->WriteAgentKind(id, a ? wire::EnumName(a->status.kind) : "SIM", subject_[id], 0, start_ns_, "start");
    }
    Command(wire::TrialAction::kStart);
    wall_start_ = Clock::now();
    spdlog::info("trial {} started: {} robots; stop at {}", result_.trial_id, robot_ids_.size(),
                 (spec_.stop.coverage > 0 ? "coverage " + spec::JsonNumber(spec_.stop.coverage) + " or " : std::string()) +
                     (spec_.stop.duration_s > 0 ? spec::JsonNumber(spec_.stop.duration_s) + " s" : std::string("Ctrl-C")));
    if (observer_) observer_->OnTrialStarted(result_.trial_id);
    return true;
  }

  // Every 100 ms until a stop reason: liveliness, the trial clock, live coverage.
  void Watch() {
    // A wall-clock guard in case no robot clock advances (all agents silent).
    const double speed = all_sim_ && spec_.sim.time_factor > 0 ? spec_.sim.time_factor : 1.0;
    const double guard_s = spec_.stop.duration_s > 0 ? spec_.stop.duration_s / speed * 1.5 + 30.0 : 0.0;
    std::string reason;
    auto last_coverage_row = Clock::now();
    auto last_progress = Clock::now();
    while (reason.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const LiveState live = live_->state();
      const double t_s = live.trial_time_s;
      const double c = live.coverage;
      OnLost(DetectLostAgents(live));
      HandleDeadSims();
      reason = StopReason(t_s, c, guard_s);
      if (Clock::now() - last_coverage_row >= std::chrono::seconds(1) || !reason.empty()) {
        writer_->WriteCoverage("live", t_s, c, common::RealtimeNowNs());
        last_coverage_row = Clock::now();
      }
      if (Clock::now() - last_progress >= std::chrono::seconds(10)) {
        spdlog::info("t = {:.0f} s, coverage {:.1f} %", t_s, 100.0 * c);
        last_progress = Clock::now();
      }
    }
    const LiveState live = live_->state();
    spdlog::info("trial {} ending: {} (t = {:.1f} s, live coverage {:.1f} %)", result_.trial_id, reason,
                 live.trial_time_s, 100.0 * live.coverage);
    EndWith(reason, true);
  }

  // The one teardown path: STOP (when the trial got that far), sim agents
  // down, log marked; then, for a trial that started, the report; the log
  // closed last.
  void Teardown(bool started) {
    common::SetShutdownStage("ending the trial (STOP, sim_agents, recorder, DDS)");
    Shutdown();
    if (started) {
      const std::string& reason = result_.stop_reason;
      if (reason == "interrupted") result_.exit_code = kExitInterrupted;
      if (reason == "agent_lost" && abort_lost_) {
        result_.exit_code = kExitAborted;
        result_.message = "a robot was lost and on_robot_lost is abort";
      }
      if (reason == "sim_agents_died") {
        result_.exit_code = kExitSimAgents;
        result_.message = "sim_agents " + sim_exit_ + " during the trial (see " + result_.run_dir + "/sim_agents.log)";
        spdlog::error("{}", result_.message);
      }
      common::SetShutdownStage("writing the report");
      if (options_.report) Report();
    }
    common::SetShutdownStage("closing the log");
    writer_->Close();
    if (!started) return;
    std::cout << "log: " << result_.log_path << std::endl;
    if (observer_) observer_->OnTrialEnded(result_.trial_id, result_.stop_reason);
  }

  // --- steps of the phases --------------------------------------------------------------

  void StartRecording() {
    recorder::RecorderObservers obs;
    obs.on_status = [this](const wire::AgentStatus& s, const dds::SampleInfo& i) { directory_.OnStatus(s, i.receive_ns); };
    obs.on_agent_lost = [this](const std::string& id) {
      directory_.OnLost(id, common::RealtimeNowNs());
      std::lock_guard<std::mutex> lock(lost_mutex_);
      lost_now_.push_back(id);
    };
    obs.on_mocap = [this](const wire::MocapPose& m, const dds::SampleInfo& i) {
      if (LiveMonitor* mon = monitor_.load()) mon->OnTruth(m, i.receive_ns);
    };
    obs.on_telemetry = [this](const wire::Telemetry& t, const dds::SampleInfo& i) {
      if (LiveMonitor* mon = monitor_.load()) mon->OnTelemetry(t, i.receive_ns);
    };
    recorder::RecorderOptions ro;
    ro.trial_id = result_.trial_id;  // not what long-lived agents wrote in earlier trials
    rec_ = std::make_unique<recorder::Recorder>(*participant_, writer_.get(), obs, ro);
    commands_ = std::make_unique<dds::Writer<wire::TrialCommand>>(*participant_);
  }

  void Command(wire::TrialAction action) {
    wire::TrialCommand c;
    c.trial_id = result_.trial_id;
    c.action = action;
    c.seq = ++seq_;
    c.t_ns = common::RealtimeNowNs();
    c.params = spec_.controller;
    c.robot_ids = robot_ids_;
    c.seed = spec_.sim.seed;
    c.duration_s = spec_.stop.duration_s;
    c.calibrations = spec_.calibrations;  // each agent applies its own id's entry
    if (!commands_->Write(c)) spdlog::warn("writing the {} command failed", wire::EnumName(action));
  }

  // Liveliness losses reported by the recorder, and running robots whose
  // telemetry stopped: both are logged as AGENT_LOST. Returns the robots
  // lost since the last call.
  std::vector<std::string> DetectLostAgents(const LiveState& live) {
    std::vector<std::string> lost;
    {
      std::lock_guard<std::mutex> lock(lost_mutex_);
      for (const std::string& id : lost_now_) spdlog::warn("agent '{}' lost (liveliness): logged as AGENT_LOST", id);
      lost.swap(lost_now_);
    }
    // A running robot whose telemetry stops for 2 s (silence_) is lost, even
    // if DDS liveliness does not say so (observed with Fast DDS 2.9 for an
    // agent killed while streaming).
    const int64_t now_ns = common::MonotonicNowNs();
    if (const int64_t paused_ns = silence_.BeginRound(now_ns)) {
      spdlog::warn("the ground station did not watch the robots for {:.1f} s (busy, stopped or the machine stalled): "
                   "the robots' silence is timed from now",
                   static_cast<double>(paused_ns) * 1e-9);
    }
    for (const auto& [id, last_ns] : live.last_telemetry_arrival_ns) {
      // A stand-in on its way: silent until its process has joined.
      if (const auto g = standin_grace_ns_.find(id); g != standin_grace_ns_.end() && now_ns < g->second) continue;
      const auto a = directory_.Find(id);
      const bool running = a && a->alive && a->status.state == wire::AgentState::kRunning;
      if (running && silence_.Silent(last_ns, now_ns) && silent_.insert(id).second) {
        spdlog::warn("agent '{}' lost: no telemetry for {:.1f} s: logged as AGENT_LOST", id,
                     static_cast<double>(silence_.SilenceNs(last_ns, now_ns)) * 1e-9);
        const int64_t recv_ns = common::RealtimeNowNs();
        directory_.OnLost(id, recv_ns);
        writer_->WriteAgentLost(id, recv_ns - start_ns_, recv_ns, "no telemetry for 2 s while running");
        lost.push_back(id);
      } else if (!silence_.Silent(last_ns, now_ns)) {
        silent_.erase(id);
      }
    }
    return lost;
  }

  // What on_robot_lost says for robots just lost: a stand-in (replace), an
  // end to the trial (abort), or nothing (continue). A robot of a sim_agents
  // process is handled with its process (HandleDeadSims).
  void OnLost(const std::vector<std::string>& lost) {
    std::vector<StandInRequest> requests;
    for (const std::string& id : lost) {
      if (SimWorldOf(id) != nullptr) continue;  // simulated: handed over with its process, if that died
      if (!dealt_with_.insert(id).second) continue;  // both detections fired
      if (spec_.on_robot_lost == spec::LostRobotPolicy::kAbort) {
        spdlog::error("robot '{}' lost: on_robot_lost is abort, the trial ends", id);
        abort_lost_ = true;
        continue;
      }
      if (spec_.on_robot_lost == spec::LostRobotPolicy::kContinue) {
        spdlog::warn("robot '{}' lost: on_robot_lost is continue, the trial goes on without it", id);
        continue;
      }
      const auto a = directory_.Find(id);
      requests.push_back({id, subject_[id], SlotSubject(id), true, a ? wire::EnumName(a->status.kind) : "REAL"});
    }
    if (!requests.empty()) StartStandIns(requests, "agent lost", "agent lost");
  }

  // A sim_agents process that died: with on_robot_lost replace a new process
  // takes its robots over; otherwise the trial ends ("sim_agents_died").
  void HandleDeadSims() {
    for (size_t i = 0; i < sims_.size(); ++i) {
      if (sims_[i].handled || sims_[i].process->Running()) continue;
      sims_[i].handled = true;
      const std::vector<std::string> ids = sims_[i].robot_ids;
      const std::string how = sims_[i].process->exit_description();
      // A stand-in process that dies at once would die again: the hand-over itself fails.
      const bool quick_death = sims_[i].standin && Clock::now() - sims_[i].started < std::chrono::seconds(5);
      if (spec_.on_robot_lost != spec::LostRobotPolicy::kReplace || quick_death) {
        if (sim_exit_.empty()) sim_exit_ = how + (quick_death ? " at once, as a stand-in" : "");
        continue;
      }
      spdlog::warn("sim_agents [{}] {}: a new process takes its robots over", common::JoinWithCommas(ids), how);
      std::vector<StandInRequest> requests;
      for (const std::string& id : ids) requests.push_back({id, subject_[id], SlotSubject(id), false, "SIM"});
      StartStandIns(requests, "sim_agents died", "sim_agents " + how);  // may grow sims_
    }
  }

  // `reason` goes to the log (agent_kinds.reason), `why` to the console.
  void StartStandIns(const std::vector<StandInRequest>& requests, const std::string& reason, const std::string& why) {
    writer_->Flush();  // the log holds every sample received so far
    HandoverPlan plan;
    try {
      log::LogReader reader(result_.log_path);
      const double speed = all_sim_ ? spec_.sim.time_factor : 1.0;
      plan = PlanHandover(reader, result_.trial_id, requests, spec_.controller, spec_.sim.seed, handovers_,
                          common::RealtimeNowNs(), speed);
    } catch (const std::exception& e) {
      plan.problems.push_back(std::string("reading the log: ") + e.what());
    }
    for (const std::string& p : plan.problems) spdlog::error("no stand-in: {}", p);
    if (plan.handover.robots.empty()) return;
    const uint32_t n = ++handovers_;
    std::vector<std::string> ids;
    for (const sim::StandIn& r : plan.handover.robots) ids.push_back(r.robot_id);
    const std::string file = (fs::path(result_.run_dir) / ("handover-" + std::to_string(n) + ".yaml")).string();
    SimProcessOptions so;
    so.executable = options_.sim_agents_exe;
    try {
      so.args = SimAgentsArgs((fs::path(result_.run_dir) / "spec.yaml").string(), ids, SimSpeedArg(), spec_.dds.vendor,
                              spec_.dds.domain, options_.dds_config, options_.log_level, SimIdentity());
    } catch (const std::exception& e) {
      spdlog::error("hand-over {}: {}", n, e.what());
      return;
    }
    so.args.push_back("--join");
    so.args.push_back(file);
    // One world publishes the real robots' virtual IR (two would take turns):
    // a running one sees this one's robots through mocap.
    if (std::any_of(sims_.begin(), sims_.end(), [](SimWorld& w) { return w.process->Running(); })) {
      so.args.push_back("--no-virtual-ir");
    }
    so.output_file = (fs::path(result_.run_dir) / ("sim_agents-handover-" + std::to_string(n) + ".log")).string();
    try {
      sim::WriteHandover(plan.handover, file);
      spdlog::warn("hand-over {} ({}): [{}] to a sim stand-in: {}", n, why, common::JoinWithCommas(ids),
                   CommandLine(so));
      sims_.push_back(SimWorld{std::make_unique<SimProcess>(so), ids, so.output_file, false, true, Clock::now()});
    } catch (const std::exception& e) {
      spdlog::error("hand-over {}: {}", n, e.what());
      return;
    }
    const int64_t now = common::RealtimeNowNs();
    for (size_t i = 0; i < plan.handover.robots.size(); ++i) {
      const sim::StandIn& r = plan.handover.robots[i];
      subject_[r.robot_id] = r.mocap_subject;
      writer_->WriteHandover(r.robot_id, now - start_ns_, now, "SIM", r.mocap_subject, reason, plan.details[i]);
      silent_.erase(r.robot_id);
      standin_grace_ns_[r.robot_id] = common::MonotonicNowNs() + 10'000'000'000;
    }
  }

  SimWorld* SimWorldOf(const std::string& id) {
    for (SimWorld& w : sims_) {
      if (!w.handled && std::find(w.robot_ids.begin(), w.robot_ids.end(), id) != w.robot_ids.end()) return &w;
    }
    return nullptr;
  }

  std::string SlotSubject(const std::string& id) const {
    for (const spec::RobotSlot& slot : spec_.robots) {
      if (slot.id == id) return slot.mocap_subject;
    }
    return id;
  }

  // --speed for sim_agents: 1 in a mixed trial (real time), else the spec's.
  std::string SimSpeedArg() const { return plan_.agent_ids.empty() ? std::string() : std::string("1"); }

  // Why the trial ends now, or empty.
  std::string StopReason(double t_s, double coverage, double guard_s) {
    bool all_finished = true, all_lost = true;
    for (const std::string& id : robot_ids_) {
      const auto a = directory_.Find(id);
      if (a && a->alive) all_lost = false;
      if (a && a->status.state == wire::AgentState::kRunning) seen_running_ = true;
      if (!a || a->status.trial_id != result_.trial_id || a->status.state != wire::AgentState::kFinished) {
        all_finished = false;
      }
    }
    if (stop_requested_()) return "interrupted";
    if (spec_.stop.coverage > 0 && coverage >= spec_.stop.coverage) return "coverage";
    if (spec_.stop.duration_s > 0 && t_s >= spec_.stop.duration_s) return "duration";
    if (all_finished && seen_running_) return "finished";
    // Under replace, robots lost all at once come back as stand-ins while a sim world runs.
    const bool coming_back = spec_.on_robot_lost == spec::LostRobotPolicy::kReplace &&
                             std::any_of(sims_.begin(), sims_.end(), [](SimWorld& w) { return w.process->Running(); });
    if ((all_lost && !coming_back) || abort_lost_) return "agent_lost";
    if (!sim_exit_.empty()) return "sim_agents_died";
    if (guard_s > 0 && Seconds(Clock::now() - wall_start_) > guard_s) return "timeout";
    return "";
  }

  // Ends the run in order: STOP (if send_stop_), sim agents down, log marked
  // and flushed (not closed: the report's results still go in).
  void Shutdown() {
    result_.stop_reason = stop_reason_;
    rec_->LogAgentLoss(-1);
    if (send_stop_) {
      Command(wire::TrialAction::kStop);
      WaitFor(
          [&] {
            for (const std::string& id : robot_ids_) {
              const auto a = directory_.Find(id);
              if (a && a->alive && a->status.state == wire::AgentState::kRunning) return false;
            }
            return true;
          },
          options_.finish_timeout_s, nullptr);
    }
    if (start_ns_ != 0) DrainEvents();
    for (SimWorld& w : sims_) {
      spdlog::info("sim_agents [{}]: {}", common::JoinWithCommas(w.robot_ids), w.process->Stop());
    }
    writer_->MarkStop(common::RealtimeNowNs(), stop_reason_);
    rec_.reset();  // recording ends here
    monitor_.store(nullptr);
    writer_->Flush();
  }

  // Waits (bounded) until every robot that is still on the wire has its
  // TRIAL_STOP in the log: the last reliable events may still be under
  // repair when the FINISHED status arrives. Lost robots are not waited for;
  // after a stop request the wait is short (the process must end soon).
  void DrainEvents() {
    std::vector<std::string> expected, lost;
    for (const std::string& id : robot_ids_) {
      const auto a = directory_.Find(id);
      (a && a->alive ? expected : lost).push_back(id);
    }
    const std::chrono::milliseconds bound = stop_requested_() ? kDrainBoundStopping : kDrainBound;
    const std::vector<std::string> missing = rec_->DrainEvents(result_.trial_id, expected, bound);
    writer_->MarkMissingTrialStops(missing);
    if (!missing.empty()) {
      spdlog::warn("TRIAL_STOP not in the log after {} s from: {} (their last events may be missing)",
                   bound.count() / 1000.0, common::JoinWithCommas(missing));
    }
    if (!lost.empty()) spdlog::info("not waited for the TRIAL_STOP of lost robots: {}", common::JoinWithCommas(lost));
  }
  static constexpr std::chrono::milliseconds kDrainBound{5000};
  static constexpr std::chrono::milliseconds kDrainBoundStopping{1000};

  void Report() {
    try {
      ReportOutcome report = ReportFromLog({result_.log_path, result_.run_dir, options_.figures});
      report.info.stop_reason = result_.stop_reason;
      StoreResults(*writer_, report.analysis);
      report::PrintSummaryTable(std::cout, report.analysis, report.info);
      std::cout << "report: " << (fs::path(result_.run_dir) / "report.html").string() << "\n";
    } catch (const std::exception& e) {
      spdlog::error("report failed: {}", e.what());
      if (result_.exit_code == kExitOk) {
        result_.exit_code = kExitError;
        result_.message = std::string("report failed: ") + e.what();
      }
    }
  }

  // How the teardown goes: the stop reason, and whether robots get STOP.
  void EndWith(const std::string& reason, bool send_stop) {
    stop_reason_ = reason;
    send_stop_ = send_stop;
  }

  bool Interrupted(bool send_stop) {
    EndWith("interrupted", send_stop);
    result_.exit_code = kExitInterrupted;
    return false;
  }

  bool Fail(int code, const std::string& message) {
    result_.exit_code = code;
    result_.message = message;
    spdlog::error("{}", message);
    return false;
  }

  // Inputs.
  const RunOptions& options_;
  const spec::TrialSpec& spec_;
  const std::function<bool()>& stop_requested_;
  RunObserver* const observer_;
  std::vector<std::string> robot_ids_;  // the spec's slots, in order

  // Opened by OpenLog, released by Teardown (recorder first, log last).
  std::unique_ptr<log::LogWriter> writer_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<recorder::Recorder> rec_;
  std::unique_ptr<dds::Writer<wire::TrialCommand>> commands_;
  std::vector<SimWorld> sims_;  // the trial's own first, then the stand-ins'
  std::unique_ptr<LiveMonitor> live_;

  // Fed by the recorder's DDS threads.
  AgentDirectory directory_;
  std::atomic<LiveMonitor*> monitor_{nullptr};
  std::mutex lost_mutex_;
  std::vector<std::string> lost_now_;  // guarded by lost_mutex_

  // Trial state, on the RunTrial thread.
  SlotPlan plan_;
  bool all_sim_ = false;            // every robot simulated: the sim clock is the trial clock
  uint32_t seq_ = 0;                // TrialCommand sequence
  int64_t start_ns_ = 0;            // recorder clock at START
  Clock::time_point wall_start_;
  bool seen_running_ = false;
  std::set<std::string> silent_;    // robots declared lost for silence
  std::string sim_exit_;            // how sim_agents ended, if it died during the trial (and was not replaced)
  std::map<std::string, std::string> subject_;  // robot id -> the mocap subject its truth is under now
  std::set<std::string> dealt_with_;  // agents lost and dealt with (a second detection of the loss is ignored)
  std::map<std::string, int64_t> standin_grace_ns_;  // monotonic clock until which a stand-in may still be silent
  SilenceWatch silence_{2'000'000'000, 1'000'000'000};  // 2 s silent is lost; a 1 s gap between rounds is a pause
  uint32_t handovers_ = 0;
  bool abort_lost_ = false;         // a robot was lost and on_robot_lost is abort
  std::string stop_reason_ = "error";
  bool send_stop_ = false;

  RunResult result_;
};

}  // namespace

RunResult RunTrial(const RunOptions& options, const std::function<bool()>& stop_requested, RunObserver* observer) {
  return TrialRun(options, stop_requested, observer).Run();
}

}  // namespace swarm::orchestrator
