// The `dashboard` subcommand: `dashboard LOG [--port 8080] [--bind 127.0.0.1]`.
//
// swarm-gs registers it with AddDashboardCommand(app); the standalone
// swarm-dashboard binary (dashboard_main.cpp) is the same command on its own.
// It serves the log until SIGINT/SIGTERM and prints the URL on stdout first.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace swarm::dashboard {

struct DashboardOptions;

// Adds the `dashboard` subcommand to `app`; its callback runs the server and
// exits the process with RunDashboard's code when the server ends.
CLI::App* AddDashboardCommand(CLI::App& app);

// Adds the command's options (LOG, --port, --bind, --poll-ms) to `command`,
// storing into `options`: for callers that build their own subcommand.
void AddDashboardOptions(CLI::App& command, DashboardOptions& options);

// Runs the server until SIGINT or SIGTERM. Prints "dashboard: URL" on stdout
// once listening. Returns 0, or 1 (message on stderr) when the log cannot be
// opened or the address cannot be bound.
int RunDashboard(const DashboardOptions& options);

}  // namespace swarm::dashboard
