// Randomized robustness test of the Tracker datagram parser, built with
// -fsanitize=address,undefined (see CMakeLists.txt): N datagrams (default
// 1,000,000), a mix of valid datagrams, mutations of valid ones (bit flips,
// byte overwrites, truncation, extension, lying size and count fields,
// NaN/inf doubles, unterminated names) and pure random bytes. Every datagram
// is copied into an exactly sized heap buffer so an over-read is caught.
// Fails (exit 1) if an invariant breaks; ASan/UBSan abort on memory errors.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "vicon_bridge/tracker_packet.h"

namespace {

using swarm::vicon::DatagramError;
using swarm::vicon::ParsedDatagram;

void PutU16(std::vector<uint8_t>& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v));
  b.push_back(static_cast<uint8_t>(v >> 8));
}
void PutF64(std::vector<uint8_t>& b, double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, 8);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

std::vector<uint8_t> ValidDatagram(std::mt19937_64& rng, int* n_objects) {
  std::uniform_int_distribution<int> count(0, 13);
  std::uniform_real_distribution<double> pos(-5000, 5000), ang(-3.2, 3.2);
  const int n = count(rng);
  std::vector<uint8_t> b;
  const uint32_t frame = static_cast<uint32_t>(rng());
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(frame >> (8 * i)));
  b.push_back(static_cast<uint8_t>(n));
  for (int i = 0; i < n; ++i) {
    b.push_back(0);
    PutU16(b, 72);
    const std::string name = "epuck" + std::to_string(i);
    for (size_t k = 0; k < 24; ++k) b.push_back(k < name.size() ? static_cast<uint8_t>(name[k]) : 0);
    for (int k = 0; k < 3; ++k) PutF64(b, pos(rng));
    for (int k = 0; k < 3; ++k) PutF64(b, ang(rng));
  }
  *n_objects = n;
  return b;
}

void Mutate(std::mt19937_64& rng, std::vector<uint8_t>& b) {
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min(),
                             0.0, -0.0, 1e308};
  const int n_mutations = 1 + static_cast<int>(rng() % 4);
  for (int m = 0; m < n_mutations; ++m) {
    const size_t size = b.size();
    switch (rng() % 8) {
      case 0:  // flip a bit
        if (size) b[rng() % size] ^= static_cast<uint8_t>(1u << (rng() % 8));
        break;
      case 1:  // overwrite a byte
        if (size) b[rng() % size] = static_cast<uint8_t>(rng());
        break;
      case 2:  // truncate
        b.resize(size ? rng() % size : 0);
        break;
      case 3:  // extend with junk
        for (int i = 0, n = static_cast<int>(rng() % 80); i < n; ++i) b.push_back(static_cast<uint8_t>(rng()));
        break;
      case 4:  // lie in the item count
        if (size > 4) b[4] = static_cast<uint8_t>(rng() % 2 ? 255 : rng());
        break;
      case 5:  // lie in an item size field (first item or a random offset)
        if (size > 7) {
          const size_t at = rng() % 2 ? 6 : 5 + 75 * (rng() % 13) + 1;
          const uint16_t v = static_cast<uint16_t>(rng() % 3 == 0 ? 0xffff : rng());
          if (at + 1 < size) {
            b[at] = static_cast<uint8_t>(v);
            b[at + 1] = static_cast<uint8_t>(v >> 8);
          }
        }
        break;
      case 6:  // a special double somewhere in an object
        if (size >= 5 + 75) {
          const size_t obj = rng() % ((size - 5) / 75);
          const size_t at = 5 + 75 * obj + 27 + 8 * (rng() % 6);
          if (at + 8 <= size) {
            const double v = specials[rng() % std::size(specials)];
            std::memcpy(&b[at], &v, 8);
          }
        }
        break;
      case 7:  // fill a name completely (no NUL)
        if (size >= 5 + 75) {
          const size_t obj = rng() % ((size - 5) / 75);
          for (size_t k = 0; k < 24; ++k) b[5 + 75 * obj + 3 + k] = static_cast<uint8_t>('A' + rng() % 26);
        }
        break;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long total = argc > 1 ? std::atol(argv[1]) : 1'000'000;
  std::mt19937_64 rng(20170901);  // fixed seed: reproducible
  // Valid datagrams are copies of 256 pre-built ones (0..13 objects, random
  // values), which keeps the sanitized run to a few seconds.
  std::vector<std::vector<uint8_t>> templates;
  std::vector<int> template_objects;
  for (int t = 0; t < 256; ++t) {
    int n = 0;
    templates.push_back(ValidDatagram(rng, &n));
    template_objects.push_back(n);
  }
  ParsedDatagram out;
  std::vector<uint8_t> bytes;
  long kept_objects = 0, rejected = 0, valid_ok = 0;
  for (long i = 0; i < total; ++i) {
    const int kind = static_cast<int>(i % 10);
    const size_t t = rng() % templates.size();
    const int n_objects = template_objects[t];
    if (kind < 8) {
      bytes = templates[t];
      const uint32_t frame = static_cast<uint32_t>(rng());
      std::memcpy(bytes.data(), &frame, 4);  // little-endian host
      if (kind >= 2) Mutate(rng, bytes);
    } else {
      bytes.resize(rng() % 1100);
      for (auto& x : bytes) x = static_cast<uint8_t>(rng());
    }
    // Exactly sized heap copy: ASan flags a read one past the end.
    std::unique_ptr<uint8_t[]> exact(new uint8_t[bytes.size() ? bytes.size() : 1]);
    if (!bytes.empty()) std::memcpy(exact.get(), bytes.data(), bytes.size());
    swarm::vicon::ParseTrackerDatagram({exact.get(), bytes.size()}, out);

    if (kind < 2) {  // valid datagrams must parse completely
      if (out.error != DatagramError::kNone || static_cast<int>(out.objects.size()) != n_objects) {
        std::fprintf(stderr, "valid datagram %ld not parsed: error=%s objects=%zu/%d\n", i,
                     swarm::vicon::kDatagramErrorNames.Name(out.error), out.objects.size(), n_objects);
        return 1;
      }
      ++valid_ok;
    }
    if (out.error != DatagramError::kNone) {
      ++rejected;
      if (!out.objects.empty()) {
        std::fprintf(stderr, "datagram %ld rejected but kept objects\n", i);
        return 1;
      }
    }
    for (const auto& o : out.objects) {
      bool ok = !o.name.empty() && o.name.size() < swarm::vicon::kObjectNameBytes;
      for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(o.translation_mm[k]) && std::isfinite(o.rotation_rad[k]);
      if (!ok) {
        std::fprintf(stderr, "datagram %ld kept an invalid object\n", i);
        return 1;
      }
      ++kept_objects;
    }
  }
  std::printf("datagrams=%ld valid_ok=%ld rejected=%ld kept_objects=%ld\n", total, valid_ok, rejected, kept_objects);
  return 0;
}
