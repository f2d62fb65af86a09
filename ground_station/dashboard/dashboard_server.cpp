#include "ground_station/dashboard/dashboard_server.h"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <optional>
#include <thread>

#include "ground_station/dashboard/query_params.h"
#include "ground_station/dashboard/trial_json.h"
#include "ground_station/dashboard/web_assets.h"
#include "common/json_writer.h"

namespace swarm::dashboard {
namespace {

using json::JsonEscape;
using json::JsonWriter;

bool IsLoopback(const std::string& address) {
  return address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

void SendJson(httplib::Response& res, std::string body) {
  res.set_header("Cache-Control", "no-store");
  res.set_content(std::move(body), "application/json; charset=utf-8");
}

void SendError(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  JsonWriter w;
  w.BeginObject().Key("error").String(message).Key("status").Int(status).EndObject();
  SendJson(res, w.Take());
}

}  // namespace

std::string DashboardOptions::Validate() const {
  if (log_path.empty()) return "log_path is empty";
  if (bind_address.empty()) return "bind_address is empty";
  if (port < 0 || port > 65535) return "port must be in [0, 65535], got " + std::to_string(port);
  if (!(poll_period_s >= 0.01 && poll_period_s <= 5.0)) return "poll_period_s must be in [0.01, 5] s";
  if (max_stream_clients < 1) return "max_stream_clients must be >= 1";
  if (std::string e = follower.Validate(); !e.empty()) return "follower." + e;
  return "";
}

struct DashboardServer::Impl {
  DashboardOptions options;
  std::unique_ptr<LogFollower> follower;
  httplib::Server http;
  int port = 0;
  std::thread http_thread;
  std::thread poll_thread;
  std::atomic<bool> stopping{false};
  // Bumped after every poll that changed the model; SSE streams wait on it.
  std::mutex update_mutex;
  std::condition_variable update_cv;
  uint64_t update_seq = 0;
  std::atomic<int> stream_clients{0};

  void PollLoop();
  // The server's settings and handlers, then the routes: /api/... and the assets.
  void Routes();
  void ConfigureServer();
  void ApiRoutes();
  void AssetRoutes();
  // Runs `render` on the model under the follower's lock.
  void Render(httplib::Response& res, const std::function<std::string(const TrialModel&)>& render);
  void Stream(const httplib::Request& req, httplib::Response& res);
};

void DashboardServer::Impl::PollLoop() {
  const auto period = std::chrono::duration<double>(options.poll_period_s);
  std::string last_error;
  while (!stopping) {
    const auto t0 = std::chrono::steady_clock::now();
    bool more = false;
    std::string error;
    const bool changed = follower->Poll(&more, &error);
    if (!error.empty() && error != last_error) spdlog::warn("dashboard: {}", error);
    last_error = error;
    if (changed) {
      std::lock_guard<std::mutex> lock(update_mutex);
      ++update_seq;
      update_cv.notify_all();
    }
    if (more) continue;  // a large log: keep reading, the page sees progress
    std::unique_lock<std::mutex> lock(update_mutex);
    update_cv.wait_until(lock, t0 + period, [this] { return stopping.load(); });
  }
}

void DashboardServer::Impl::Render(httplib::Response& res,
                                   const std::function<std::string(const TrialModel&)>& render) {
  std::string body;
  {
    std::lock_guard<std::mutex> lock(follower->mutex());
    if (follower->model() == nullptr) {
      SendError(res, 503, "the log is still being opened");
      return;
    }
    body = render(*follower->model());
  }
  SendJson(res, std::move(body));
}

void DashboardServer::Impl::Stream(const httplib::Request&, httplib::Response& res) {
  if (stream_clients.fetch_add(1) >= options.max_stream_clients) {
    stream_clients.fetch_sub(1);
    SendError(res, 503, "too many /api/stream clients (max_stream_clients)");
    return;
  }
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Accel-Buffering", "no");
  // The update sequence number last sent; none sent yet: the first call sends the current state.
  auto seen = std::make_shared<std::optional<uint64_t>>();
  auto last_write = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  res.set_chunked_content_provider(
      "text/event-stream",
      [this, seen, last_write](size_t, httplib::DataSink& sink) {
        uint64_t seq = 0;
        {
          std::unique_lock<std::mutex> lock(update_mutex);
          update_cv.wait_for(lock, std::chrono::milliseconds(500),
                             [&] { return stopping.load() || !seen->has_value() || update_seq != **seen; });
          if (stopping) return false;
          seq = update_seq;
        }
        std::string message;
        if (!seen->has_value() || seq != **seen) {
          *seen = seq;
          std::lock_guard<std::mutex> lock(follower->mutex());
          if (follower->model() != nullptr) {
            message = "event: update\ndata: " + UpdateJson(*follower->model(), follower->epoch()) + "\n\n";
          }
        } else if (std::chrono::steady_clock::now() - *last_write > std::chrono::seconds(10)) {
          message = ": keep-alive\n\n";  // lets a dead connection be noticed
        }
        if (!message.empty()) {
          if (!sink.write(message.data(), message.size())) return false;
          *last_write = std::chrono::steady_clock::now();
        }
        return sink.is_writable();
      },
      [this](bool) { stream_clients.fetch_sub(1); });
}

void DashboardServer::Impl::Routes() {
  ConfigureServer();
  ApiRoutes();
  AssetRoutes();
}

void DashboardServer::Impl::ConfigureServer() {
  // Keep-alive connections each hold a worker: leave room for several tabs
  // and their event streams.
  http.new_task_queue = [] { return new httplib::ThreadPool(32); };
  http.set_keep_alive_timeout(2);
  // httplib's default sets SO_REUSEPORT, which would let a second dashboard
  // (or any process of this user) bind the same port and take half the
  // requests. SO_REUSEADDR alone still allows a restart right after a stop.
  http.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  http.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (req.method != "GET" && req.method != "HEAD") {
      SendError(res, 405, "the dashboard is read-only: " + req.method + " is not allowed");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  http.set_post_routing_handler([](const httplib::Request&, httplib::Response& res) {
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Content-Security-Policy",
                   "default-src 'self'; img-src 'self' data: blob:; style-src 'self'; connect-src 'self'");
    res.set_header("Referrer-Policy", "no-referrer");
  });
  http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "internal error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    spdlog::error("dashboard: {}", what);
    SendError(res, 500, what);
  });
}

void DashboardServer::Impl::ApiRoutes() {
  http.Get("/api/trial", [this](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {});
    if (!q.ok()) return SendError(res, 400, q.error());
    Render(res, [this](const TrialModel& m) {
      // The epoch goes with the trial so the page can tell a rebuilt model.
      std::string doc = TrialJson(m);
      doc.insert(1, "\"epoch\":" + std::to_string(follower->epoch()) + ",\"log_path\":\"" +
                        JsonEscape(follower->log_path()) + "\",");
      return doc;
    });
  });
  http.Get("/api/coverage", [this](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {"after"});
    const int64_t after = q.Int("after", 0, 0, INT64_MAX);
    if (!q.ok()) return SendError(res, 400, q.error());
    Render(res, [after](const TrialModel& m) { return CoverageJson(m, static_cast<uint64_t>(after)); });
  });
  http.Get("/api/coverage_map", [this](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {});
    if (!q.ok()) return SendError(res, 400, q.error());
    Render(res, [](const TrialModel& m) { return CoverageMapJson(m); });
  });
  const auto robot_param = [this](QueryReader& q, httplib::Response& res, std::string* robot) {
    *robot = q.Id("robot", "");
    if (!q.ok()) {
      SendError(res, 400, q.error());
      return false;
    }
    if (!robot->empty()) {
      std::lock_guard<std::mutex> lock(follower->mutex());
      if (follower->model() != nullptr && !follower->model()->HasRobot(*robot)) {
        SendError(res, 400, "query parameter 'robot': no robot '" + *robot + "' in this log");
        return false;
      }
    }
    return true;
  };
  http.Get("/api/tracks", [this, robot_param](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {"after", "robot"});
    const int64_t after = q.Int("after", 0, 0, INT64_MAX);
    std::string robot;
    if (!robot_param(q, res, &robot)) return;
    Render(res, [after, robot](const TrialModel& m) { return TracksJson(m, static_cast<uint64_t>(after), robot); });
  });
  http.Get("/api/robots", [this](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {});
    if (!q.ok()) return SendError(res, 400, q.error());
    Render(res, [](const TrialModel& m) { return RobotsJson(m); });
  });
  http.Get("/api/fsm", [this](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {"bins", "t0_s", "t1_s"});
    const int bins = static_cast<int>(q.Int("bins", 300, 1, 4000));
    const bool has_t0 = req.has_param("t0_s"), has_t1 = req.has_param("t1_s");
    const double t0 = q.Double("t0_s", 0.0, 0.0, 1e7);
    const double t1 = q.Double("t1_s", 0.0, 0.0, 1e7);
    if (q.ok() && has_t0 && has_t1 && t1 <= t0) return SendError(res, 400, "query parameter 't1_s' must be > 't0_s'");
    if (!q.ok()) return SendError(res, 400, q.error());
    Render(res, [=](const TrialModel& m) {
      return FsmJson(m, bins, has_t0 ? std::optional<double>(t0) : std::nullopt,
                       has_t1 ? std::optional<double>(t1) : std::nullopt);
    });
  });
  http.Get("/api/events", [this, robot_param](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {"after", "limit", "robot"});
    const int64_t after = q.Int("after", 0, 0, INT64_MAX);
    const int limit = static_cast<int>(q.Int("limit", 200, 1, 5000));
    std::string robot;
    if (!robot_param(q, res, &robot)) return;
    Render(res, [=](const TrialModel& m) { return EventsJson(m, after, limit, robot); });
  });
  http.Get("/api/stream", [this](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req.params, {});
    if (!q.ok()) return SendError(res, 400, q.error());
    Stream(req, res);
  });
  http.Get("/api/.*", [](const httplib::Request& req, httplib::Response& res) {
    SendError(res, 404, "no endpoint " + req.path);
  });
}

void DashboardServer::Impl::AssetRoutes() {
  // Everything else is one of the embedded assets, by exact path, or 404:
  // nothing on the file system is reachable, whatever the path says.
  http.Get(".*", [](const httplib::Request& req, httplib::Response& res) {
    const WebAsset* asset = FindWebAsset(req.path == "/" ? "/index.html" : req.path);
    if (asset == nullptr) {
      res.status = 404;
      res.set_content("not found\n", "text/plain; charset=utf-8");
      return;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_content(reinterpret_cast<const char*>(asset->data), asset->size, asset->mime_type);
  });
}

DashboardServer::DashboardServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<DashboardServer> DashboardServer::Start(const DashboardOptions& options, std::string* error) {
  if (std::string e = options.Validate(); !e.empty()) {
    *error = "dashboard options: " + e;
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  try {
    impl->follower = std::make_unique<LogFollower>(options.log_path, options.follower);
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
  // First poll before serving, so the page never sees an unopened log.
  bool more = false;
  std::string poll_error;
  impl->follower->Poll(&more, &poll_error);
  if (!poll_error.empty()) spdlog::warn("dashboard: {}", poll_error);
  impl->Routes();
  if (!IsLoopback(options.bind_address)) {
    spdlog::warn("dashboard: binding {} (not loopback): anyone who can reach it can read the trial log",
                 options.bind_address);
  }
  if (options.port == 0) {
    impl->port = impl->http.bind_to_any_port(options.bind_address);
  } else {
    impl->port = impl->http.bind_to_port(options.bind_address, options.port) ? options.port : -1;
  }
  if (impl->port <= 0) {
    *error = "cannot listen on " + options.bind_address + ":" + std::to_string(options.port) +
             " (address in use, or not an address of this machine)";
    return nullptr;
  }
  Impl* raw = impl.get();
  impl->http_thread = std::thread([raw] { raw->http.listen_after_bind(); });
  // stop() before the listen loop has started would be lost: wait for it.
  for (int i = 0; i < 5000 && !impl->http.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  impl->poll_thread = std::thread([raw] { raw->PollLoop(); });
  return std::unique_ptr<DashboardServer>(new DashboardServer(std::move(impl)));
}

DashboardServer::~DashboardServer() { Stop(); }

int DashboardServer::port() const { return impl_->port; }

std::string DashboardServer::url() const {
  const std::string& host = impl_->options.bind_address;
  const bool v6 = host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(impl_->port) + "/";
}

void DashboardServer::Stop() {
  if (impl_->stopping.exchange(true)) return;
  {
    std::lock_guard<std::mutex> lock(impl_->update_mutex);
    impl_->update_cv.notify_all();
  }
  impl_->http.stop();
  if (impl_->http_thread.joinable()) impl_->http_thread.join();
  if (impl_->poll_thread.joinable()) impl_->poll_thread.join();
}

}  // namespace swarm::dashboard
