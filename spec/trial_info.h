// What is known about one trial: the `trial` row of its log (schema.sql)
// and what the report says about it. The recorder writes it (LogWriter::
// WriteTrial) from the spec it runs; the report reads it back from the log.
// Arena positions are in the mocap (arena) frame, metres.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "idl/wire_types.h"
#include "spec/trial_spec.h"

namespace swarm::spec {

struct TrialInfo {
  std::string trial_id;
  std::string spec_path;  // as given, may be empty
  std::string spec_text;  // the spec's YAML text
  wire::ControllerParams params;
  uint64_t seed = 0;
  std::string dds_vendor;  // the ground station's vendor
  int domain_id = 0;
  // sim.time_factor (0: as fast as possible); nullopt: no sim (NULL). Named
  // after the log's trial.sim_speed column and summary.json's key, whose
  // formats keep the old name.
  std::optional<double> sim_speed;
  double duration_s = 0.0;
  double stop_coverage = 0.0;  // 0: none (NULL)
  Arena arena;
  // Known once the trial ran, read back from its log for the report:
  std::string stop_reason;  // 'duration' | 'coverage' | 'interrupted' | ...
  // Controller parameters as logged (trial_params: name -> value text, IDL
  // order); shown as given, so a log of an older version shows its own.
  std::vector<std::pair<std::string, std::string>> logged_params;
  std::string log_file = "log.db";  // the log, relative to the report directory
};

// The trial `trial_id` of a validated spec.
TrialInfo TrialInfoFromSpec(const TrialSpec& spec, const std::string& trial_id);

}  // namespace swarm::spec
