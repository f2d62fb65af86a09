#include "ground_station/export/export_command.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "common/signals.h"
#include "ground_station/export/export_inputs.h"
#include "ground_station/log/sqlite_db.h"
#include "ground_station/orchestrator/sim_process.h"

#ifndef SWARM_SOURCE_DIR
#define SWARM_SOURCE_DIR ""
#endif

namespace swarm::exporter {

namespace fs = std::filesystem;

namespace {

constexpr int kExitOk = 0, kExitError = 1, kExitUsage = 2;

fs::path ExporterScript() {
  if (const char* env = std::getenv("SWARM_MCAP_EXPORTER")) return env;
  return fs::path(SWARM_SOURCE_DIR) / "tools" / "mcap_export" / "export.mjs";
}

// A private temporary directory, removed on scope exit.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "swarm-export.XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Runs the Node tool; stops it (SIGINT, then SIGKILL) when we are asked to stop.
int RunNode(const std::vector<std::string>& args) {
  orchestrator::SimProcessOptions o;
  const char* node = std::getenv("SWARM_NODE");
  o.executable = node ? node : "node";
  o.args = args;
  orchestrator::SimProcess child(o);
  while (child.Running()) {
    if (common::WaitForStop(std::chrono::milliseconds(50))) {
      child.Stop(3.0);
      std::cerr << "export: interrupted\n";
      return kExitError;
    }
  }
  const std::string how = child.exit_description();
  if (how != "exited with code 0") {
    std::cerr << "export: the MCAP writer failed (" << how << ")\n";
    return kExitError;
  }
  return kExitOk;
}

void AddOptions(CLI::App& sub, ExportArgs& args) {
  sub.add_option("LOG", args.log_path, "trial log (runs/<trial>/log.db)")->required();
  sub.add_option("--mcap", args.mcap_path, "output .mcap file")->required();
  sub.add_option("--topics", args.topics,
                 "only these channels, comma-separated (e.g. swarm/telemetry,/tf,/robots/*); default: all");
  sub.add_option("--from-s", args.from_s, "start of the trial-time window, s")->check(CLI::NonNegativeNumber);
  sub.add_option("--to-s", args.to_s, "end of the trial-time window, s")->check(CLI::NonNegativeNumber);
  sub.add_option("--grid-period-s", args.grid_period_s, "coverage map snapshot spacing, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub.add_flag("--no-progress", args.no_progress, "no progress bar on stderr");
}

}  // namespace

std::unique_ptr<cli::Subcommand> AddExportCommand(CLI::App& app) {
  return cli::MakeSubcommand<ExportArgs>(
      app, "export", "Export a trial log as MCAP (Foxglove, Lichtblick, PlotJuggler)", AddOptions,
      [](const ExportArgs& args) {
        common::InstallStopSignals();
        return RunExportCommand(args);
      });
}

int RunExportCommand(const ExportArgs& args) {
  if (args.from_s >= 0 && args.to_s >= 0 && args.to_s < args.from_s) {
    std::cerr << "export: --to-s " << args.to_s << " is before --from-s " << args.from_s << "\n";
    return kExitUsage;
  }
  const fs::path script = ExporterScript();
  if (!fs::exists(script)) {
    std::cerr << "export: the MCAP writer " << script.string() << " is missing (set SWARM_MCAP_EXPORTER)\n";
    return kExitError;
  }
  if (!fs::exists(script.parent_path() / "node_modules")) {
    std::cerr << "export: " << (script.parent_path() / "node_modules").string()
              << " is missing: run ./swarm deps (npm ci in tools/mcap_export)\n";
    return kExitError;
  }
  try {
    TempDir work;
    ExportInputOptions options;
    options.grid_period_s = args.grid_period_s;
    const ExportInputs in = PrepareExport(args.log_path, work.path(), options);
    if (common::StopRequested()) {
      std::cerr << "export: interrupted\n";
      return kExitError;
    }
    std::vector<std::string> node_args = {script.string(), "--db",   in.log_copy.string(),     "--analysis",
                                          in.analysis_json.string(), "--grid", in.coverage_grid.string(), "--out",
                                          args.mcap_path};
    if (!args.topics.empty()) node_args.insert(node_args.end(), {"--topics", args.topics});
    if (args.from_s >= 0) node_args.insert(node_args.end(), {"--from-s", std::to_string(args.from_s)});
    if (args.to_s >= 0) node_args.insert(node_args.end(), {"--to-s", std::to_string(args.to_s)});
    if (args.no_progress) node_args.push_back("--no-progress");
    const int code = RunNode(node_args);
    if (code != kExitOk) {
      std::error_code ec;
      fs::remove(args.mcap_path + ".part", ec);  // the writer's unfinished file
    }
    return code;
  } catch (const log::LogError& e) {
    std::cerr << "export: " << e.what() << "\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << "export: " << args.log_path << ": " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace swarm::exporter
