// sim_agents: simulated e-puck robots for a trial, over DDS.
//
//   sim_agents --spec TRIAL.yaml [--robots id1,id2] [--remote id3]
//              [--time-factor 20|max|1] [--dds fastdds|cyclonedds] [--domain N]
//              [--dds-config FILE] [--log-level LEVEL] [--host NAME]
//              [--join HANDOVER.yaml] [--no-virtual-ir]
//
// The spec is the ground station's trial spec (same file, same loader). The
// robots named by --robots (default: the spec's `sim` slots) are simulated
// with their controller in this process; --remote ones are simulated bodies
// whose controller is a `robot_agent --body sim`; every other slot is a real
// robot, seen through mocap/pose as a moving obstacle and sent
// sim/virtual_ir. With --join the robots of a hand-over file are simulated
// instead, taking over in the running trial where the robots they replace
// were (sim_agents/handover.h). The process serves trials (swarm/trial START / STOP) until
// SIGINT / SIGTERM. Exit codes: 0 clean stop, 2 bad arguments or spec,
// 1 runtime failure (DDS).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "swarm_dds/dds_cli.h"
#include "common/logging.h"
#include "common/signals.h"
#include "spec/sim_spec_builder.h"
#include "spec/spec_loader.h"
#include "sim_agents/dds_node.h"
#include "sim_agents/handover.h"
#include "common/host.h"
#include "common/strings.h"
#include "swarm_dds/participant.h"

namespace {

std::vector<std::string> SplitIds(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    const std::string id = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!id.empty()) out.push_back(id);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// "max" -> 0 (as fast as possible), else a positive factor.
double ParseTimeFactor(const std::string& s) {
  if (s == "max") return 0.0;
  const std::optional<double> v = swarm::common::ParseWholeDouble(s);
  if (!v || !(*v > 0.0)) throw std::invalid_argument("--time-factor " + s + ": must be 'max' or a number > 0");
  return *v;
}

// The SimSpec of this process: --robots and --remote simulated, the other
// slots real.
swarm::sim::SimSpec BuildSpec(swarm::spec::TrialSpec& spec, std::vector<std::string> robots,
                              const std::vector<std::string>& remote) {
  using swarm::spec::SlotMode;
  if (robots.empty()) {
    for (const auto& slot : spec.robots) {
      if (slot.mode == SlotMode::kSim) robots.push_back(slot.id);
    }
  }
  std::set<std::string> simulated(robots.begin(), robots.end());
  for (const std::string& id : remote) {
    if (!simulated.insert(id).second) throw std::invalid_argument("--remote " + id + ": also listed in --robots");
  }
  swarm::spec::PlaceRobots(&spec);
  std::vector<std::string> ids;
  for (const auto& slot : spec.robots) {
    if (simulated.count(slot.id)) ids.push_back(slot.id);
  }
  swarm::sim::SimSpec out = swarm::spec::BuildSimSpec(spec, ids, spec.name);
  if (ids.size() != simulated.size()) {
    for (const std::string& id : simulated) {
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
        throw std::invalid_argument("--robots/--remote " + id + ": not a slot of the spec");
      }
    }
  }
  for (auto& r : out.robots) {
    if (std::find(remote.begin(), remote.end(), r.id) != remote.end()) r.body = swarm::sim::BodyKind::kRemote;
  }
  for (const auto& slot : spec.robots) {
    if (simulated.count(slot.id)) continue;
    swarm::sim::RobotSpec r;
    r.id = slot.id;
    r.mocap_subject = slot.mocap_subject;
    r.body = swarm::sim::BodyKind::kReal;
    out.robots.push_back(r);
  }
  return out;
}

// Hand-over robots at their last truth poses under their stand-in subjects,
// with the bodies they replace as obstacles they pass through until apart.
void PlaceStandIns(const swarm::sim::Handover& handover, swarm::sim::SimSpec* out) {
  for (const swarm::sim::StandIn& h : handover.robots) {
    for (auto& r : out->robots) {
      if (r.id != h.robot_id) continue;
      r.start_pose_W = h.pose_W;
      r.mocap_subject = h.mocap_subject;
      r.resumed = true;
      if (h.replaced_subject.empty()) continue;
      swarm::sim::RobotSpec body;
      body.id = h.robot_id + ".body";
      body.mocap_subject = h.replaced_subject;
      body.body = swarm::sim::BodyKind::kReal;
      body.wants_virtual_ir = false;  // a dead robot senses nothing
      r.passes_through = body.id;
      out->robots.push_back(body);
      break;
    }
  }
}

// With on_robot_lost: replace, a robot that is not simulated in this process
// (real, or a remote body) may get a stand-in in another one, publishing
// under StandInSubject: this world sees it as a moving obstacle that starts
// on top of the robot's body and passes through it until apart.
void AddPossibleStandIns(const swarm::spec::TrialSpec& spec, swarm::sim::SimSpec* out) {
  if (spec.on_robot_lost != swarm::spec::LostRobotPolicy::kReplace) return;
  std::set<std::string> subjects;
  for (const auto& r : out->robots) subjects.insert(r.mocap_subject.empty() ? r.id : r.mocap_subject);
  const size_t n = out->robots.size();
  for (size_t i = 0; i < n; ++i) {
    const swarm::sim::RobotSpec& r = out->robots[i];
    if (r.body == swarm::sim::BodyKind::kSim || r.id.find('.') != std::string::npos) continue;
    const std::string subject = swarm::sim::StandInSubject(r.mocap_subject.empty() ? r.id : r.mocap_subject);
    if (subjects.count(subject)) continue;
    swarm::sim::RobotSpec standin;
    standin.id = r.id + ".standin";
    standin.mocap_subject = subject;
    standin.body = swarm::sim::BodyKind::kReal;
    standin.wants_virtual_ir = false;  // a sim robot: no hardware IR to add it to
    standin.virtual_body = true;       // the real robots sense it through this world
    standin.passes_through = r.id;
    out->robots.push_back(standin);
  }
}

using swarm::HostName;

// The command line.
struct Args {
  swarm::common::DdsCliOptions dds;
  std::string spec_path, robots_arg, remote_arg, time_factor_arg, remote_mode_arg, join_path;
  std::string host = HostName();
  bool no_virtual_ir = false;
};

void AddOptions(CLI::App& app, Args& a) {
  swarm::common::AddDdsCliOptions(app, a.dds);
  app.add_option("--spec", a.spec_path, "trial spec YAML (the ground station's format)")->required();
  app.add_option("--robots", a.robots_arg, "comma-separated slot ids simulated here (default: the spec's sim slots)");
  app.add_option("--remote", a.remote_arg, "comma-separated slot ids whose controller is a robot_agent --body sim");
  // --speed: the option's old name, still accepted.
  app.add_option("--time-factor,--speed", a.time_factor_arg,
                 "trial time per real time, or 'max' (default: the spec's sim.time_factor)");
  app.add_option("--remote-mode", a.remote_mode_arg,
                 "lockstep|realtime: how the world waits for --remote bodies (default: the spec's sim.remote_bodies)");
  app.add_option("--host", a.host, "host name reported in AgentStatus");
  app.add_flag("--no-virtual-ir", a.no_virtual_ir,
               "publish no sim/virtual_ir (another sim world does, and sees this one's robots through mocap)");
  app.add_option("--join", a.join_path,
                 "hand-over file (sim_agents/handover.h): take its robots over in the running trial; they are the "
                 "robots simulated here");
}

// The world and the node's options from the spec and the command line.
// Throws naming the file, key or option.
void Configure(const Args& a, swarm::sim::SimSpec* sim_spec, swarm::sim::SimNodeOptions* options) {
  options->host = a.host;
  swarm::spec::TrialSpec spec = swarm::spec::LoadTrialSpec(a.spec_path);
  std::vector<std::string> robots = SplitIds(a.robots_arg);
  if (!a.join_path.empty()) {
    options->handover = swarm::sim::ReadHandover(a.join_path);
    std::vector<std::string> joining;
    for (const auto& r : options->handover.robots) joining.push_back(r.robot_id);
    if (!robots.empty() && std::set<std::string>(robots.begin(), robots.end()) !=
                               std::set<std::string>(joining.begin(), joining.end())) {
      throw std::invalid_argument("--robots " + a.robots_arg + ": must be the hand-over's robots (or left out)");
    }
    robots = joining;
  }
  *sim_spec = BuildSpec(spec, robots, SplitIds(a.remote_arg));
  PlaceStandIns(options->handover, sim_spec);
  AddPossibleStandIns(spec, sim_spec);
  if (a.no_virtual_ir) {
    for (auto& r : sim_spec->robots) r.wants_virtual_ir = false;
  }
  swarm::sim::Validate(*sim_spec);
  options->time_factor = a.time_factor_arg.empty() ? spec.sim.time_factor : ParseTimeFactor(a.time_factor_arg);
  const bool mode_given = !a.remote_mode_arg.empty();
  options->remote_mode = swarm::sim::ParseRemoteMode(mode_given ? a.remote_mode_arg : spec.sim.remote_bodies,
                                                     mode_given ? "--remote-mode" : "sim.remote_bodies");
  swarm::sim::Validate(*options);
}

// Serves trials until SIGINT / SIGTERM. Throws on a DDS failure.
void Serve(const swarm::common::DdsCliOptions& dds, const swarm::sim::SimSpec& sim_spec,
           const swarm::sim::SimNodeOptions& options) {
  // Write batching: a tick's samples (every robot's mocap pose, telemetry,
  // events) leave in a few datagrams instead of one each, so a large trial
  // at a high time factor stays within what the recorder's host receives
  // without loss (ground_station/README.md, "Benchmark"). SimNode flushes
  // once per tick.
  swarm::dds::ParticipantOptions participant_options = swarm::common::MakeParticipantOptions(dds, "sim_agents");
  participant_options.write_batching = true;
  auto participant = swarm::dds::Participant::Create(participant_options);
  swarm::sim::SimNode node(*participant, sim_spec, options);
  size_t sims = 0, remotes = 0, reals = 0;
  for (const auto& r : sim_spec.robots) {
    sims += r.body == swarm::sim::BodyKind::kSim;
    remotes += r.body == swarm::sim::BodyKind::kRemote;
    reals += r.body == swarm::sim::BodyKind::kReal;
  }
  spdlog::info("domain {} ({}): {} sim robots, {} remote bodies, {} real robots; waiting for START", dds.domain,
               dds.dds, sims, remotes, reals);
  node.Run([] { return swarm::common::StopRequested(); });
  spdlog::info("stopped after {} trials, {} ticks, {} remote timeouts, {} write failures", node.trials_started(),
               node.ticks_run(), node.remote_timeouts(), node.write_failures());
  swarm::common::SetShutdownStage("leaving the DDS domain (deleting the world's writers, readers and participant)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sim_agents: simulated e-puck robots (and remote sim bodies) for a trial, over DDS"};
  Args args;
  AddOptions(app, args);
  CLI11_PARSE(app, argc, argv);
  try {
    swarm::common::SetupLogging("sim_agents", args.dds.log_level);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_agents: %s\n", e.what());
    return 2;
  }

  swarm::sim::SimSpec sim_spec;
  swarm::sim::SimNodeOptions options;
  try {
    Configure(args, &sim_spec, &options);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }

  swarm::common::InstallStopSignals();
  try {
    Serve(args.dds, sim_spec, options);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
