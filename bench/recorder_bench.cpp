// recorder_bench: sustained ingest of the ground station's recorder.
//
//   recorder_bench sqlite SAMPLES          LogWriter alone: Telemetry + MocapPose
//                                          rows from 100 sources, as fast as
//                                          two producer threads can queue them
//   recorder_bench dds VENDOR RATE SECONDS 100 DDS publishers (50 Telemetry
//                                          robots, 50 MocapPose subjects) in a
//                                          child process at RATE samples/s in
//                                          total -> Recorder -> LogWriter
//   recorder_bench publish VENDOR RATE SECONDS DOMAIN   (the child)
//
// Prints one key=value line per case; asserts nothing. Loss is split where it
// happens: dds_lost = published - received by the reader callbacks (DDS, best
// effort), log_lost = received - written to SQLite (the recorder).
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "ground_station/log/log_writer.h"
#include "ground_station/recorder/recorder.h"
#include "swarm_dds/participant.h"

namespace {

using namespace swarm;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr int kRobots = 50;
constexpr int kSubjects = 50;
constexpr int kDomain = 97;

std::string Name(const char* prefix, int i) {
  std::string s = prefix;
  s += std::to_string(i);
  return s;
}

wire::Telemetry Telemetry(int robot, uint32_t seq) {
  wire::Telemetry t;
  t.robot_id = Name("r", robot);
  t.trial_id = "bench";
  t.seq = seq;
  t.t_ns = static_cast<int64_t>(seq) * 10'000'000;
  t.pose = {0.001 * seq, 0.002 * seq, 0.1};
  t.fsm_state = wire::FsmState::kMoving;
  t.ir = {10, 20, 30, 40, 50, 60, 70, 80};
  t.tick = seq;
  return t;
}

wire::MocapPose Mocap(int subject, uint64_t frame) {
  wire::MocapPose m;
  m.subject = Name("s", subject);
  m.frame = frame;
  m.t_ns = static_cast<int64_t>(frame) * 10'000'000;
  m.x_m = 0.5;
  m.y_m = 0.25;
  m.z_m = 0.02;
  m.qw = 1.0;
  return m;
}

fs::path TempLog(const char* name) {
  const fs::path dir = fs::temp_directory_path() / (std::string("swarm_recorder_bench_") + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir / "log.db";
}

int Sqlite(int64_t samples) {
  const fs::path path = TempLog("sqlite");
  log::WriterStats stats;
  const auto t0 = Clock::now();
  {
    log::LogWriter writer({path.string()});
    std::vector<std::thread> producers;
    for (int p = 0; p < 2; ++p) {
      producers.emplace_back([&, p] {
        for (int64_t i = p; i < samples; i += 2) {
          const int source = static_cast<int>(i % 100);
          const uint32_t seq = static_cast<uint32_t>(i / 100);
          if (source < kRobots) {
            writer.Append(Telemetry(source, seq), {1, 0});
          } else {
            writer.Append(Mocap(source - kRobots, seq), {1, 0});
          }
        }
      });
    }
    for (auto& t : producers) t.join();
    writer.Flush();
    stats = writer.stats();
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  const int64_t written = stats.telemetry.written + stats.mocap.written;
  std::printf("recorder case=sqlite samples=%lld samples_per_s=%.0f lost=%lld commits=%lld max_queue=%zu db_mb=%.1f\n",
              static_cast<long long>(samples), static_cast<double>(written) / s,
              static_cast<long long>(samples - written), static_cast<long long>(stats.commits), stats.max_queue,
              static_cast<double>(fs::file_size(path)) / 1e6);
  fs::remove_all(path.parent_path());
  return 0;
}

// The child: 100 writers, paced to `rate` samples/s in total.
int Publish(const std::string& vendor, double rate, double seconds, int domain) {
  auto p = dds::Participant::Create({dds::ParseVendor(vendor), domain, "bench-pub", ""});
  std::vector<std::unique_ptr<dds::Writer<wire::Telemetry>>> tw;
  std::vector<std::unique_ptr<dds::Writer<wire::MocapPose>>> mw;
  for (int i = 0; i < kRobots; ++i) tw.push_back(std::make_unique<dds::Writer<wire::Telemetry>>(*p));
  for (int i = 0; i < kSubjects; ++i) mw.push_back(std::make_unique<dds::Writer<wire::MocapPose>>(*p));
  // Wait for the recorder to match every writer.
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  auto matched = [&] {
    for (auto& w : tw) if (w->MatchedReaders() < 1) return false;
    for (auto& w : mw) if (w->MatchedReaders() < 1) return false;
    return true;
  };
  while (!matched() && Clock::now() < match_deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  int64_t sent = 0, failed = 0;
  const auto t0 = Clock::now();
  const int64_t total = static_cast<int64_t>(rate * seconds);
  uint32_t seq = 0;
  while (sent + failed < total) {
    // Paced in 1 ms slices; one sample per writer per round.
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    const int64_t due = std::min(total, static_cast<int64_t>(elapsed * rate));
    if (sent + failed >= due) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    while (sent + failed < due) {
      const int64_t k = sent + failed;
      const int source = static_cast<int>(k % 100);
      if (source == 0) ++seq;
      const bool ok = source < kRobots ? tw[source]->Write(Telemetry(source, seq))
                                       : mw[source - kRobots]->Write(Mocap(source - kRobots, seq));
      ok ? ++sent : ++failed;
    }
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%lld %lld %.3f\n", static_cast<long long>(sent), static_cast<long long>(failed), s);
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the last samples leave
  return 0;
}

int Dds(const char* self, const std::string& vendor, double rate, double seconds) {
  const fs::path path = TempLog("dds");
  log::LogWriter writer({path.string()});
  auto p = dds::Participant::Create({dds::ParseVendor(vendor), kDomain, "bench-gs", ""});
  std::atomic<int64_t> received{0};
  recorder::RecorderObservers obs;
  obs.on_telemetry = [&](const wire::Telemetry&, const dds::SampleInfo&) { ++received; };
  obs.on_mocap = [&](const wire::MocapPose&, const dds::SampleInfo&) { ++received; };
  auto rec = std::make_unique<recorder::Recorder>(*p, &writer, obs);
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) return 1;
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(pipe_fd[1], STDOUT_FILENO);
    ::close(pipe_fd[0]);
    const std::string r = std::to_string(rate), s = std::to_string(seconds), d = std::to_string(kDomain);
    ::execl(self, self, "publish", vendor.c_str(), r.c_str(), s.c_str(), d.c_str(), nullptr);
    ::_exit(127);
  }
  ::close(pipe_fd[1]);
  FILE* in = ::fdopen(pipe_fd[0], "r");
  long long sent = 0, failed = 0;
  double pub_s = 0;
  const int n = std::fscanf(in, "%lld %lld %lf", &sent, &failed, &pub_s);
  std::fclose(in);
  int status = 0;
  ::waitpid(child, &status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  rec.reset();
  writer.Flush();
  const log::WriterStats stats = writer.stats();
  writer.Close();
  if (n != 3) {
    std::printf("recorder case=dds vendor=%s error=publisher_failed\n", vendor.c_str());
    return 1;
  }
  const int64_t written = stats.telemetry.written + stats.mocap.written;
  std::printf(
      "recorder case=dds vendor=%s publishers=100 offered_per_s=%.0f published=%lld write_failed=%lld "
      "samples_per_s=%.0f dds_lost=%lld log_lost=%lld lost=%lld max_queue=%zu\n",
      vendor.c_str(), rate, sent, failed, static_cast<double>(written) / pub_s,
      static_cast<long long>(sent - received.load()), static_cast<long long>(received.load() - written),
      static_cast<long long>(sent - written), stats.max_queue);
  fs::remove_all(path.parent_path());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "sqlite" && argc == 3) return Sqlite(std::atoll(argv[2]));
  if (mode == "dds" && argc == 5) return Dds(argv[0], argv[2], std::atof(argv[3]), std::atof(argv[4]));
  if (mode == "publish" && argc == 6) return Publish(argv[2], std::atof(argv[3]), std::atof(argv[4]), std::atoi(argv[5]));
  std::fprintf(stderr, "usage: recorder_bench sqlite SAMPLES | dds VENDOR RATE SECONDS\n");
  return 2;
}
