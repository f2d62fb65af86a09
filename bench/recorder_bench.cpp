// recorder_bench: sustained ingest of the ground station's recorder.
//
//   recorder_bench sqlite SAMPLES          LogWriter alone: Telemetry + MocapPose
//                                          rows from 100 sources, as fast as
//                                          two producer threads can queue them
//   recorder_bench dds VENDOR RATE SECONDS [PROCESSES TICK_MS]
//                                          100 DDS publishers (50 Telemetry
//                                          robots, 50 MocapPose subjects) split
//                                          over PROCESSES child processes
//                                          (default 4) at RATE samples/s in
//                                          total -> Recorder -> LogWriter.
//                                          TICK_MS > 0 (default 10): write
//                                          batching, each publisher flushes the
//                                          samples of a tick at its end;
//                                          0: every sample sent on its own
//   recorder_bench publish VENDOR RATE SECONDS DOMAIN FIRST COUNT TICK_MS  (a child)
//
// Prints one key=value line per case; asserts nothing. Loss is split where it
// happens: dds_lost = published - received by the reader callbacks (DDS, best
// effort; dds_lost_at_start of it before the recorder matched a writer),
// log_lost = received - written to SQLite (the recorder). rcvbuf_errors is
// the host's UDP RcvbufErrors counter over the case (datagrams the kernel
// dropped because a socket's receive buffer was full; other processes'
// drops count too). samples_per_s = written / publishing time.
// RECORDER_BENCH_RCVBUF_BYTES sets the recorder participant's UDP receive
// buffer (default: swarm_dds's 4 MiB, clamped to net.core.rmem_max).
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.h"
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
  std::printf(
      "recorder case=sqlite samples=%lld samples_per_s=%.0f lost=%lld commits=%lld max_transaction_ms=%.0f "
      "max_queue=%zu db_mb=%.1f\n",
              static_cast<long long>(samples), static_cast<double>(written) / s,
              static_cast<long long>(samples - written), static_cast<long long>(stats.commits),
              static_cast<double>(stats.max_transaction_ns) / 1e6, stats.max_queue,
              static_cast<double>(fs::file_size(path)) / 1e6);
  fs::remove_all(path.parent_path());
  return 0;
}

// One child: publishers [first, first + count) of the 100 (0-49 Telemetry
// robots, 50-99 MocapPose subjects), paced to `rate` samples/s in total over
// all children. tick_ms = 0: every sample is sent on its own as soon as it is
// due (paced in <= 1 ms slices). tick_ms > 0: write batching; every tick each
// publisher writes the samples due in that tick and flushes them (what a sim
// tick or a mocap frame does), so a datagram carries several samples.
int Publish(const std::string& vendor, double rate, double seconds, int domain, int first, int count, int tick_ms) {
  dds::ParticipantOptions options{dds::ParseVendor(vendor), domain, "bench-pub", ""};
  options.write_batching = tick_ms > 0;
  auto p = dds::Participant::Create(options);
  std::vector<std::unique_ptr<dds::Writer<wire::Telemetry>>> tw(kRobots);
  std::vector<std::unique_ptr<dds::Writer<wire::MocapPose>>> mw(kSubjects);
  std::vector<int> mine;
  for (int source = first; source < first + count; ++source) {
    mine.push_back(source);
    if (source < kRobots) {
      tw[source] = std::make_unique<dds::Writer<wire::Telemetry>>(*p);
    } else {
      mw[source - kRobots] = std::make_unique<dds::Writer<wire::MocapPose>>(*p);
    }
  }
  // Wait for the recorder to match every writer.
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  auto matched = [&] {
    for (auto& w : tw) if (w && w->MatchedReaders() < 1) return false;
    for (auto& w : mw) if (w && w->MatchedReaders() < 1) return false;
    return true;
  };
  while (!matched() && Clock::now() < match_deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // This child's share: `count` of the 100 publishers, each at rate / 100.
  const double my_rate = rate * count / 100.0;
  const int64_t total = static_cast<int64_t>(my_rate * seconds);
  int64_t sent = 0, failed = 0;
  std::vector<uint32_t> seq(100, 0);
  auto write = [&](int source) {
    const uint32_t n = ++seq[source];
    const bool ok = source < kRobots ? tw[source]->Write(Telemetry(source, n))
                                     : mw[source - kRobots]->Write(Mocap(source - kRobots, n));
    ok ? ++sent : ++failed;
  };
  const auto t0 = Clock::now();
  size_t next = 0;  // round robin over `mine`
  while (sent + failed < total) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (tick_ms > 0) {
      // Samples due by the end of this tick, written publisher by publisher.
      const int64_t tick = static_cast<int64_t>(elapsed * 1000.0 / tick_ms) + 1;
      const int64_t due = std::min(total, static_cast<int64_t>(tick * tick_ms * 1e-3 * my_rate));
      const int64_t todo = due - (sent + failed);
      for (size_t i = 0; i < mine.size() && todo > 0; ++i) {
        const int source = mine[i];
        const int64_t share = todo / static_cast<int64_t>(mine.size()) +
                              (static_cast<int64_t>(i) < todo % static_cast<int64_t>(mine.size()) ? 1 : 0);
        for (int64_t k = 0; k < share; ++k) write(source);
        source < kRobots ? tw[source]->Flush() : mw[source - kRobots]->Flush();
      }
      const auto tick_end = t0 + std::chrono::microseconds(tick * tick_ms * 1000);
      std::this_thread::sleep_until(tick_end);
      continue;
    }
    const int64_t due = std::min(total, static_cast<int64_t>(elapsed * my_rate));
    if (sent + failed >= due) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    while (sent + failed < due) {
      write(mine[next]);
      next = (next + 1) % mine.size();
    }
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%lld %lld %.3f\n", static_cast<long long>(sent), static_cast<long long>(failed), s);
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the last samples leave
  return 0;
}

// Kernel UDP receive-buffer drops so far, host-wide (/proc/net/snmp
// Udp RcvbufErrors): other processes' drops count too.
long long RcvbufErrors() {
  std::FILE* f = std::fopen("/proc/net/snmp", "r");
  if (f == nullptr) return -1;
  char line[1024];
  int udp_lines = 0;
  long long value = -1;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::strncmp(line, "Udp:", 4) != 0 || ++udp_lines != 2) continue;
    long long v[6] = {};
    if (std::sscanf(line + 4, "%lld %lld %lld %lld %lld %lld", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5]) == 6) {
      value = v[4];
    }
  }
  std::fclose(f);
  return value;
}

// A `publish` process of this benchmark, its stdout read through `out`.
struct Publisher {
  pid_t pid;
  FILE* out;
};

// `procs` publisher processes sharing the 100 publishers between them; fewer
// (those started before) if a pipe cannot be made.
std::vector<Publisher> StartPublishers(const char* self, const std::string& vendor, double rate, double seconds,
                                       int procs, int tick_ms) {
  std::vector<Publisher> children;
  for (int c = 0; c < procs; ++c) {
    const int first = 100 * c / procs, count = 100 * (c + 1) / procs - first;
    int pipe_fd[2];
    if (::pipe(pipe_fd) != 0) return children;
    const pid_t child = ::fork();
    if (child == 0) {
      ::dup2(pipe_fd[1], STDOUT_FILENO);
      ::close(pipe_fd[0]);
      const std::string r = std::to_string(rate), s = std::to_string(seconds), d = std::to_string(kDomain),
                        f = std::to_string(first), n = std::to_string(count), t = std::to_string(tick_ms);
      ::execl(self, self, "publish", vendor.c_str(), r.c_str(), s.c_str(), d.c_str(), f.c_str(), n.c_str(), t.c_str(),
              nullptr);
      ::_exit(127);
    }
    ::close(pipe_fd[1]);
    children.push_back({child, ::fdopen(pipe_fd[0], "r")});
  }
  return children;
}

int Dds(const char* self, const std::string& vendor, double rate, double seconds, int procs, int tick_ms) {
  const fs::path path = TempLog("dds");
  log::LogWriter writer({path.string()});
  dds::ParticipantOptions options{dds::ParseVendor(vendor), kDomain, "bench-gs", ""};
  // The recorder's UDP receive buffer (above net.core.rmem_max needs root to
  // raise the cap first).
  if (const char* bytes = std::getenv("RECORDER_BENCH_RCVBUF_BYTES")) options.socket_receive_buffer_bytes = std::atoll(bytes);
  auto p = dds::Participant::Create(options);
  std::atomic<int64_t> received{0};
  // First seq / frame seen per source: samples before it were lost while
  // discovery completed (the recorder had not matched that writer yet).
  std::vector<std::atomic<uint32_t>> first_seq(100);
  auto seen = [&](int source, uint64_t seq) {
    ++received;
    uint32_t expected = 0;
    first_seq[source].compare_exchange_strong(expected, static_cast<uint32_t>(seq));
  };
  recorder::RecorderObservers obs;
  obs.on_telemetry = [&](const wire::Telemetry& t, const dds::SampleInfo&) {
    seen(std::atoi(t.robot_id.c_str() + 1), t.seq);
  };
  obs.on_mocap = [&](const wire::MocapPose& m, const dds::SampleInfo&) {
    seen(kRobots + std::atoi(m.subject.c_str() + 1), m.frame);
  };
  auto rec = std::make_unique<recorder::Recorder>(*p, &writer, obs);
  const long long rcvbuf_before = RcvbufErrors();
  std::vector<Publisher> children = StartPublishers(self, vendor, rate, seconds, procs, tick_ms);
  if (children.size() != static_cast<size_t>(procs)) return 1;
  long long sent = 0, failed = 0;
  double pub_s = 0;
  bool ok = true;
  for (Publisher& c : children) {
    long long s = 0, f = 0;
    double t = 0;
    ok = std::fscanf(c.out, "%lld %lld %lf", &s, &f, &t) == 3 && ok;
    std::fclose(c.out);
    swarm::common::WaitChild(c.pid, std::chrono::seconds(30));
    sent += s;
    failed += f;
    pub_s = std::max(pub_s, t);
  }
  // Samples still queued (socket buffers, DDS) are not lost: wait until the
  // recorder has been quiet for 1 s (at most 30 s).
  const auto drain_deadline = Clock::now() + std::chrono::seconds(30);
  for (int64_t last = -1; received.load() != last && Clock::now() < drain_deadline;) {
    last = received.load();
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  rec.reset();
  writer.Flush();
  const log::WriterStats stats = writer.stats();
  writer.Close();
  const long long rcvbuf_errors = RcvbufErrors() - rcvbuf_before;
  if (!ok) {
    std::printf("recorder case=dds vendor=%s error=publisher_failed\n", vendor.c_str());
    return 1;
  }
  const int64_t written = stats.telemetry.written + stats.mocap.written;
  long long lost_at_start = 0;
  for (auto& f : first_seq) lost_at_start += f.load() > 0 ? f.load() - 1 : 0;
  std::printf(
      "recorder case=dds vendor=%s publishers=100 processes=%d batch=%s offered_per_s=%.0f published=%lld "
      "write_failed=%lld samples_per_s=%.0f dds_lost=%lld dds_lost_at_start=%lld log_lost=%lld lost=%lld rcvbuf_errors=%lld "
      "commits=%lld max_transaction_ms=%.0f max_queue=%zu\n",
      vendor.c_str(), procs, tick_ms > 0 ? ("tick" + std::to_string(tick_ms) + "ms").c_str() : "none", rate, sent,
      failed, static_cast<double>(written) / pub_s, static_cast<long long>(sent - received.load()),
      lost_at_start, static_cast<long long>(received.load() - written), static_cast<long long>(sent - written), rcvbuf_errors,
      static_cast<long long>(stats.commits), static_cast<double>(stats.max_transaction_ns) / 1e6, stats.max_queue);
  fs::remove_all(path.parent_path());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "sqlite" && argc == 3) return Sqlite(std::atoll(argv[2]));
  if (mode == "dds" && (argc == 5 || argc == 7)) {
    return Dds(argv[0], argv[2], std::atof(argv[3]), std::atof(argv[4]), argc == 7 ? std::atoi(argv[5]) : 4,
               argc == 7 ? std::atoi(argv[6]) : 10);
  }
  if (mode == "publish" && argc == 9) {
    return Publish(argv[2], std::atof(argv[3]), std::atof(argv[4]), std::atoi(argv[5]), std::atoi(argv[6]),
                   std::atoi(argv[7]), std::atoi(argv[8]));
  }
  std::fprintf(stderr, "usage: recorder_bench sqlite SAMPLES | dds VENDOR RATE SECONDS [PROCESSES TICK_MS]\n");
  return 2;
}
