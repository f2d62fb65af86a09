// DashboardServer: the ground station's web dashboard for one trial log.
//
// Serves the page (embedded assets only) and JSON endpoints rendered from a
// TrialModel that a poll thread keeps in step with the log (LogFollower,
// read-only SQLite connection, every `poll_period_s`). Changes are pushed to
// the page by server-sent events on /api/stream; the page then fetches only
// what is newer than what it holds. Read-only: GET and HEAD only; the log is
// opened read-only. Binds 127.0.0.1 unless told otherwise.
// Endpoints and their parameters: README.md "Endpoints".
#pragma once

#include <memory>
#include <string>

#include "ground_station/dashboard/log_follower.h"

namespace swarm::dashboard {

struct DashboardOptions {
  std::string log_path;
  std::string bind_address = "127.0.0.1";  // loopback: a trial log is not for the whole network
  int port = 8080;                         // 0: any free port (see DashboardServer::port())
  double poll_period_s = 0.2;              // how often the log is checked for new commits
  int max_stream_clients = 8;              // concurrent /api/stream connections
  FollowerOptions follower;

  // Empty when valid, else a message naming the bad field.
  std::string Validate() const;
};

class DashboardServer {
 public:
  // Opens the log, binds, starts the poll and HTTP threads. nullptr and
  // `error` (naming the file or address) on failure.
  static std::unique_ptr<DashboardServer> Start(const DashboardOptions& options, std::string* error);
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  int port() const;
  std::string url() const;  // http://ADDRESS:PORT/
  // Stops serving and polling; idempotent.
  void Stop();

 private:
  struct Impl;
  explicit DashboardServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::dashboard
