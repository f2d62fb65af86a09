// The `dashboard` subcommand: `dashboard LOG [--port 8080] [--bind 127.0.0.1]`
// (the dashboard that `swarm-gs run` starts is dashboard_run_observer.h).
//
// swarm-gs registers the subcommand with AddDashboardCommand(app) and, after
// parsing, `if (cmd->parsed()) return cmd->Run();`. The standalone
// swarm-dashboard binary (dashboard_main.cpp) is the same command. Either
// serves the log until a stop is requested and prints the URL on stdout once
// listening: "dashboard: http://127.0.0.1:8080/".
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "ground_station/dashboard/dashboard_server.h"
#include "ground_station/subcommand/subcommand.h"

namespace swarm::dashboard {

// Adds LOG, --port, --bind, --poll-ms to `command`, storing into `options`.
void AddDashboardOptions(CLI::App& command, DashboardOptions& options);

// Serves `options.log_path` until `stop_requested()` returns true (polled
// every 100 ms). Returns 0, or 1 with a message on stderr when the log cannot
// be opened or the address not bound.
int RunDashboard(const DashboardOptions& options, const std::function<bool()>& stop_requested);

// Registers "dashboard" on `app`; its Run() sets up logging (as swarm-gs, at
// info) and serves until common::StopRequested().
std::unique_ptr<cli::Subcommand> AddDashboardCommand(CLI::App& app);

}  // namespace swarm::dashboard
