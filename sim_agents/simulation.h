// Simulation: the world plus the brains of its robots, one 10 ms tick at a
// time. The one code path of both modes: batch mode (RunBatch, no DDS) and
// DDS mode (sim_agents executable) drive this same class; only the Sink
// (where the wire messages go) and the RemoteBodies (controllers in other
// processes) differ.
//
// Per tick: every simulated robot senses (World::Sense); in-process robots
// step their swarm::controller::Controller, remote bodies exchange frame and
// command through RemoteBodies; the world moves all bodies (World::Step).
// Around that it emits exactly what real agents and the mocap emit:
// Telemetry (at telemetry_rate_hz), every RobotEvent, MocapPose of every
// simulated body (at mocap.rate_hz, with the spec's noise, dropouts and
// occlusions), and VirtualProximity for each real robot.
//
// Times: Telemetry/RobotEvent t_ns is the robot clock since START (tick x
// 10 ms, the tick's end, when its pose holds); MocapPose t_ns is the sim
// clock of the frame (frame x period).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "idl/wire_types.h"
#include "robot_agent/controller/controller.h"
#include "sim_agents/rng.h"
#include "sim_agents/sim_spec.h"
#include "sim_agents/world.h"

namespace swarm::sim {

// Receives the wire messages of the simulation. Default: drop them.
class Sink {
 public:
  virtual ~Sink() = default;
  virtual void OnTelemetry(const wire::Telemetry&) {}
  virtual void OnEvent(const wire::RobotEvent&) {}
  virtual void OnMocap(const wire::MocapPose&) {}
  virtual void OnVirtualIr(const wire::VirtualProximity&) {}
};

// Controllers living elsewhere (robot_agent --body sim over DDS).
class RemoteBodies {
 public:
  virtual ~RemoteBodies() = default;
  // For each robot index in `robots`: deliver `sensors[k]` and return the
  // command that answers it in `commands[k]`. May block (lock-step).
  virtual void Exchange(const std::vector<size_t>& robots, const std::vector<wire::BodySensors>& sensors,
                        std::vector<controller::WheelCommand>& commands) = 0;
};

class Simulation {
 public:
  // `params` / `trial_seed`: the trial's controller parameters and seed (each
  // robot's controller takes RobotSeed(trial_seed, id)). `sink` and `remote`
  // may be null (remote must be set if the spec has kRemote robots).
  // Throws std::invalid_argument for a bad spec or params.
  Simulation(const SimSpec& spec, const wire::ControllerParams& params, uint64_t trial_seed,
             const std::string& trial_id, Sink* sink, RemoteBodies* remote);

  // One 10 ms tick.
  void Tick();
  // Emits EV_TRIAL_STOP for every in-process robot (and a last telemetry).
  void Finish();

  World& world() { return world_; }
  const World& world() const { return world_; }
  uint64_t tick() const { return world_.tick(); }
  // In-process controller of robot i (null for remote and real robots).
  const controller::Controller* controller(size_t i) const { return agents_[i].controller.get(); }
  // The last sensor frame robot i got.
  const controller::SensorFrame& last_frame(size_t i) const { return frames_[i]; }

  // The MocapPose of subject i at the current state (noise-free), as emitted.
  wire::MocapPose TruthPose(size_t i, uint64_t frame) const;

 private:
  struct Agent {
    std::unique_ptr<controller::Controller> controller;
    controller::StepOutput last;
    uint32_t telemetry_seq = 0;
    uint32_t event_seq = 0;
  };
  struct MocapStream {
    Rng rng;
    int64_t occluded_ticks_left = 0;
  };

  void EmitEvent(size_t i, const controller::Event& e, int64_t t_ns);
  void EmitMarker(size_t i, wire::EventKind kind, int64_t t_ns);
  void EmitTelemetry(size_t i, int64_t t_ns);
  void EmitMocap();

  World world_;
  std::string trial_id_;
  Sink* sink_;
  RemoteBodies* remote_;
  uint64_t telemetry_period_ticks_;
  uint64_t mocap_period_ticks_;
  std::vector<Agent> agents_;
  std::vector<MocapStream> mocap_;
  std::vector<controller::SensorFrame> frames_;
  std::vector<controller::WheelCommand> commands_;
  std::vector<size_t> remote_index_;
  std::vector<size_t> real_index_;
  std::vector<wire::BodySensors> remote_sensors_;
  std::vector<controller::WheelCommand> remote_commands_;
  bool started_ = false;
  bool finished_ = false;
};

}  // namespace swarm::sim
