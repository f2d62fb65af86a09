// The dashboard that `swarm-gs run` starts beside a trial: an orchestrator
// RunObserver that serves the trial's log while it is recorded.
#pragma once

#include <memory>
#include <string>

#include "ground_station/dashboard/dashboard_server.h"
#include "ground_station/orchestrator/trial_runner.h"

namespace CLI {
class App;
}

namespace swarm::dashboard {

// `swarm-gs run` options for the dashboard beside the trial.
struct RunDashboardOptions {
  bool enabled = true;
  int port = 8080;  // 0: any free port
  std::string bind_address = "127.0.0.1";
};
// Adds --dashboard-port, --dashboard-bind and --no-dashboard to `run`.
void AddRunDashboardOptions(CLI::App& run, RunDashboardOptions& options);

// The orchestrator hook: starts the dashboard on the trial's log as soon as
// it exists and prints its URL; it serves until the observer is destroyed
// (the end of `swarm-gs run`). A dashboard that cannot start (port in use)
// is reported and the trial goes on without it.
class DashboardRunObserver : public orchestrator::RunObserver {
 public:
  explicit DashboardRunObserver(const RunDashboardOptions& options) : options_(options) {}
  void OnLogOpened(const std::string& log_path, const std::string& run_dir) override;
  void OnTrialEnded(const std::string& trial_id, const std::string& stop_reason) override;
  const DashboardServer* server() const { return server_.get(); }

 private:
  RunDashboardOptions options_;
  std::unique_ptr<DashboardServer> server_;
  std::string log_path_;
};

}  // namespace swarm::dashboard
