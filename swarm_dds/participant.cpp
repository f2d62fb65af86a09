// Vendor selection: the only place that knows which backends were built.
#include "swarm_dds/participant.h"

#include <spdlog/spdlog.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "swarm_dds/backend.h"

namespace swarm::dds {

Vendor ParseVendor(std::string_view name) { return kVendorNames.ParseOrThrow(name, "DDS vendor"); }

std::string_view VendorName(Vendor vendor) { return kVendorNames.Name(vendor, "unknown"); }

namespace detail {

int64_t ReceiveBufferBytes(int64_t requested) {
  if (requested <= 0) return 0;
  int64_t cap = 0;
  std::ifstream("/proc/sys/net/core/rmem_max") >> cap;
  if (cap <= 0 || requested <= cap) return requested;
  static bool warned = false;  // once per process (benign race: a second warning)
  if (!warned) {
    warned = true;
    // The default request is only a hint (debug: every process asks it); an
    // explicit one is a warning.
    const bool is_default = requested == ParticipantOptions{}.socket_receive_buffer_bytes;
    spdlog::log(is_default ? spdlog::level::debug : spdlog::level::warn,
        "swarm_dds: UDP receive buffer of {} bytes asked, net.core.rmem_max allows {}: using {} (bursts beyond it "
        "are dropped by the kernel; as root: sysctl -w net.core.rmem_max={})",
        requested, cap, cap, requested);
  }
  return cap;
}

}  // namespace detail

std::unique_ptr<Participant> Participant::Create(const ParticipantOptions& options) {
  if (options.domain_id < 0 || options.domain_id > 232) {
    throw std::invalid_argument("ParticipantOptions.domain_id must be in 0..232, got " +
                                std::to_string(options.domain_id));
  }
  if (options.socket_receive_buffer_bytes < 0 || options.socket_receive_buffer_bytes > (int64_t{1} << 30)) {
    throw std::invalid_argument("ParticipantOptions.socket_receive_buffer_bytes must be in 0..2^30, got " +
                                std::to_string(options.socket_receive_buffer_bytes));
  }
  const bool fast = options.vendor == Vendor::kFastDds;
  if (!fast && options.vendor != Vendor::kCycloneDds) {
    throw std::invalid_argument("ParticipantOptions.vendor is not a known vendor");
  }
#ifdef SWARM_WITH_FASTDDS
  if (fast) return detail::CreateFastDdsParticipant(options);
#endif
#ifdef SWARM_WITH_CYCLONEDDS
  if (!fast) return detail::CreateCycloneDdsParticipant(options);
#endif
  throw std::runtime_error(fast ? "swarm_dds was built without Fast DDS (SWARM_WITH_FASTDDS=OFF)"
                                : "swarm_dds was built without Cyclone DDS (SWARM_WITH_CYCLONEDDS=OFF)");
}

}  // namespace swarm::dds
