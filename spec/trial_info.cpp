#include "spec/trial_info.h"

namespace swarm::spec {

TrialInfo TrialInfoFromSpec(const TrialSpec& spec, const std::string& trial_id) {
  return TrialInfo{.trial_id = trial_id,
                   .spec_path = spec.source_path,
                   .spec_text = spec.text,
                   .params = spec.controller,
                   .seed = spec.sim.seed,
                   .dds_vendor = spec.dds.vendor,
                   .domain_id = spec.dds.domain,
                   .sim_speed = spec.sim.time_factor >= 0 ? std::optional<double>(spec.sim.time_factor) : std::nullopt,
                   .duration_s = spec.stop.duration_s,
                   .stop_coverage = spec.stop.coverage,
                   .arena = spec.arena};
}

}  // namespace swarm::spec
