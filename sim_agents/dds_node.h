// SimNode: the DDS face of a Simulation (sim_agents executable, DDS mode).
//
// Publishes, for every in-process sim robot, exactly what a robot_agent
// publishes (AgentStatus kind SIM with liveliness, Telemetry, RobotEvent:
// they come from the same swarm::agent::AgentCore), the truth of every
// simulated body as MocapPose, and VirtualProximity for each real robot.
// Subscribes to swarm/trial (every sim robot obeys START / STOP like an
// agent), to mocap/pose (real robots' poses: moving obstacles in the world)
// and to sim/body_command (remote bodies' answers; their frames go out on
// sim/body_sensors).
//
// Clock: 10 ms ticks, paced at `time_factor` x real time (<= 0: as fast as
// possible). The trial's sim time is tick x 10 ms whatever the time factor.
//
// Remote bodies (RemoteMode): in lock step the world waits each tick for
// every remote body's command for that tick (one round trip per 10 ms tick:
// the same host or a fast LAN). In real time the world runs at time factor 1 and
// moves each remote body by the newest command it has (the world does not
// wait; a command is used until a newer one arrives, its camera request
// once); a body silent for `remote_hold_ms` stands still. Both ends read
// best-effort then. For bodies tens of ms away or behind lossy links.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "robot_agent/agent/mailbox.h"
#include "sim_agents/simulation.h"
#include "swarm_dds/participant.h"

namespace swarm::sim {

enum class RemoteMode { kLockStep, kRealtime };

// "lockstep" | "realtime" (the spec's sim.remote_bodies, --remote-mode);
// throws std::invalid_argument naming `what` and the valid values.
RemoteMode ParseRemoteMode(std::string_view text, std::string_view what);

struct SimNodeOptions {
  double time_factor = 1.0;                // trial time per real time; <= 0: as fast as possible
  RemoteMode remote_mode = RemoteMode::kLockStep;
  int64_t remote_first_timeout_ms = 5000;  // lock step: wait for a remote body's first command of a trial
  int64_t remote_timeout_ms = 1000;        // lock step: then per tick; a late body gets a zero command
  int64_t remote_hold_ms = 500;            // real time: a command older than this stops the body
  std::string host;                        // AgentStatus.host
  // Robots this process takes over in a running trial (sim_agents --join);
  // empty robots: none.
  Handover handover;
};

// Throws std::invalid_argument for RemoteMode::kRealtime at a time factor other
// than 1 (the bodies' agents keep their own 100 Hz clocks).
void Validate(const SimNodeOptions& options);

// A participant created with ParticipantOptions::write_batching (as the
// sim_agents executable does) sends each tick's samples in a few datagrams:
// the node flushes its writers once per tick and before waiting for remote
// bodies.
class SimNode final : public Sink, public RemoteBodies {
 public:
  // Throws std::invalid_argument for a bad spec (naming the field), or for
  // RemoteMode::kRealtime at a time factor other than 1.
  SimNode(dds::Participant& participant, const SimSpec& spec, const SimNodeOptions& options);
  ~SimNode() override;

  // Serves trials until `stop()` returns true (polled every tick, or every
  // 10 ms while idle). Ends a running trial on the way out.
  void Run(const std::function<bool()>& stop);

  uint64_t trials_started() const { return trials_started_.load(); }
  uint64_t ticks_run() const { return ticks_run_.load(); }
  uint64_t remote_timeouts() const { return remote_timeouts_.load(); }
  uint64_t write_failures() const { return write_failures_.load(); }

  // Sink
  void OnStatus(const wire::AgentStatus& s) override;
  void OnTelemetry(const wire::Telemetry& t) override;
  void OnEvent(const wire::RobotEvent& e) override;
  void OnMocap(const wire::MocapPose& m) override;
  void OnVirtualIr(const wire::VirtualProximity& v) override;
  // RemoteBodies
  void Exchange(const std::vector<size_t>& robots, const std::vector<wire::BodySensors>& sensors,
                std::vector<controller::WheelCommand>& commands) override;

 private:
  void OnMocapSample(const wire::MocapPose& m);
  // The hand-over's START: takes the robots over with the clock advanced to now.
  void JoinNow();
  void OnBodyCommand(const wire::BodyCommand& c);
  void ExchangeRealtime(const std::vector<size_t>& robots, const std::vector<wire::BodySensors>& sensors,
                        std::vector<controller::WheelCommand>& commands);
  void ApplyRealPoses();
  // Sends what the writers queued (a participant with write batching packs a
  // tick's samples, e.g. every robot's mocap pose, into few datagrams; a
  // no-op otherwise).
  void FlushWriters();
  template <typename W, typename T>
  void Write(W& writer, const T& sample) {
    if (!writer.Write(sample)) ++write_failures_;
  }

  SimNodeOptions options_;
  Simulation sim_;
  std::map<std::string, size_t> real_by_subject_;  // real robots' mocap subjects
  std::map<std::string, size_t> remote_by_id_;

  dds::Writer<wire::AgentStatus> status_;
  dds::Writer<wire::Telemetry> telemetry_;
  dds::Writer<wire::RobotEvent> events_;
  dds::Writer<wire::MocapPose> mocap_;
  dds::Writer<wire::VirtualProximity> virtual_ir_;
  dds::Writer<wire::BodySensors> body_sensors_;

  agent::Mailbox<wire::TrialCommand> trial_commands_;
  std::mutex mutex_;  // guards the two blocks below
  std::condition_variable commands_cv_;
  std::map<size_t, wire::Pose2D> real_poses_;  // newest valid mocap pose per real robot
  uint64_t expected_tick_ = 0;
  bool first_exchange_ = true;
  std::map<size_t, controller::WheelCommand> answers_;  // remote robot -> command for expected_tick_
  // Remote bodies that missed their last exchange (their agent is gone or
  // stalled): not waited for until they answer again, so one dead agent does
  // not slow the world to one tick per timeout.
  std::set<size_t> silent_remotes_;
  struct NewestCommand {
    uint64_t tick = 0;          // the frame it answers
    int64_t received_ns = 0;    // monotonic
    bool used = false;          // its camera request was passed on
    controller::WheelCommand command;
  };
  std::map<size_t, NewestCommand> newest_;  // real time: remote robot -> newest command

  bool joined_ = false;  // options_.handover applied
  std::atomic<bool> stop_pending_{false};  // a STOP / ABORT arrived: stop waiting for remote bodies
  std::atomic<uint64_t> trials_started_{0};
  std::atomic<uint64_t> ticks_run_{0};
  std::atomic<uint64_t> remote_timeouts_{0};
  std::atomic<uint64_t> write_failures_{0};

  // Readers last: they are destroyed first, so no callback sees a dead member.
  std::unique_ptr<dds::Reader<wire::TrialCommand>> trial_reader_;
  std::unique_ptr<dds::Reader<wire::MocapPose>> mocap_reader_;
  std::unique_ptr<dds::Reader<wire::BodyCommand>> body_command_reader_;
};

}  // namespace swarm::sim
