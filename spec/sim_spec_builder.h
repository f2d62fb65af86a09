// From a trial spec to the simulator's SimSpec (sim_agents/sim_spec.h), so the
// `sim_agents` executable and the ground station read one spec format with one
// loader.
#pragma once

#include <string>
#include <vector>

#include "spec/trial_spec.h"
#include "sim_agents/sim_spec.h"

namespace swarm::spec {

// Gives every slot without a start pose one: uniform in the arena's free
// space, at least 1 cm clear of walls and 2 cm clear of other robots, yaw
// uniform; deterministic for spec->sim.seed. Throws std::invalid_argument
// ("robots[i].start: ...") when a robot does not fit.
void PlaceRobots(TrialSpec* spec);

// The SimSpec for the slots in `robot_ids` (spec order kept; an id not in the
// spec throws std::invalid_argument). Other slots are not simulated.
// `trial_id` becomes SimSpec::trial_id. Not validated here: call sim::Validate.
sim::SimSpec BuildSimSpec(const TrialSpec& spec, const std::vector<std::string>& robot_ids,
                          const std::string& trial_id);

}  // namespace swarm::spec
