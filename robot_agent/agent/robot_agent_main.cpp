// robot_agent: runs the thesis controller on one robot body over DDS.
//
//   robot_agent --id epuck-11 --body replay|sim|epuck-spi|pipuck [--dds cyclonedds]
//               [--domain N] [--config robot.yaml] [--replay FILE]
//               [--body-opt key=value ...] [--telemetry-hz 20] [--log-level info]
//   robot_agent --check-hardware --body epuck-spi|pipuck [--config robot.yaml] [--body-opt ...]
//
// (Camera calibration is the separate epuck_calibrate_camera tool: it reads
// image files, and image codecs stay off the robot.) Subscribes to swarm/trial (and, for a body that is not
// simulated, sim/virtual_ir for this robot's mixed-trial IR); publishes
// swarm/status, swarm/telemetry and swarm/events. SIGINT / SIGTERM stop the motors and exit cleanly (0); a
// body or loop failure leaves the agent in FAULT until signalled (exit 1).
// See robot_agent/README.md.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>
#include <string>
#include <vector>

#include "robot_agent/agent/agent_config.h"
#include "robot_agent/agent/calibration_file.h"
#include "robot_agent/agent/agent_core.h"
#include "robot_agent/agent/agent_loop.h"
#include "robot_agent/agent/dds_agent_io.h"
#include "robot_agent/agent/loop_priority.h"
#include "robot_agent/agent/queued_sink.h"
#include "robot_agent/agent/virtual_ir_mixer.h"
#include "swarm_dds/dds_cli.h"
#include "common/logging.h"
#include "common/signals.h"
#include "robot_agent/body/body_registry.h"
#include "robot_agent/body/check_hardware.h"
#include "common/host.h"
#include "swarm_dds/participant.h"

namespace {

using namespace swarm;

// The command line.
struct Args {
  std::string robot_id, body_name, config_file, replay_file, mocap_subject, calibration_file;
  common::DdsCliOptions dds;
  double telemetry_hz = 0.0;
  int loop_priority = -1;
  std::vector<std::string> body_opts;
  bool check_hardware = false;
};

void AddOptions(CLI::App& app, Args& a) {
  // --id and --body are required to run the agent; --check-hardware needs
  // only --body, so they are checked after parsing (same error and exit code
  // as ->required()).
  app.add_option("--id", a.robot_id, "robot id, e.g. epuck-11 (required to run)");
  app.add_option("--body", a.body_name, "body (required to run): " + [] {
    std::string names;
    for (const std::string& n : body::BuiltinBodies().Names()) names += (names.empty() ? "" : "|") + n;
    return names;
  }());
  common::AddDdsCliOptions(app, a.dds);
  app.add_option("--config", a.config_file, "robot.yaml: `agent:` section and the body's sections");
  app.add_option("--replay", a.replay_file, "replay body: the sensor script (same as --body-opt script=FILE)");
  app.add_option("--body-opt", a.body_opts, "body option key=value (repeatable)");
  app.add_option("--telemetry-hz", a.telemetry_hz, "telemetry rate, (0, 100] Hz (default 20, or agent.telemetry_rate_hz)");
  app.add_option("--loop-priority", a.loop_priority,
                 "control loop thread: 0 normal scheduling, 1..99 SCHED_FIFO (default 0, or agent.loop_priority)")
      ->check(CLI::Range(0, agent::kMaxLoopPriority));
  app.add_option("--mocap-subject", a.mocap_subject, "mocap subject carrying this robot's markers");
  app.add_flag("--check-hardware", a.check_hardware,
               "probe the body and its camera, print what works, exit (0: all good, 1: something failed); no DDS");
  app.add_option("--calibration", a.calibration_file,
                 "odometry calibration file (swarm-gs calibrate); a trial's own calibration for this id wins");
}

// What the command line and the config files make of the agent.
struct Setup {
  agent::AgentConfig config;
  agent::AgentCoreOptions core_options;
  body::BodyContext context;
};

// Throws std::invalid_argument naming the file, key or option.
Setup MakeSetup(const Args& a) {
  Setup s;
  if (!a.config_file.empty()) s.config = agent::LoadAgentConfig(a.config_file);
  if (a.telemetry_hz != 0.0) s.config.telemetry_rate_hz = a.telemetry_hz;
  if (!a.mocap_subject.empty()) s.config.mocap_subject = a.mocap_subject;
  if (a.loop_priority >= 0) s.config.loop_priority = a.loop_priority;
  s.core_options.telemetry_rate_hz = s.config.telemetry_rate_hz;
  agent::ValidateAgentCoreOptions(s.core_options);
  if (!a.calibration_file.empty()) {
    for (const wire::RobotCalibration& c : agent::LoadCalibrationFile(a.calibration_file).ToWire()) {
      if (c.robot_id == a.robot_id) s.core_options.local_calibrations.push_back(c);
    }
    if (s.core_options.local_calibrations.empty()) {
      spdlog::warn("--calibration {}: no entry for {}: the nominal odometry is used", a.calibration_file, a.robot_id);
    }
  }
  s.context.robot_id = a.robot_id;
  s.context.config_file = a.config_file;
  for (const std::string& kv : a.body_opts) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--body-opt " + kv + ": expected key=value");
    s.context.options[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  if (!a.replay_file.empty()) s.context.options["script"] = a.replay_file;
  return s;
}

// The agent on `participant` until SIGINT / SIGTERM (0) or a body that
// cannot be made (1, after telling the ground station).
int RunAgent(const Args& a, const Setup& setup, dds::Participant& participant) {
  agent::Mailbox<wire::TrialCommand> commands;
  agent::DdsAgentIo io(participant, commands);
  agent::QueuedSink sink(io);
  agent::AgentIdentity identity;
  identity.robot_id = a.robot_id;
  identity.dds_vendor = a.dds.dds;
  identity.host = HostName();
  identity.mocap_subject = setup.config.mocap_subject;

  std::unique_ptr<body::Body> body;
  std::string body_error;
  try {
    body = body::BuiltinBodies().Make(a.body_name, setup.context);
  } catch (const std::exception& e) {
    body_error = e.what();
  }
  if (body) identity.kind = body->simulated() ? wire::AgentKind::kSim : wire::AgentKind::kReal;
  agent::AgentCore core(identity, setup.core_options, sink);
  if (!body) {
    // Tell the ground station why this robot will not take part, then exit.
    spdlog::error("body {}: {}", a.body_name, body_error);
    core.Fault("body " + a.body_name + ": " + body_error, 0);
    sink.Flush(2000);
    // Linger briefly so a ground station discovering us gets the FAULT
    // (transient-local needs the writer alive when the reader matches).
    if (io.WaitForStatusReader(3000)) std::this_thread::sleep_for(std::chrono::milliseconds(500));
    return 1;
  }
  common::InstallStopSignals();
  core.Announce();
  spdlog::info("robot_agent {} body={} dds={} domain={} telemetry={} Hz", a.robot_id, body->name(), a.dds.dds,
               a.dds.domain, setup.config.telemetry_rate_hz);
  agent::MonotonicClock clock;
  // Mixed trials: a body that is not simulated adds the sim world's
  // virtual IR for this robot to its own readings.
  agent::VirtualIrMixer virtual_ir(a.robot_id);
  std::unique_ptr<agent::DdsVirtualIrInput> virtual_ir_input;
  if (agent::MixesVirtualIr(*body)) {
    virtual_ir_input = std::make_unique<agent::DdsVirtualIrInput>(participant, virtual_ir, clock);
  }
  agent::AgentLoopOptions loop_options;
  loop_options.max_late_ns = static_cast<int64_t>(setup.config.max_late_ms * 1e6);
  agent::AgentLoop loop(*body, core, commands, clock, loop_options, &virtual_ir);
  // Last, so the DDS and camera threads already running keep normal scheduling.
  if (const std::string why = agent::SetLoopThreadPriority(setup.config.loop_priority); !why.empty()) {
    spdlog::warn("control loop under normal scheduling: {}", why);
  } else if (setup.config.loop_priority > 0) {
    spdlog::info("control loop under SCHED_FIFO priority {}", setup.config.loop_priority);
  }
  const int rc = loop.Run([] { return common::StopRequested(); });
  common::SetShutdownStage("sending the last samples (DDS sample queue)");
  spdlog::info("robot_agent {} exiting: {} overruns, {} telemetry dropped, {} DDS write failures, {} virtual IR samples",
               a.robot_id, loop.overruns(), sink.telemetry_dropped(), io.write_failures(),
               virtual_ir_input ? virtual_ir_input->samples_used() : 0);
  if (!sink.Flush(3000)) spdlog::warn("not every sample was written before exit");
  common::SetShutdownStage("leaving the DDS domain (deleting the body, writers, readers and participant)");
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace swarm;
  CLI::App app{"robot_agent: the thesis coverage controller on one robot, over DDS"};
  Args args;
  AddOptions(app, args);
  CLI11_PARSE(app, argc, argv);
  if (args.robot_id.empty() && !args.check_hardware) return app.exit(CLI::RequiredError("--id"));
  if (args.body_name.empty()) return app.exit(CLI::RequiredError("--body"));
  common::SetupLogging("robot_agent", args.dds.log_level);

  Setup setup;
  try {
    setup = MakeSetup(args);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }

  if (args.check_hardware) return body::CheckHardware(args.body_name, setup.context, stdout) ? 0 : 1;

  std::unique_ptr<dds::Participant> participant;
  try {
    participant = dds::Participant::Create(common::MakeParticipantOptions(args.dds, "robot_agent/" + args.robot_id));
  } catch (const std::exception& e) {
    spdlog::error("DDS ({} domain {}): {}", args.dds.dds, args.dds.domain, e.what());
    return 2;
  }
  setup.context.participant = participant.get();
  return RunAgent(args, setup, *participant);
}
