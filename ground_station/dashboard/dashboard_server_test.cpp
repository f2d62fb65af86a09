#include "ground_station/dashboard/dashboard_server.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "ground_station/dashboard/dashboard_run_observer.h"
#include "common/json_test_util.h"
#include "ground_station/dashboard/test_temp_log.h"
#include "ground_station/dashboard/synthetic_log.h"

namespace swarm::dashboard {
namespace {

using common::testing::Json;
using common::testing::JsonParser;
using testing::TempSyntheticLog;

// Sends `request` verbatim over TCP (no client-side path normalisation) and
// returns the whole response.
std::string RawRequest(int port, const std::string& request) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return "";
  }
  (void)!write(fd, request.data(), request.size());
  std::string out;
  char buf[4096];
  ssize_t n = 0;
  while ((n = read(fd, buf, sizeof(buf))) > 0) out.append(buf, static_cast<size_t>(n));
  close(fd);
  return out;
}

class DashboardServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    SyntheticLogOptions o = TempSyntheticLog("server_finished", 3, 20.0);
    SyntheticLog log(o);
    log.AdvanceTo(20.0);
    log.Stop();
    log.Close();
    path_ = new std::string(o.path);
  }
  static void TearDownTestSuite() { delete path_; }

  void SetUp() override {
    DashboardOptions options;
    options.log_path = *path_;
    options.port = 0;
    std::string error;
    server_ = DashboardServer::Start(options, &error);
    ASSERT_NE(server_, nullptr) << error;
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    client_->set_read_timeout(10, 0);
  }

  Json GetJson(const std::string& path) {
    auto res = client_->Get(path);
    EXPECT_TRUE(res) << path;
    if (!res) return {};
    EXPECT_EQ(res->status, 200) << path << ": " << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json; charset=utf-8");
    return JsonParser::Parse(res->body);
  }

  static std::string* path_;
  std::unique_ptr<DashboardServer> server_;
  std::unique_ptr<httplib::Client> client_;
};
std::string* DashboardServerTest::path_ = nullptr;

TEST_F(DashboardServerTest, BindsLoopbackByDefault) {
  EXPECT_EQ(DashboardOptions{}.bind_address, "127.0.0.1");
  EXPECT_EQ(server_->url().rfind("http://127.0.0.1:", 0), 0u) << server_->url();
}

TEST_F(DashboardServerTest, ServesThePageAndItsAssets) {
  auto index = client_->Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_NE(index->body.find("/vendor/chart.min.js"), std::string::npos);
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index->get_header_value("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  for (const char* path : {"/index.html", "/app.js", "/style.css", "/vendor/chart.min.js"}) {
    auto res = client_->Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 200) << path;
    EXPECT_GT(res->body.size(), 100u) << path;
  }
  auto chart = client_->Get("/vendor/chart.min.js");
  EXPECT_NE(chart->body.find("Chart"), std::string::npos);
}

TEST_F(DashboardServerTest, EndpointsServeTheLog) {
  const Json trial = GetJson("/api/trial");
  EXPECT_EQ(trial["trial_id"].str, "synthetic");
  EXPECT_FALSE(trial["live"].b);
  EXPECT_NEAR(trial["t_end_s"].num, 20.0, 0.05);
  EXPECT_EQ(trial["robots"].size(), 3u);

  const Json coverage = GetJson("/api/coverage");
  EXPECT_GT(coverage["t_s"].size(), 30u);  // 0.5 s series over 20 s
  EXPECT_EQ(coverage["t_s"].size(), coverage["c"].size());
  EXPECT_NEAR(coverage["c"].arr.back().num, coverage["coverage_now"].num, 1e-4);

  const Json tracks = GetJson("/api/tracks?robot=epuck1");
  ASSERT_EQ(tracks["robots"].size(), 1u);
  const Json& r = tracks["robots"]["epuck1"];
  EXPECT_EQ(r["truth_raw"].num, 2001);           // 100 Hz for 20 s
  EXPECT_LT(r["truth"].size() / 3, 2001u / 4);   // downsampled
  EXPECT_GT(r["odom"].size(), 0u);

  const Json robots = GetJson("/api/robots");
  EXPECT_EQ(robots["robots"].size(), 3u);
  const Json fsm = GetJson("/api/fsm?bins=50&t0_s=0&t1_s=20");
  EXPECT_EQ(fsm["robots"]["epuck2"].size(), 50u);
  const Json events = GetJson("/api/events?limit=5");
  EXPECT_LE(events["events"].size(), 5u);
  const Json map = GetJson("/api/coverage_map");
  EXPECT_EQ(map["cols"].num, 150);
  EXPECT_EQ(map["rows"].num, 100);
}

TEST_F(DashboardServerTest, PathTraversalGets404) {
  for (const char* path : {"/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fetc%2fpasswd",
                           "/app.js/../../../etc/passwd", "/vendor/../../../../etc/passwd", "//etc/passwd",
                           "/%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/index.html%00.txt", "/etc/passwd",
                           "/vendor/", "/CMakeLists.txt", "/web/app.js"}) {
    auto res = client_->Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 404) << path;
    EXPECT_EQ(res->body.find("root:"), std::string::npos) << path;
  }
  // The same without any client-side handling of the path.
  for (const char* target : {"/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/.%2e/.%2e/etc/passwd"}) {
    const std::string response = RawRequest(
        server_->port(), std::string("GET ") + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    EXPECT_EQ(response.rfind("HTTP/1.1 404", 0), 0u) << target << ": " << response.substr(0, 40);
    EXPECT_EQ(response.find("root:"), std::string::npos) << target;
  }
}

TEST_F(DashboardServerTest, BadQueryParametersGet400) {
  for (const char* path :
       {"/api/coverage?after=abc", "/api/coverage?after=-1", "/api/coverage?after=1&after=2",
        "/api/coverage?since=3", "/api/trial?x=1", "/api/tracks?robot=../etc", "/api/tracks?robot=nosuch",
        "/api/tracks?after=1.5", "/api/fsm?bins=0", "/api/fsm?bins=100000", "/api/fsm?t0_s=5&t1_s=1",
        "/api/fsm?t0_s=nan", "/api/events?limit=0", "/api/events?limit=abc", "/api/events?robot=a%20b",
        "/api/coverage_map?t=1", "/api/robots?all=1", "/api/stream?x=1"}) {
    auto res = client_->Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 400) << path << ": " << res->body;
    const Json doc = JsonParser::Parse(res->body);
    EXPECT_FALSE(doc["error"].str.empty()) << path;
  }
  auto unknown = client_->Get("/api/nothing");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
}

TEST_F(DashboardServerTest, IsReadOnly) {
  for (const char* path : {"/api/trial", "/", "/app.js"}) {
    auto post = client_->Post(path, "x", "text/plain");
    ASSERT_TRUE(post);
    EXPECT_EQ(post->status, 405) << path;
    auto del = client_->Delete(path);
    ASSERT_TRUE(del);
    EXPECT_EQ(del->status, 405) << path;
  }
}

TEST(DashboardServer, StartFailsClearly) {
  DashboardOptions options;
  options.log_path = testing::TempLog("server_does_not_exist");
  options.port = 0;
  std::string error;
  EXPECT_EQ(DashboardServer::Start(options, &error), nullptr);
  EXPECT_NE(error.find(options.log_path), std::string::npos) << error;

  options.port = 70000;
  error.clear();
  EXPECT_EQ(DashboardServer::Start(options, &error), nullptr);
  EXPECT_NE(error.find("port"), std::string::npos) << error;
}

TEST(DashboardRunObserver, ServesTheTrialLogOnceItIsOpenedAndSurvivesABusyPort) {
  SyntheticLogOptions o = TempSyntheticLog("server_observer", 1, 2.0);
  SyntheticLog log(o);
  log.AdvanceTo(1.0);

  DashboardRunObserver off({.enabled = false});
  off.OnLogOpened(o.path, "");
  EXPECT_EQ(off.server(), nullptr);

  DashboardRunObserver on({.enabled = true, .port = 0});
  on.OnLogOpened(o.path, "");
  ASSERT_NE(on.server(), nullptr);
  httplib::Client client("127.0.0.1", on.server()->port());
  auto res = client.Get("/api/trial");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_TRUE(JsonParser::Parse(res->body)["live"].b);

  // The same port again: the dashboard is skipped, the trial is not disturbed.
  DashboardRunObserver busy({.enabled = true, .port = on.server()->port()});
  EXPECT_NO_THROW(busy.OnLogOpened(o.path, ""));
  EXPECT_EQ(busy.server(), nullptr);
  on.OnTrialEnded("synthetic", "duration");
}

TEST(DashboardServer, StreamPushesUpdatesAsTheLogGrows) {
  SyntheticLogOptions o = TempSyntheticLog("server_live", 2, 20.0);
  SyntheticLog log(o);
  log.AdvanceTo(2.0);
  DashboardOptions options;
  options.log_path = o.path;
  options.port = 0;
  std::string error;
  auto server = DashboardServer::Start(options, &error);
  ASSERT_NE(server, nullptr) << error;

  std::mutex mutex;
  std::condition_variable cv;
  std::vector<Json> updates;
  std::atomic<bool> done{false};
  std::thread reader([&] {
    httplib::Client client("127.0.0.1", server->port());
    client.set_read_timeout(30, 0);
    std::string buffer;
    client.Get("/api/stream", [&](const char* data, size_t n) {
      buffer.append(data, n);
      size_t end = 0;
      while ((end = buffer.find("\n\n")) != std::string::npos) {
        const std::string message = buffer.substr(0, end);
        buffer.erase(0, end + 2);
        const size_t data_at = message.find("data: ");
        if (message.rfind("event: update", 0) == 0 && data_at != std::string::npos) {
          std::lock_guard<std::mutex> lock(mutex);
          updates.push_back(JsonParser::Parse(message.substr(data_at + 6)));
          cv.notify_all();
        }
      }
      return !done.load();
    });
  });
  // Generous waits: a missing update fails the test, slowness does not measure anything.
  auto wait_for = [&](auto pred) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, std::chrono::seconds(20), [&] { return pred(); });
  };
  auto last_t_end = [&] { return updates.empty() ? -1.0 : updates.back()["t_end_s"].num; };
  const bool first = wait_for([&] { return !updates.empty(); });
  EXPECT_TRUE(first);
  if (first) {
    EXPECT_NEAR(updates.front()["t_end_s"].num, 2.0, 0.05);
    EXPECT_TRUE(updates.front()["live"].b);
    log.AdvanceTo(6.0);
    EXPECT_TRUE(wait_for([&] { return last_t_end() > 5.9; })) << "last t_end_s " << last_t_end();
    log.Stop();
    EXPECT_TRUE(wait_for([&] { return !updates.back()["live"].b; }));
    EXPECT_EQ(updates.back()["epoch"].num, updates.front()["epoch"].num);
  }
  done = true;
  log.AppendMarkerEvent("wake");  // one more update so the reader's callback returns false
  server->Stop();
  reader.join();
}

}  // namespace
}  // namespace swarm::dashboard
