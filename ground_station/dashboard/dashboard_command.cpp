#include "ground_station/dashboard/dashboard_command.h"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "ground_station/dashboard/dashboard_server.h"

namespace swarm::dashboard {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

}  // namespace

void AddDashboardOptions(CLI::App& command, DashboardOptions& options) {
  command.add_option("LOG", options.log_path, "trial log (SQLite) to serve; may still be recorded")
      ->required()
      ->check(CLI::ExistingFile);
  command.add_option("--port", options.port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535));
  command.add_option("--bind", options.bind_address, "address to listen on (loopback by default)");
  auto* poll_ms = command.add_option_function<int>(
      "--poll-ms", [&options](int ms) { options.poll_period_s = ms / 1000.0; },
      "how often the log is checked for new rows, ms");
  poll_ms->check(CLI::Range(10, 5000))->default_str("200");
}

CLI::App* AddDashboardCommand(CLI::App& app) {
  auto options = std::make_shared<DashboardOptions>();
  CLI::App* command = app.add_subcommand("dashboard", "serve the web dashboard of a live or finished trial log");
  AddDashboardOptions(*command, *options);
  command->callback([options] { std::exit(RunDashboard(*options)); });
  return command;
}

int RunDashboard(const DashboardOptions& options) {
  std::string error;
  std::unique_ptr<DashboardServer> server = DashboardServer::Start(options, &error);
  if (!server) {
    std::fprintf(stderr, "dashboard: %s\n", error.c_str());
    return 1;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::printf("dashboard: %s\n", server->url().c_str());
  std::fflush(stdout);
  spdlog::info("dashboard: serving {} at {}", options.log_path, server->url());
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  server->Stop();
  return 0;
}

}  // namespace swarm::dashboard
