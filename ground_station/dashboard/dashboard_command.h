// The `dashboard` subcommand: `dashboard LOG [--port 8080] [--bind 127.0.0.1]`
// (the dashboard that `swarm-gs run` starts is dashboard_run_observer.h).
//
// swarm-gs registers the subcommand with AddDashboardCommand(app) and, after
// parsing, `if (cmd->parsed()) return cmd->Run(common::StopRequested);`. The
// standalone swarm-dashboard binary (dashboard_main.cpp) is the same command.
// Either serves the log until `stop_requested()` and prints the URL on stdout
// once listening: "dashboard: http://127.0.0.1:8080/".
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "ground_station/dashboard/dashboard_server.h"

namespace CLI {
class App;
}

namespace swarm::dashboard {

// Adds LOG, --port, --bind, --poll-ms to `command`, storing into `options`.
void AddDashboardOptions(CLI::App& command, DashboardOptions& options);

// Serves `options.log_path` until `stop_requested()` returns true (polled
// every 100 ms). Returns 0, or 1 with a message on stderr when the log cannot
// be opened or the address not bound.
int RunDashboard(const DashboardOptions& options, const std::function<bool()>& stop_requested);

class DashboardCommand {
 public:
  explicit DashboardCommand(CLI::App& app);  // adds the `dashboard` subcommand
  bool parsed() const;
  int Run(const std::function<bool()>& stop_requested) const { return RunDashboard(options_, stop_requested); }

 private:
  CLI::App* command_ = nullptr;
  DashboardOptions options_;
};
std::unique_ptr<DashboardCommand> AddDashboardCommand(CLI::App& app);

}  // namespace swarm::dashboard
