#include "ground_station/dashboard/dashboard_run_observer.h"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>

namespace swarm::dashboard {

void AddRunDashboardOptions(CLI::App& run, RunDashboardOptions& options) {
  run.add_option("--dashboard-port", options.port, "port of the live dashboard (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  run.add_option("--dashboard-bind", options.bind_address, "address of the live dashboard (loopback by default)")
      ->capture_default_str();
  run.add_flag("!--no-dashboard", options.enabled, "do not serve the live dashboard");
}

void DashboardRunObserver::OnLogOpened(const std::string& log_path, const std::string&) {
  if (!options_.enabled || server_) return;
  DashboardOptions options;
  options.log_path = log_path;
  options.port = options_.port;
  options.bind_address = options_.bind_address;
  std::string error;
  server_ = DashboardServer::Start(options, &error);
  if (!server_) {
    spdlog::warn("dashboard not started: {} (the trial goes on)", error);
    return;
  }
  log_path_ = log_path;
  std::printf("dashboard: %s\n", server_->url().c_str());
  std::fflush(stdout);
}

void DashboardRunObserver::OnTrialEnded(const std::string&, const std::string&) {
  if (server_) {
    std::printf("dashboard: the trial is over; open it again with: swarm-gs dashboard %s\n", log_path_.c_str());
    std::fflush(stdout);
  }
}

}  // namespace swarm::dashboard
