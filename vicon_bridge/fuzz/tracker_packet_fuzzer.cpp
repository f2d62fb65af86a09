// libFuzzer entry point for the Tracker datagram parser.
//   clang: vicon_bridge/fuzz/build_fuzzer.sh && /tmp/vicon_packet_fuzzer -max_len=1100 CORPUS_DIR
// Checks the parser's own invariants beyond "no crash": every kept object has
// a valid name and finite values, and nothing is kept from a rejected datagram.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "vicon_bridge/tracker_packet.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static swarm::vicon::ParsedDatagram out;
  swarm::vicon::ParseTrackerDatagram({data, size}, out);
  if (out.error != swarm::vicon::DatagramError::kNone && !out.objects.empty()) std::abort();
  if (out.objects.size() > out.declared_items) std::abort();
  for (const auto& o : out.objects) {
    if (o.name.empty() || o.name.size() >= swarm::vicon::kObjectNameBytes) std::abort();
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(o.translation_mm[k]) || !std::isfinite(o.rotation_rad[k])) std::abort();
    }
  }
  return 0;
}
