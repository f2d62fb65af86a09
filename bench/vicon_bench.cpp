// ./swarm bench vicon: Tracker datagram parse rate on one core, and the
// sustained UDP -> bridge -> DDS rate for 50 subjects at 200 Hz with loss
// counted end to end (datagrams sent vs MocapPose samples received by a
// reader of the other vendor). Prints one key=value line per case.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/clock.h"
#include "swarm_dds/participant.h"
#include "vicon_bridge/bridge.h"
#include "vicon_bridge/tracker_packet.h"

namespace {

using namespace swarm;
using Clock = std::chrono::steady_clock;

void PutU16(std::vector<uint8_t>& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v));
  b.push_back(static_cast<uint8_t>(v >> 8));
}
void PutU32(std::vector<uint8_t>& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void PutF64(std::vector<uint8_t>& b, double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, 8);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

// Datagrams of one frame: `subjects` objects, at most 13 per datagram (1024 B).
std::vector<std::vector<uint8_t>> FrameDatagrams(uint32_t frame, int subjects) {
  std::vector<std::vector<uint8_t>> out;
  for (int first = 0; first < subjects; first += 13) {
    const int n = std::min(13, subjects - first);
    std::vector<uint8_t> b;
    PutU32(b, frame);
    b.push_back(static_cast<uint8_t>(n));
    for (int i = first; i < first + n; ++i) {
      b.push_back(0);
      PutU16(b, 72);
      char name[24] = {};
      std::snprintf(name, sizeof name, "epuck%02d", i);
      b.insert(b.end(), name, name + 24);
      PutF64(b, 100.0 * i + frame * 0.1);
      PutF64(b, -50.0 * i);
      PutF64(b, 25.0);
      PutF64(b, 0.01);
      PutF64(b, -0.02);
      PutF64(b, 0.001 * frame);
    }
    out.push_back(std::move(b));
  }
  return out;
}

void BenchParse(int objects, double seconds) {
  const auto datagram = FrameDatagrams(1234, objects)[0];
  vicon::ParsedDatagram out;
  uint64_t n = 0;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  volatile uint64_t sink = 0;  // keeps the parse from being optimised away
  while (Clock::now() < end) {
    for (int i = 0; i < 1000; ++i) {
      vicon::ParseTrackerDatagram(datagram, out);
      sink = sink + out.objects.size();
    }
    n += 1000;
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("case=parse objects_per_datagram=%d bytes=%zu datagrams_per_s=%.0f objects_per_s=%.0f ns_per_datagram=%.1f\n",
              objects, datagram.size(), n / elapsed, n * objects / elapsed, elapsed * 1e9 / n);
}

// One function, about 90 lines: the reader's callback, the bridge's thread
// and the sending loop share this measurement's timing state (send times,
// latencies, counters under one mutex) for its whole length; split up, each
// part would take all of it as arguments.
void BenchUdpToDds(dds::Vendor writer_vendor, dds::Vendor reader_vendor, int subjects, double rate_hz,
                   double seconds, int domain) {
  auto join = [&](dds::Vendor vendor) {
    dds::ParticipantOptions options;
    options.vendor = vendor;
    options.domain_id = domain;
    options.name = "vicon_bench";
    return dds::Participant::Create(options);
  };
  auto pub = join(writer_vendor);
  auto sub = join(reader_vendor);

  const uint32_t first_frame = 1000;
  const uint32_t frames = static_cast<uint32_t>(seconds * rate_hz);
  std::vector<int64_t> sent_ns(frames, 0);
  std::mutex mutex;
  uint64_t received = 0, occluded = 0;
  std::vector<int64_t> latencies_ns;
  latencies_ns.reserve(static_cast<size_t>(frames) * subjects);
  dds::ReaderCallbacks<wire::MocapPose> callbacks;
  callbacks.on_sample = [&](const wire::MocapPose& p, const dds::SampleInfo& info) {
    std::lock_guard<std::mutex> lock(mutex);
    ++received;
    if (p.occluded) ++occluded;
    if (p.frame >= first_frame && p.frame < first_frame + frames) {
      latencies_ns.push_back(info.receive_ns - sent_ns[p.frame - first_frame]);
    }
  };
  dds::Reader<wire::MocapPose> reader(*sub, callbacks);
  dds::Writer<wire::MocapPose> writer(*pub);
  const auto wait_end = Clock::now() + std::chrono::seconds(20);
  while ((writer.MatchedReaders() == 0 || reader.MatchedWriters() == 0) && Clock::now() < wait_end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  vicon::UdpBridgeOptions options;
  options.udp.bind_address = "127.0.0.1";
  options.udp.port = 0;
  options.poses.frame_rate_hz = rate_hz;
  options.stats_period_s = 1e9;  // only the final figures
  uint64_t write_failures = 0;
  vicon::UdpBridge bridge(options, {}, [&](const wire::MocapPose& p) {
    if (!writer.Write(p)) ++write_failures;
  });
  std::atomic<bool> stop{false};
  std::thread bridge_thread([&] { while (!stop) bridge.PollOnce(50); });

  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(bridge.port()));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  uint64_t datagrams_sent = 0;
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  for (uint32_t k = 0; k < frames; ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(period * k));
    const auto datagrams = FrameDatagrams(first_frame + k, subjects);
    {
      std::lock_guard<std::mutex> lock(mutex);
      sent_ns[k] = common::RealtimeNowNs();
    }
    for (const auto& d : datagrams) {
      ::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
      ++datagrams_sent;
    }
  }
  const double send_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // drain
  stop = true;
  bridge_thread.join();
  ::close(fd);

  std::lock_guard<std::mutex> lock(mutex);
  const uint64_t expected = static_cast<uint64_t>(frames) * subjects;
  std::sort(latencies_ns.begin(), latencies_ns.end());
  auto pct = [&](double q) {
    return latencies_ns.empty() ? 0.0 : latencies_ns[static_cast<size_t>(q * (latencies_ns.size() - 1))] * 1e-6;
  };
  const auto& t = bridge.stats().totals();
  std::printf("case=udp_to_dds writer=%s reader=%s subjects=%d rate_hz=%.0f seconds=%.2f frames=%u "
              "datagrams_sent=%llu datagrams_received=%llu udp_lost=%llu frame_gaps=%llu poses_expected=%llu "
              "poses_received=%llu poses_lost=%llu loss_pct=%.3f poses_per_s=%.0f write_failures=%llu "
              "latency_p50_ms=%.3f latency_p99_ms=%.3f latency_max_ms=%.3f\n",
              std::string(dds::VendorName(writer_vendor)).c_str(), std::string(dds::VendorName(reader_vendor)).c_str(),
              subjects, rate_hz, send_s, frames, static_cast<unsigned long long>(datagrams_sent),
              static_cast<unsigned long long>(t.datagrams),
              static_cast<unsigned long long>(datagrams_sent - std::min<uint64_t>(datagrams_sent, t.datagrams)),
              static_cast<unsigned long long>(t.frame_gaps), static_cast<unsigned long long>(expected),
              static_cast<unsigned long long>(received),
              static_cast<unsigned long long>(expected - std::min(expected, received)),
              100.0 * static_cast<double>(expected - std::min(expected, received)) / static_cast<double>(expected),
              received / send_s, static_cast<unsigned long long>(write_failures), pct(0.5), pct(0.99), pct(1.0));
}

}  // namespace

// vicon_bench parse [SECONDS]   (run it pinned to one core: taskset -c 0)
// vicon_bench udp [SECONDS]
int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 5.0;
  if (which == "parse" || which == "all") {
    BenchParse(1, std::min(seconds, 2.0));
    BenchParse(13, std::min(seconds, 2.0));
  }
  if (which == "udp" || which == "all") {
    BenchUdpToDds(dds::Vendor::kFastDds, dds::Vendor::kCycloneDds, 50, 200.0, seconds, 119);
    BenchUdpToDds(dds::Vendor::kCycloneDds, dds::Vendor::kFastDds, 50, 200.0, seconds, 118);
    BenchUdpToDds(dds::Vendor::kFastDds, dds::Vendor::kFastDds, 50, 200.0, seconds, 117);
    BenchUdpToDds(dds::Vendor::kCycloneDds, dds::Vendor::kCycloneDds, 50, 200.0, seconds, 116);
  }
  return 0;
}
