#include "ground_station/dashboard/dashboard_command.h"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "common/logging.h"
#include "common/signals.h"

namespace swarm::dashboard {

void AddDashboardOptions(CLI::App& command, DashboardOptions& options) {
  command.add_option("LOG", options.log_path, "trial log (SQLite) to serve; may still be recorded")
      ->required()
      ->check(CLI::ExistingFile);
  command.add_option("--port", options.port, "TCP port (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  command.add_option("--bind", options.bind_address, "address to listen on (loopback by default)")
      ->capture_default_str();
  command
      .add_option_function<int>(
          "--poll-ms", [&options](int ms) { options.poll_period_s = ms / 1000.0; },
          "how often the log is checked for new rows, ms")
      ->check(CLI::Range(10, 5000))
      ->default_str("200");
}

int RunDashboard(const DashboardOptions& options, const std::function<bool()>& stop_requested) {
  std::string error;
  std::unique_ptr<DashboardServer> server = DashboardServer::Start(options, &error);
  if (!server) {
    std::fprintf(stderr, "dashboard: %s\n", error.c_str());
    return 1;
  }
  std::printf("dashboard: %s\n", server->url().c_str());
  std::fflush(stdout);
  spdlog::info("dashboard: serving {} at {}", options.log_path, server->url());
  while (!stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  server->Stop();
  return 0;
}

std::unique_ptr<cli::Subcommand> AddDashboardCommand(CLI::App& app) {
  return cli::MakeSubcommand<DashboardOptions>(
      app, "dashboard", "Serve the web dashboard of a live or finished trial log", AddDashboardOptions,
      [](const DashboardOptions& options) {
        common::SetupLogging("swarm-gs", "info");
        return RunDashboard(options, [] { return common::StopRequested(); });
      });
}

}  // namespace swarm::dashboard
