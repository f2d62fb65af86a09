// The robot agent's logic, without DDS, clocks or threads: trial command
// handling, the controller's lifetime, telemetry and event building, agent
// status. The loop (agent_loop.h) feeds it commands and sensor frames; its
// samples go to an AgentSink.
//
// Trial rules:
//   - a command whose robot_ids do not list this robot is ignored, and so is
//     one whose seq is not above the last seen for its trial (re-delivery);
//   - PREPARE -> READY; START -> new Controller(params, RobotSeed(seed, id)),
//     odometry origin where the robot stands, RUNNING; STOP / ABORT of the
//     current trial -> motors stopped, FINISHED; a START for another trial
//     while running ends the current one first ("preempted");
//   - invalid trial parameters: FAULT with the message naming the field (a
//     later valid START clears it); a body or loop failure (Fault()) latches
//     FAULT: no trial starts again in this process;
//   - duration_s > 0 ends the trial by itself when t >= duration_s.
// Telemetry: every `telemetry_period_ticks` ticks (and the first tick).
// Events: every controller event plus trial_start / trial_stop / fault, with
// seq counting from 0 per trial. Times: ns since START on the agent's clock.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "idl/wire_types.h"
#include "common/instance_id.h"
#include "robot_agent/agent/agent_sink.h"
#include "robot_agent/controller/controller.h"

namespace swarm::agent {

struct AgentIdentity {
  std::string robot_id;       // e.g. "epuck-11"
  wire::AgentKind kind = wire::AgentKind::kReal;
  std::string dds_vendor;     // "fastdds" / "cyclonedds"
  std::string host;
  std::string mocap_subject;  // may be empty
  uint64_t instance_id = common::ProcessInstanceId();  // AgentStatus.instance_id
};

struct AgentCoreOptions {
  double telemetry_rate_hz = 20.0;  // (0, 100]: at most one per 10 ms tick
  // This robot's own odometry calibrations (robot_agent --calibration FILE),
  // per mode. At START the trial's own entry for this id and mode
  // (TrialCommand.calibrations) wins; else the one here; else none.
  std::vector<wire::RobotCalibration> local_calibrations;
};

// The calibration a START applies for `robot_id` and the trial's odometry
// mode, and where it came from ("trial", "file"; nullopt: nominal model).
struct ChosenCalibration {
  wire::OdometryCalibration calibration;
  const char* source = nullptr;
};
std::optional<ChosenCalibration> ChooseCalibration(const wire::TrialCommand& start, const std::string& robot_id,
                                                   const std::vector<wire::RobotCalibration>& local);

// Throws std::invalid_argument naming the field.
void ValidateAgentCoreOptions(const AgentCoreOptions& options);

// A stand-in taking a robot over mid-trial (sim_agents --join): at the START
// of `trial_id` the new controller takes over `snapshot` with a random
// stream seeded by `seed`, the clock starts at `t0_ns` (the robot's clock at
// the hand-over) and the event and telemetry sequences go on from where the
// replaced robot's stopped, so the recorder keeps every sample of both.
struct Takeover {
  std::string trial_id;
  controller::ControllerSnapshot snapshot;  // an empty rng_state gets the stream of `seed`
  uint64_t seed = 0;
  int64_t t0_ns = 0;
  uint32_t next_event_seq = 0;
  uint32_t next_telemetry_seq = 0;
};

// "[[x_m,y_m,\"ROBOT\",escaped,countdown_ticks],...]": the memory as a
// TRIAL_START event of a hand-over lists it (doubles to 17 digits).
std::string MemoryJson(const std::vector<controller::MemoryPoint>& memory);

class AgentCore {
 public:
  // What the loop must do to the body after a command.
  enum class BodyAction { kNone, kStartTrial, kStopMotors };

  AgentCore(AgentIdentity identity, AgentCoreOptions options, AgentSink& sink);

  // Publishes the first status (IDLE).
  void Announce();
  BodyAction HandleCommand(const wire::TrialCommand& command);
  // One control tick while running(): `t_ns` since START. Returns the wheel
  // command for the body; a zero command once the trial has ended (duration).
  // Controller exceptions (encoder odometry without step counters) propagate.
  controller::WheelCommand Tick(const controller::SensorFrame& frame, int64_t t_ns, uint32_t overruns);
  // The body or the loop failed; the caller has stopped the motors.
  void Fault(const std::string& message, int64_t t_ns);
  // The process is shutting down (signal): ends a running trial ("signal").
  void Shutdown(int64_t t_ns);
  // Takes the robot over at that trial's START instead of starting afresh.
  // Its TRIAL_START event says so: "seed=S handover pose_odom=[x,y,yaw]
  // memory=MemoryJson(...)", as the restored controller has them.
  void SetTakeover(Takeover takeover) { takeover_ = std::move(takeover); }

  bool running() const { return state_ == wire::AgentState::kRunning; }
  bool fault_latched() const { return fault_latched_; }
  wire::AgentState state() const { return state_; }
  const std::string& trial_id() const { return trial_id_; }
  const controller::Controller* controller() const { return controller_.get(); }
  uint32_t next_event_seq() const { return event_seq_; }
  int64_t telemetry_period_ticks() const { return telemetry_period_ticks_; }

 private:
  void SetState(wire::AgentState state, const std::string& message);
  void EndTrial(const std::string& why);
  // HandleCommand's three kinds of command, for this robot and not seen before.
  BodyAction Prepare(const wire::TrialCommand& c);
  BodyAction Start(const wire::TrialCommand& c, bool current);
  BodyAction StopOrAbort(const wire::TrialCommand& c, bool current);
  // Restores takeover_ into the new controller; the TRIAL_START detail's tail.
  std::string TakeOver();
  wire::RobotEvent NewEvent(wire::EventKind kind);  // header fields, next seq
  void PublishEvent(wire::EventKind kind, const std::string& detail);
  void PublishControllerEvent(const controller::Event& event);
  void PublishTelemetry(const controller::SensorFrame& frame, const controller::StepOutput& out);

  AgentIdentity identity_;
  AgentCoreOptions options_;
  AgentSink& sink_;
  int64_t telemetry_period_ticks_;
  int64_t ticks_to_telemetry_ = 0;  // ticks left until the next periodic telemetry
  wire::AgentState state_ = wire::AgentState::kIdle;
  bool fault_latched_ = false;
  std::string trial_id_;
  double duration_s_ = 0.0;
  std::map<std::string, uint32_t> last_seq_;  // per trial id
  std::unique_ptr<controller::Controller> controller_;
  uint32_t event_seq_ = 0;
  uint32_t telemetry_seq_ = 0;
  int64_t t_ns_ = 0;
  uint32_t overruns_ = 0;
  uint32_t overruns_reported_ = 0;
  uint64_t last_status_tick_ = 0;
  std::optional<Takeover> takeover_;
};

}  // namespace swarm::agent
