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

using swarm::HostName;

}  // namespace

int main(int argc, char** argv) {
  using namespace swarm;
  CLI::App app{"robot_agent: the thesis coverage controller on one robot, over DDS"};
  std::string robot_id, body_name, config_file, replay_file, mocap_subject;
  common::DdsCliOptions dds_options;
  double telemetry_hz = 0.0;
  int loop_priority = -1;
  std::vector<std::string> body_opts;
  bool check_hardware = false;
  // --id and --body are required to run the agent; --check-hardware needs
  // only --body, so they are checked after parsing (same error and exit code
  // as ->required()).
  app.add_option("--id", robot_id, "robot id, e.g. epuck-11 (required to run)");
  app.add_option("--body", body_name, "body (required to run): " + [] {
    std::string names;
    for (const std::string& n : body::BuiltinBodies().Names()) names += (names.empty() ? "" : "|") + n;
    return names;
  }());
  common::AddDdsCliOptions(app, dds_options);
  app.add_option("--config", config_file, "robot.yaml: `agent:` section and the body's sections");
  app.add_option("--replay", replay_file, "replay body: the sensor script (same as --body-opt script=FILE)");
  app.add_option("--body-opt", body_opts, "body option key=value (repeatable)");
  app.add_option("--telemetry-hz", telemetry_hz, "telemetry rate, (0, 100] Hz (default 20, or agent.telemetry_rate_hz)");
  app.add_option("--loop-priority", loop_priority,
                 "control loop thread: 0 normal scheduling, 1..99 SCHED_FIFO (default 0, or agent.loop_priority)")
      ->check(CLI::Range(0, agent::kMaxLoopPriority));
  app.add_option("--mocap-subject", mocap_subject, "mocap subject carrying this robot's markers");
  app.add_flag("--check-hardware", check_hardware,
               "probe the body and its camera, print what works, exit (0: all good, 1: something failed); no DDS");
  std::string calibration_file;
  app.add_option("--calibration", calibration_file,
                 "odometry calibration file (swarm-gs calibrate); a trial's own calibration for this id wins");
  CLI11_PARSE(app, argc, argv);
  if (robot_id.empty() && !check_hardware) return app.exit(CLI::RequiredError("--id"));
  if (body_name.empty()) return app.exit(CLI::RequiredError("--body"));
  common::SetupLogging("robot_agent", dds_options.log_level);
  const std::string& vendor_name = dds_options.dds;

  agent::AgentConfig config;
  agent::AgentCoreOptions core_options;
  body::BodyContext context;
  try {
    if (!config_file.empty()) config = agent::LoadAgentConfig(config_file);
    if (telemetry_hz != 0.0) config.telemetry_rate_hz = telemetry_hz;
    if (!mocap_subject.empty()) config.mocap_subject = mocap_subject;
    if (loop_priority >= 0) config.loop_priority = loop_priority;
    core_options.telemetry_rate_hz = config.telemetry_rate_hz;
    agent::ValidateAgentCoreOptions(core_options);
    if (!calibration_file.empty()) {
      for (const wire::RobotCalibration& c : agent::LoadCalibrationFile(calibration_file).ToWire()) {
        if (c.robot_id == robot_id) core_options.local_calibrations.push_back(c);
      }
      if (core_options.local_calibrations.empty()) {
        spdlog::warn("--calibration {}: no entry for {}: the nominal odometry is used", calibration_file, robot_id);
      }
    }
    context.robot_id = robot_id;
    context.config_file = config_file;
    for (const std::string& kv : body_opts) {
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--body-opt " + kv + ": expected key=value");
      context.options[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    if (!replay_file.empty()) context.options["script"] = replay_file;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }

  if (check_hardware) return body::CheckHardware(body_name, context, stdout) ? 0 : 1;

  std::unique_ptr<dds::Participant> participant;
  try {
    participant = dds::Participant::Create(common::MakeParticipantOptions(dds_options, "robot_agent/" + robot_id));
  } catch (const std::exception& e) {
    spdlog::error("DDS ({} domain {}): {}", vendor_name, dds_options.domain, e.what());
    return 2;
  }
  context.participant = participant.get();

  int rc = 0;
  {
    agent::Mailbox<wire::TrialCommand> commands;
    agent::DdsAgentIo io(*participant, commands);
    agent::QueuedSink sink(io);
    agent::AgentIdentity identity;
    identity.robot_id = robot_id;
    identity.dds_vendor = vendor_name;
    identity.host = HostName();
    identity.mocap_subject = config.mocap_subject;

    std::unique_ptr<body::Body> body;
    std::string body_error;
    try {
      body = body::BuiltinBodies().Make(body_name, context);
    } catch (const std::exception& e) {
      body_error = e.what();
    }
    if (body) identity.kind = body->simulated() ? wire::AgentKind::kSim : wire::AgentKind::kReal;
    agent::AgentCore core(identity, core_options, sink);
    if (!body) {
      // Tell the ground station why this robot will not take part, then exit.
      spdlog::error("body {}: {}", body_name, body_error);
      core.Fault("body " + body_name + ": " + body_error, 0);
      sink.Flush(2000);
      // Linger briefly so a ground station discovering us gets the FAULT
      // (transient-local needs the writer alive when the reader matches).
      if (io.WaitForStatusReader(3000)) std::this_thread::sleep_for(std::chrono::milliseconds(500));
      return 1;
    }
    common::InstallStopSignals();
    core.Announce();
    spdlog::info("robot_agent {} body={} dds={} domain={} telemetry={} Hz", robot_id, body->name(), vendor_name,
                 dds_options.domain, config.telemetry_rate_hz);
    agent::MonotonicClock clock;
    // Mixed trials: a body that is not simulated adds the sim world's
    // virtual IR for this robot to its own readings.
    agent::VirtualIrMixer virtual_ir(robot_id);
    std::unique_ptr<agent::DdsVirtualIrInput> virtual_ir_input;
    if (agent::MixesVirtualIr(*body)) {
      virtual_ir_input = std::make_unique<agent::DdsVirtualIrInput>(*participant, virtual_ir, clock);
    }
    agent::AgentLoopOptions loop_options;
    loop_options.max_late_ns = static_cast<int64_t>(config.max_late_ms * 1e6);
    agent::AgentLoop loop(*body, core, commands, clock, loop_options, &virtual_ir);
    // Last, so the DDS and camera threads already running keep normal scheduling.
    if (const std::string why = agent::SetLoopThreadPriority(config.loop_priority); !why.empty()) {
      spdlog::warn("control loop under normal scheduling: {}", why);
    } else if (config.loop_priority > 0) {
      spdlog::info("control loop under SCHED_FIFO priority {}", config.loop_priority);
    }
    rc = loop.Run([] { return common::StopRequested(); });
    common::SetShutdownStage("sending the last samples (DDS sample queue)");
    spdlog::info("robot_agent {} exiting: {} overruns, {} telemetry dropped, {} DDS write failures, {} virtual IR samples",
                 robot_id, loop.overruns(), sink.telemetry_dropped(), io.write_failures(),
                 virtual_ir_input ? virtual_ir_input->samples_used() : 0);
    if (!sink.Flush(3000)) spdlog::warn("not every sample was written before exit");
    common::SetShutdownStage("leaving the DDS domain (deleting the body, writers, readers and participant)");
  }
  return rc;
}
