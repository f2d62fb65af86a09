// Vendor selection: the only place that knows which backends were built.
#include "swarm_dds/participant.h"

#include <stdexcept>
#include <string>

#include "swarm_dds/backend.h"

namespace swarm::dds {

Vendor ParseVendor(std::string_view name) {
  if (name == "fastdds") return Vendor::kFastDds;
  if (name == "cyclonedds") return Vendor::kCycloneDds;
  throw std::invalid_argument("unknown DDS vendor '" + std::string(name) +
                              "' (expected fastdds or cyclonedds)");
}

std::string_view VendorName(Vendor vendor) {
  switch (vendor) {
    case Vendor::kFastDds: return "fastdds";
    case Vendor::kCycloneDds: return "cyclonedds";
  }
  return "unknown";
}

std::unique_ptr<Participant> Participant::Create(const ParticipantOptions& options) {
  if (options.domain_id < 0 || options.domain_id > 232) {
    throw std::invalid_argument("ParticipantOptions.domain_id must be in 0..232, got " +
                                std::to_string(options.domain_id));
  }
  switch (options.vendor) {
    case Vendor::kFastDds:
#ifdef SWARM_WITH_FASTDDS
      return detail::CreateFastDdsParticipant(options);
#else
      throw std::runtime_error("swarm_dds was built without Fast DDS (SWARM_WITH_FASTDDS=OFF)");
#endif
    case Vendor::kCycloneDds:
#ifdef SWARM_WITH_CYCLONEDDS
      return detail::CreateCycloneDdsParticipant(options);
#else
      throw std::runtime_error("swarm_dds was built without Cyclone DDS (SWARM_WITH_CYCLONEDDS=OFF)");
#endif
  }
  throw std::invalid_argument("ParticipantOptions.vendor is not a known vendor");
}

}  // namespace swarm::dds
