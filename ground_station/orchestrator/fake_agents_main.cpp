// gs_fake_agents: a scripted stand-in for `sim_agents` (and for real robot
// agents) in the orchestration tests. Same command line as sim_agents'
// DDS mode as the ground station calls it (trial_runner.cpp SimAgentsArgs),
// real DDS, but a fake world: each robot follows a lawnmower path over its
// own band of the (rectangular) arena at 0.1 m/s of trial time, so coverage
// grows predictably; its dead reckoning is the truth scaled by --odom-scale
// in its own start frame.
//
// It follows the agent protocol: status IDLE; PREPARE -> READY; START ->
// RUNNING with a TRIAL_START event, telemetry (20 Hz), mocap truth (100 Hz)
// and a boundary event at every row end, all stamped with the sim clock (ns
// since START, running --speed times real time); STOP or the spec's duration
// -> a TRIAL_STOP event and FINISHED. Every status carries this process's
// instance id. SIGINT/SIGTERM exit cleanly.
//
// Test knobs: --kind real|sim, --host NAME, --die-after S (abort() S wall
// seconds after START: the liveliness loss case).
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/instance_id.h"
#include "swarm_dds/dds_cli.h"
#include "common/logging.h"
#include "common/signals.h"
#include "spec/spec_loader.h"
#include "swarm_dds/participant.h"

namespace {

using namespace swarm;

struct Waypoint {
  double x, y;
};

struct Robot {
  std::string id;
  std::string subject;
  std::vector<Waypoint> path;  // truth, mocap frame
  double yaw0 = 0;             // start heading, rad (the odom frame's x axis)
  uint32_t telemetry_seq = 0, event_seq = 0;
  size_t rows_done = 0;  // lawnmower rows whose end was reported
  uint64_t frame = 0;    // the last mocap frame number written
};

// What the command line sets besides the spec and the robots.
struct FakeOptions {
  std::string trial_hint;  // only commands of this trial (empty: any)
  wire::AgentKind kind = wire::AgentKind::kSim;
  std::string host = "fakehost";
  std::string vendor;       // dds_vendor in the status
  double odom_scale = 1.2;  // dead reckoning = truth x this, in the start frame
  double die_after_s = 0;   // > 0: SIGKILL this many wall seconds after START
  double speed = 100.0;     // sim clock / wall clock
};

// Position and segment index after `dist` metres along the path.
Waypoint At(const std::vector<Waypoint>& path, double dist, size_t* segment) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
    if (dist <= len) {
      *segment = i;
      const double f = len > 0 ? dist / len : 0;
      return {path[i].x + f * (path[i + 1].x - path[i].x), path[i].y + f * (path[i + 1].y - path[i].y)};
    }
    dist -= len;
  }
  *segment = path.size();
  return path.back();
}

// The spec's slots named in `robots_csv`, in that order, each with a
// lawnmower path over band i of N: rows 6 cm apart, 4 cm from the walls.
std::vector<Robot> RobotsOf(const spec::TrialSpec& spec, const std::string& robots_csv) {
  std::vector<Robot> robots;
  std::stringstream ss(robots_csv);
  std::string id;
  while (std::getline(ss, id, ',')) {
    for (const spec::RobotSlot& slot : spec.robots) {
      if (slot.id == id) robots.push_back({slot.id, slot.mocap_subject, {}, slot.start_pose_W.yaw_rad});
    }
  }
  const double x0 = spec.arena.x_min_m + 0.04, x1 = spec.arena.x_max_m - 0.04;
  for (size_t i = 0; i < robots.size(); ++i) {
    const double band = (spec.arena.y_max_m - spec.arena.y_min_m) / static_cast<double>(robots.size());
    const double y_lo = spec.arena.y_min_m + band * static_cast<double>(i) + 0.03;
    const double y_hi = y_lo + band - 0.06;
    bool right = true;
    for (double y = y_lo; y <= y_hi + 1e-9; y += 0.06) {
      robots[i].path.push_back({right ? x0 : x1, y});
      robots[i].path.push_back({right ? x1 : x0, y});
      right = !right;
    }
  }
  return robots;
}

// The robots of one process on the wire: the agent protocol, and while
// RUNNING every sample due on the sim clock.
class FakeAgents {
 public:
  FakeAgents(const spec::TrialSpec& spec, std::vector<Robot> robots, const FakeOptions& options,
             dds::Participant& participant)
      : spec_(spec),
        robots_(std::move(robots)),
        options_(options),
        status_(participant),
        telemetry_(participant),
        events_(participant),
        mocap_(participant),
        trial_(participant, Callbacks()),
        mocap_period_ns_(static_cast<int64_t>(1e9 / spec.mocap.rate_hz)),
        telemetry_period_ns_(static_cast<int64_t>(1e9 / spec.sim.telemetry_rate_hz)) {}

  // Until a stop signal; a running trial then ends with TRIAL_STOP and FINISHED.
  void Run() {
    PublishStatus(wire::AgentState::kIdle, 0);
    while (!common::WaitForStop(std::chrono::milliseconds(5))) {
      if (const std::optional<wire::TrialCommand> c = TakeCommand()) OnCommand(*c);
      if (state_ != wire::AgentState::kRunning) continue;
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
      if (options_.die_after_s > 0 && wall_s > options_.die_after_s) ::raise(SIGKILL);  // no clean-up, like a crash
      const int64_t now_ns = static_cast<int64_t>(wall_s * options_.speed * 1e9);
      PublishMocapUntil(now_ns);
      PublishTelemetryUntil(now_ns);
      if (spec_.stop.duration_s > 0 && static_cast<double>(now_ns) * 1e-9 >= spec_.stop.duration_s) {
        PublishTrialEvent(wire::EventKind::kTrialStop, now_ns);
        state_ = wire::AgentState::kFinished;
        PublishStatus(state_, now_ns);
      }
    }
    if (state_ == wire::AgentState::kRunning) {
      PublishTrialEvent(wire::EventKind::kTrialStop, 0);
      PublishStatus(wire::AgentState::kFinished, 0);
    }
  }

 private:
  // The newest command, kept by the reader's thread (older and repeated ones dropped).
  dds::ReaderCallbacks<wire::TrialCommand> Callbacks() {
    dds::ReaderCallbacks<wire::TrialCommand> cb;
    cb.on_sample = [this](const wire::TrialCommand& c, const dds::SampleInfo&) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!options_.trial_hint.empty() && c.trial_id != options_.trial_hint) return;
      if (have_command_ && c.trial_id == current_.trial_id && c.seq <= last_seq_) return;
      current_ = c;
      last_seq_ = c.seq;
      have_command_ = true;
    };
    return cb;
  }

  std::optional<wire::TrialCommand> TakeCommand() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_command_) return std::nullopt;
    have_command_ = false;
    return current_;
  }

  // PREPARE -> READY, START -> RUNNING, STOP / ABORT -> FINISHED, for
  // commands naming one of this process's robots.
  void OnCommand(const wire::TrialCommand& c) {
    bool ours = false;
    for (const Robot& r : robots_) {
      for (const std::string& id : c.robot_ids) ours = ours || id == r.id;
    }
    if (ours && c.action == wire::TrialAction::kPrepare) {
      state_ = wire::AgentState::kReady;
      trial_id_ = c.trial_id;
      PublishStatus(state_, 0);
    } else if (ours && c.action == wire::TrialAction::kStart) {
      state_ = wire::AgentState::kRunning;
      trial_id_ = c.trial_id;
      wall_start_ = std::chrono::steady_clock::now();
      last_mocap_ns_ = last_telemetry_ns_ = -1;
      for (Robot& r : robots_) r.event_seq = 0;
      PublishStatus(state_, 0);
      PublishTrialEvent(wire::EventKind::kTrialStart, 0);
    } else if (ours && (c.action == wire::TrialAction::kStop || c.action == wire::TrialAction::kAbort) &&
               c.trial_id == trial_id_) {
      if (state_ == wire::AgentState::kRunning) PublishTrialEvent(wire::EventKind::kTrialStop, 0);
      state_ = wire::AgentState::kFinished;
      PublishStatus(state_, 0);
    }
  }

  void PublishStatus(wire::AgentState state, int64_t t_ns) {
    for (const Robot& r : robots_) {
      status_.Write({.robot_id = r.id, .kind = options_.kind, .state = state, .trial_id = trial_id_,
                     .dds_vendor = options_.vendor, .mocap_subject = r.subject, .host = options_.host,
                     .instance_id = common::ProcessInstanceId(), .t_ns = t_ns});
    }
  }

  // TRIAL_START / TRIAL_STOP of every robot (the recorder drains to the stops).
  void PublishTrialEvent(wire::EventKind kind, int64_t t_ns) {
    for (Robot& r : robots_) {
      wire::RobotEvent e;
      e.robot_id = r.id;
      e.trial_id = trial_id_;
      e.seq = r.event_seq++;
      e.t_ns = t_ns;
      e.kind = kind;
      events_.Write(e);
    }
  }

  // Every mocap frame due since the last one, up to `now_ns` (sim clock), in order.
  void PublishMocapUntil(int64_t now_ns) {
    for (int64_t t = last_mocap_ns_ < 0 ? 0 : last_mocap_ns_ + mocap_period_ns_; t <= now_ns; t += mocap_period_ns_) {
      for (Robot& r : robots_) {
        size_t segment = 0;
        const Waypoint p = At(r.path, 0.1 * static_cast<double>(t) * 1e-9, &segment);
        wire::MocapPose pose;
        pose.subject = r.subject;
        pose.frame = ++r.frame;
        pose.t_ns = t;
        pose.x_m = p.x;
        pose.y_m = p.y;
        pose.z_m = 0.02;
        mocap_.Write(pose);
      }
      last_mocap_ns_ = t;
    }
  }

  // Every telemetry sample due since the last one, with a boundary event at each row end.
  void PublishTelemetryUntil(int64_t now_ns) {
    for (int64_t t = last_telemetry_ns_ < 0 ? 0 : last_telemetry_ns_ + telemetry_period_ns_; t <= now_ns;
         t += telemetry_period_ns_) {
      for (Robot& r : robots_) {
        size_t segment = 0;
        const Waypoint p = At(r.path, 0.1 * static_cast<double>(t) * 1e-9, &segment);
        // Odom frame: start-relative, rotated by -yaw0, scaled.
        const double dx = p.x - r.path.front().x, dy = p.y - r.path.front().y;
        const double c0 = std::cos(-r.yaw0), s0 = std::sin(-r.yaw0);
        const double scale = options_.odom_scale;
        wire::Telemetry tm;
        tm.robot_id = r.id;
        tm.trial_id = trial_id_;
        tm.seq = r.telemetry_seq++;
        tm.t_ns = t;
        tm.pose = {scale * (c0 * dx - s0 * dy), scale * (s0 * dx + c0 * dy), 0.0};
        tm.fsm_state = segment < r.path.size() ? wire::FsmState::kMoving : wire::FsmState::kChooseAngle;
        tm.tick = static_cast<uint64_t>(t / 10'000'000);
        telemetry_.Write(tm);
        PublishRowEnds(r, (segment + 1) / 2, tm);
      }
      last_telemetry_ns_ = t;
    }
  }

  // A boundary OBSTACLE_CONFIRMED for each row finished (`rows` so far) not yet reported.
  void PublishRowEnds(Robot& r, size_t rows, const wire::Telemetry& tm) {
    while (r.rows_done < rows && r.rows_done < r.path.size() / 2) {
      wire::RobotEvent e;
      e.robot_id = r.id;
      e.trial_id = trial_id_;
      e.seq = r.event_seq++;
      e.t_ns = tm.t_ns;
      e.kind = wire::EventKind::kObstacleConfirmed;
      e.pose = tm.pose;
      e.obstacle_kind = wire::ObstacleKind::kBoundary;
      e.sensor = 0;
      events_.Write(e);
      ++r.rows_done;
    }
  }

  const spec::TrialSpec& spec_;
  std::vector<Robot> robots_;
  const FakeOptions options_;
  dds::Writer<wire::AgentStatus> status_;
  dds::Writer<wire::Telemetry> telemetry_;
  dds::Writer<wire::RobotEvent> events_;
  dds::Writer<wire::MocapPose> mocap_;

  // Written by the reader's thread (Callbacks), taken by TakeCommand.
  std::mutex mutex_;
  wire::TrialCommand current_;
  bool have_command_ = false;
  uint32_t last_seq_ = 0;
  dds::Reader<wire::TrialCommand> trial_;  // after what its callback uses: destroyed first

  // The agents' state, on the Run thread.
  wire::AgentState state_ = wire::AgentState::kIdle;
  std::string trial_id_;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  int64_t last_mocap_ns_ = -1;      // sim clock of the last sample written
  int64_t last_telemetry_ns_ = -1;
  const int64_t mocap_period_ns_;
  const int64_t telemetry_period_ns_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gs_fake_agents: scripted agents for the ground station tests"};
  common::DdsCliOptions dds;
  FakeOptions options;
  std::string spec_path, robots_csv, kind = "sim";
  app.add_option("--spec", spec_path)->required();
  app.add_option("--robots", robots_csv)->required();
  app.add_option("--trial", options.trial_hint);
  std::string speed_arg;
  app.add_option("--speed", speed_arg, "factor or 'max' (default: the spec's)");
  app.add_option("--kind", kind)->check(CLI::IsMember({"sim", "real"}));
  app.add_option("--host", options.host);
  app.add_option("--odom-scale", options.odom_scale);
  app.add_option("--die-after", options.die_after_s);
  common::AddDdsCliOptions(app, dds);
  CLI11_PARSE(app, argc, argv);
  common::SetupLogging("gs_fake_agents", dds.log_level);
  common::InstallStopSignals();

  const spec::TrialSpec spec = spec::LoadTrialSpec(spec_path);
  options.speed = spec.sim.time_factor > 0 ? spec.sim.time_factor : 100.0;
  if (!speed_arg.empty()) options.speed = speed_arg == "max" ? 100.0 : std::stod(speed_arg);
  options.kind = kind == "sim" ? wire::AgentKind::kSim : wire::AgentKind::kReal;
  options.vendor = dds.dds;
  auto participant = dds::Participant::Create(common::MakeParticipantOptions(dds, "gs_fake_agents"));
  FakeAgents(spec, RobotsOf(spec, robots_csv), options, *participant).Run();
  return 0;
}
