// swarm-gs: the ground station.
//
//   swarm-gs run SPEC       a whole trial: agents, sim stand-ins, record, report
//   swarm-gs agents         the agents on the wire (id, kind, vendor, state, last seen)
//   swarm-gs echo TOPIC     samples of one topic as JSON lines
//   swarm-gs record         record a trial started elsewhere into a log
//   swarm-gs report LOG     analysis and report of a finished or growing log
//   swarm-gs sweep SPEC     parameter sweeps in batch mode (ground_station/sweep)
//   swarm-gs export LOG     a trial log as MCAP (ground_station/export)
//   swarm-gs keys ...       DDS Security keys of a lab (ground_station/keys)
//
// Exit codes: orchestrator/trial_runner.h (ExitCode) and README.md.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/clock.h"
#include "common/logging.h"
#include "common/signals.h"
#include "ground_station/calibrate/calibrate_command.h"
#include "ground_station/cli/json_lines.h"
#include "ground_station/cli/record_command.h"
#include "ground_station/dashboard/dashboard_command.h"
#include "ground_station/dashboard/dashboard_run_observer.h"
#include "ground_station/export/export_command.h"
#include "ground_station/keys/keys_command.h"
#include "ground_station/log/log_writer.h"
#include "ground_station/log/sqlite_db.h"
#include "ground_station/orchestrator/agent_directory.h"
#include "ground_station/orchestrator/report_runner.h"
#include "ground_station/orchestrator/trial_runner.h"
#include "ground_station/recorder/recorder.h"
#include "ground_station/subcommand/subcommand.h"
#include "ground_station/sweep/sweep_command.h"
#include "idl/wire_names.h"
#include "spec/controller_params_io.h"
#include "spec/spec_loader.h"
#include "swarm_dds/dds_cli.h"
#include "swarm_dds/participant.h"

namespace {

namespace fs = std::filesystem;
using namespace swarm;
using orchestrator::ExitCode;

// The sim_agents executable: --sim-agents, $SWARM_SIM_AGENTS, the build tree
// next to this binary, else PATH.
std::string FindSimAgents(const std::string& flag) {
  if (!flag.empty()) return flag;
  if (const char* env = std::getenv("SWARM_SIM_AGENTS")) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& candidate : {self.parent_path().parent_path() / "sim_agents" / "app" / "sim_agents",
                                      self.parent_path() / "sim_agents"}) {
      if (fs::exists(candidate)) return candidate.string();
    }
  }
  return "sim_agents";
}

// A flag given on the command line overrides the spec's dds section.
void OverrideDds(const CLI::App& sub, const common::DdsCliOptions& dds, spec::TrialSpec* spec) {
  if (sub.count("--dds") > 0) spec->dds.vendor = dds.dds;
  if (sub.count("--domain") > 0) spec->dds.domain = dds.domain;
  if (sub.count("--dds-config") > 0) spec->dds.config_file = dds.dds_config;
  // For `run`, --security is the lab's KEYS_DIR, as the spec's dds.security.
  if (sub.count("--security") > 0) spec->dds.security_dir = dds.security;
}

std::unique_ptr<dds::Participant> Join(const common::DdsCliOptions& dds) {
  return dds::Participant::Create(common::MakeParticipantOptions(dds, "swarm-gs"));
}

// --- run ------------------------------------------------------------------------
struct RunArgs {
  common::DdsCliOptions dds;
  std::string spec_path;
  std::string runs_dir = "runs";
  std::string trial_id;
  std::string sim_agents;
  bool no_report = false;
  bool no_figures = false;
  bool check = false;
  dashboard::RunDashboardOptions dashboard;  // the live dashboard beside the trial
};

int RunFromSpec(const CLI::App& sub, const RunArgs& a) {
  common::SetupLogging("swarm-gs", a.dds.log_level);
  spec::TrialSpec spec;
  try {
    spec = spec::LoadTrialSpec(a.spec_path);
  } catch (const spec::SpecError& e) {
    std::cerr << "swarm-gs: invalid spec: " << e.what() << "\n";
    return orchestrator::kExitBadSpec;
  }
  OverrideDds(sub, a.dds, &spec);
  if (a.check) {
    std::cout << a.spec_path << ": ok (" << spec.robots.size() << " robots, arena " << spec.arena.x_max_m - spec.arena.x_min_m
              << " x " << spec.arena.y_max_m - spec.arena.y_min_m << " m)\n";
    return orchestrator::kExitOk;
  }
  orchestrator::RunOptions options;
  options.spec = spec;
  options.runs_dir = a.runs_dir;
  options.trial_id = a.trial_id;
  options.dds_config = a.dds.dds_config;
  options.sim_agents_exe = FindSimAgents(a.sim_agents);
  options.log_level = a.dds.log_level;
  options.report = !a.no_report;
  options.figures = !a.no_figures;
  // The live dashboard: served from the log while it is recorded.
  dashboard::DashboardRunObserver dashboard(a.dashboard);
  const orchestrator::RunResult r = orchestrator::RunTrial(options, [] { return common::StopRequested(); }, &dashboard);
  return r.exit_code;
}

// --- agents ----------------------------------------------------------------------
struct AgentsArgs {
  common::DdsCliOptions dds;
  double wait_s = 2.0;
  bool watch = false;
};

void PrintAgents(const std::vector<orchestrator::AgentRecord>& agents) {
  const int64_t now = common::RealtimeNowNs();
  std::printf("%-16s %-5s %-11s %-9s %-18s %-12s %s\n", "ID", "KIND", "VENDOR", "STATE", "TRIAL", "LAST SEEN", "HOST");
  for (const orchestrator::AgentRecord& r : agents) {
    const wire::AgentStatus& s = r.status;
    char seen[32];
    std::snprintf(seen, sizeof seen, "%.1f s ago", static_cast<double>(now - r.last_seen_ns) * 1e-9);
    std::printf("%-16s %-5s %-11s %-9s %-18s %-12s %s%s\n", s.robot_id.c_str(), wire::EnumName(s.kind),
                s.dds_vendor.c_str(), r.alive ? wire::EnumName(s.state) : "LOST",
                s.trial_id.empty() ? "-" : s.trial_id.c_str(), seen, s.host.c_str(),
                r.conflict ? ("  !! " + r.conflict_detail).c_str() : "");
  }
  if (agents.empty()) std::printf("(no agents)\n");
  std::fflush(stdout);
}

int Agents(const AgentsArgs& a) {
  common::SetupLogging("swarm-gs", a.dds.log_level);
  auto participant = Join(a.dds);
  orchestrator::AgentDirectory directory;
  recorder::RecorderObservers obs;
  obs.on_status = [&](const wire::AgentStatus& s, const dds::SampleInfo& i) { directory.OnStatus(s, i.receive_ns); };
  obs.on_agent_lost = [&](const std::string& id) { directory.OnLost(id, common::RealtimeNowNs()); };
  recorder::Recorder rec(*participant, nullptr, obs);
  if (!a.watch) {
    common::WaitForStop(std::chrono::milliseconds(static_cast<int64_t>(a.wait_s * 1000)));
    PrintAgents(directory.Snapshot());
    return orchestrator::kExitOk;
  }
  while (!common::WaitForStop(std::chrono::milliseconds(static_cast<int64_t>(a.wait_s * 1000)))) {
    std::printf("\n");
    PrintAgents(directory.Snapshot());
  }
  return orchestrator::kExitOk;
}

// --- echo ------------------------------------------------------------------------
struct EchoArgs {
  common::DdsCliOptions dds;
  std::string topic;
  int64_t count = 0;
  double timeout_s = 0;
};

int Echo(const EchoArgs& a) {
  common::SetupLogging("swarm-gs", a.dds.log_level);
  auto participant = Join(a.dds);
  std::mutex out_mutex;
  std::atomic<int64_t> printed{0};
  auto print = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(out_mutex);
    if (a.count > 0 && printed.load() >= a.count) return;
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
    if (++printed == a.count) common::RequestStop();
  };
  auto make = [&](auto tag) {
    using T = decltype(tag);
    dds::ReaderCallbacks<T> cb;
    cb.on_sample = [&](const T& s, const dds::SampleInfo& i) { print(cli::ToJson(s, i.receive_ns)); };
    return std::make_shared<dds::Reader<T>>(*participant, std::move(cb));
  };
  std::shared_ptr<void> reader;
  if (a.topic == "swarm/trial") reader = make(wire::TrialCommand{});
  if (a.topic == "swarm/status") reader = make(wire::AgentStatus{});
  if (a.topic == "swarm/telemetry") reader = make(wire::Telemetry{});
  if (a.topic == "swarm/events") reader = make(wire::RobotEvent{});
  if (a.topic == "mocap/pose") reader = make(wire::MocapPose{});
  if (a.topic == "sim/virtual_ir") reader = make(wire::VirtualProximity{});
  if (!reader) {
    std::cerr << "swarm-gs echo: unknown topic '" << a.topic
              << "' (swarm/trial, swarm/status, swarm/telemetry, swarm/events, mocap/pose, sim/virtual_ir)\n";
    return orchestrator::kExitUsage;
  }
  if (a.timeout_s > 0) {
    common::WaitForStop(std::chrono::milliseconds(static_cast<int64_t>(a.timeout_s * 1000)));
  } else {
    while (!common::WaitForStop(std::chrono::seconds(1))) {
    }
  }
  reader.reset();
  return a.count > 0 && printed.load() < a.count ? orchestrator::kExitError : orchestrator::kExitOk;
}

// --- record: cli/record_command.h --------------------------------------------------
int Record(const cli::RecordArgs& a) {
  common::SetupLogging("swarm-gs", a.dds.log_level);
  return cli::Record(a);
}

// --- report ----------------------------------------------------------------------
struct ReportArgs {
  std::string log_level = "info";
  std::string log_path;
  std::string out;
  bool no_figures = false;
};

int Report(const ReportArgs& a) {
  common::SetupLogging("swarm-gs", a.log_level);
  try {
    const orchestrator::ReportOutcome r = orchestrator::ReportFromLog({a.log_path, a.out, !a.no_figures});
    report::PrintSummaryTable(std::cout, r.analysis, r.info);
    std::cout << "report: " << (r.files.dir / "report.html").string() << "\n";
    return orchestrator::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "swarm-gs report: " << e.what() << "\n";
    return orchestrator::kExitError;
  }
}

// The subcommands' options.
void AddRunOptions(CLI::App& sub, RunArgs& run) {
  sub.add_option("SPEC", run.spec_path, "trial spec YAML (schema: ground_station/README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  common::AddDdsCliOptions(sub, run.dds);
  sub.add_option("--runs-dir", run.runs_dir, "where runs/<trial id>/ goes")->capture_default_str();
  sub.add_option("--trial-id", run.trial_id, "trial id (default <spec trial>-<UTC time>)");
  sub.add_option("--sim-agents", run.sim_agents, "sim_agents executable (default: build tree, $SWARM_SIM_AGENTS, PATH)");
  sub.add_flag("--no-report", run.no_report, "do not write the report at the end");
  sub.add_flag("--no-figures", run.no_figures, "report without PNG figures");
  sub.add_flag("--check", run.check, "only validate the spec and exit");
  dashboard::AddRunDashboardOptions(sub, run.dashboard);
}

void AddAgentsOptions(CLI::App& sub, AgentsArgs& agents) {
  common::AddDdsCliOptions(sub, agents.dds);
  sub.add_option("--wait", agents.wait_s, "seconds to listen before printing (refresh period with --watch)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  sub.add_flag("--watch", agents.watch, "keep printing until Ctrl-C");
}

void AddEchoOptions(CLI::App& sub, EchoArgs& echo) {
  sub.add_option("TOPIC", echo.topic, "swarm/trial, swarm/status, swarm/telemetry, swarm/events, mocap/pose, sim/virtual_ir")
      ->required();
  common::AddDdsCliOptions(sub, echo.dds);
  sub.add_option("-n,--count", echo.count, "exit after N samples (exit 1 if fewer arrive before --timeout)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--timeout", echo.timeout_s, "exit after S seconds (0 = until Ctrl-C)")->check(CLI::NonNegativeNumber);
}

void AddRecordOptions(CLI::App& sub, cli::RecordArgs& record) {
  common::AddDdsCliOptions(sub, record.dds);
  sub.add_option("-o,--out", record.out, "log file (default runs/record-<UTC time>/log.db)");
  sub.add_option("--spec", record.spec_path, "the trial's spec: arena and slots for the report")
      ->check(CLI::ExistingFile);
  sub.add_option("--trial", record.trial_id,
                 "trial id to follow (default: the resumed log's, the first command's, or the first running)");
  sub.add_flag("--resume", record.resume,
               "continue the log -o (same trial; events it already has are not written again)");
  sub.add_option("--duration", record.duration_s, "stop after S seconds (0 = no limit)")->check(CLI::NonNegativeNumber);
  sub.add_flag("!--no-stop", record.until_stop, "keep recording after the trial's STOP (until Ctrl-C)");
}

void AddReportOptions(CLI::App& sub, ReportArgs& rep) {
  sub.add_option("LOG", rep.log_path, "trial log (log.db)")->required()->check(CLI::ExistingFile);
  sub.add_option("-o,--out", rep.out, "report directory (default: the log's directory)");
  sub.add_flag("--no-figures", rep.no_figures, "skip the PNG figures");
  common::AddLogLevelOption(sub, rep.log_level);
}

// `run` needs its parsed subcommand (which DDS flags were given), so it is a
// Subcommand of its own rather than an ArgsSubcommand.
class RunCommand final : public cli::Subcommand {
 public:
  explicit RunCommand(CLI::App& app)
      : Subcommand(app, "run", "Run a whole trial from a spec: agents, sim stand-ins, record, report") {
    AddRunOptions(sub(), args_);
  }
  int Run() override { return RunFromSpec(sub(), args_); }

 private:
  RunArgs args_;
};

// Every subcommand of swarm-gs, in the order --help lists them.
cli::Subcommands AddSubcommands(CLI::App& app) {
  cli::Subcommands commands;
  commands.push_back(std::make_unique<RunCommand>(app));
  commands.push_back(cli::MakeSubcommand<AgentsArgs>(
      app, "agents", "List the agents on the wire: id, kind, vendor, state, last seen", AddAgentsOptions, Agents));
  commands.push_back(
      cli::MakeSubcommand<EchoArgs>(app, "echo", "Print the samples of one topic as JSON lines", AddEchoOptions, Echo));
  commands.push_back(cli::MakeSubcommand<cli::RecordArgs>(
      app, "record", "Record every topic of a trial started elsewhere into a log", AddRecordOptions, Record));
  commands.push_back(cli::MakeSubcommand<ReportArgs>(
      app, "report", "Analyse a log and write its report (works on a growing log)", AddReportOptions, Report));
  commands.push_back(sweep::AddSweepCommand(app));          // experiments (ground_station/sweep)
  commands.push_back(dashboard::AddDashboardCommand(app));  // ground_station/dashboard
  commands.push_back(exporter::AddExportCommand(app));      // ground_station/export (MCAP)
  commands.push_back(calibrate::AddCalibrateCommand(app));  // ground_station/calibrate
  commands.push_back(keys::AddKeysCommand(app));            // ground_station/keys
  return commands;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-gs: the swarm harness ground station (trials, recording, reports)"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 runtime error, 2 usage, 3 invalid spec, 4 agents refused (real slot missing,\n"
      "id claimed twice, agent FAULT), 5 sim_agents failed, 130 interrupted (trial still stopped and reported).");
  const cli::Subcommands commands = AddSubcommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : orchestrator::kExitUsage;
  }
  common::InstallStopSignals();
  try {
    if (cli::Subcommand* command = cli::FindParsed(commands)) return command->Run();
  } catch (const std::exception& e) {
    std::cerr << "swarm-gs: " << e.what() << "\n";
    return orchestrator::kExitError;
  }
  return orchestrator::kExitUsage;
}
