// swarm-dashboard: the dashboard subcommand as its own binary (the same code
// `swarm-gs dashboard` runs), used by the browser test and handy on its own.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>

#include "ground_station/dashboard/dashboard_command.h"

namespace {
// swarm-gs uses common::InstallStopSignals; this small binary keeps off the
// DDS libraries that swarm_common brings, so it takes SIGINT/SIGTERM itself.
volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  swarm::dashboard::DashboardOptions options;
  CLI::App app("swarm-dashboard: web dashboard of a live or finished swarm trial log");
  swarm::dashboard::AddDashboardOptions(app, options);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error|off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  return swarm::dashboard::RunDashboard(options, [] { return g_stop != 0; });
}
