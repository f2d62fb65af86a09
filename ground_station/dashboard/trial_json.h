// The JSON documents the dashboard page reads, each rendered from a
// TrialModel (see README.md "Endpoints" for every key). Times in s since
// START; positions in m, truth in the mocap frame, odometry in each robot's
// odom frame. `after` arguments are model stamps: only newer items are sent.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "ground_station/dashboard/trial_model.h"

namespace swarm::dashboard {

// /api/trial: the trial row, arena, robot ids and FSM state names.
std::string TrialJson(const TrialModel& m);
// /api/coverage: C(t) points newer than `after`, T95, coverage now.
std::string CoverageJson(const TrialModel& m, uint64_t after);
// /api/coverage_map: each cell's first-covered time, base64 uint16.
std::string CoverageMapJson(const TrialModel& m);
// /api/tracks: decimated truth and odometry paths newer than `after`, of
// `robot` (empty: every robot).
std::string TracksJson(const TrialModel& m, uint64_t after, const std::string& robot);
// /api/robots: the agents table, counters, hand-overs and alignment.
std::string RobotsJson(const TrialModel& m);
// /api/fsm: each robot's FSM state in `bins` bins over [t0_s, t1_s]
// (default: the whole trial so far).
std::string FsmJson(const TrialModel& m, int bins, std::optional<double> t0_s, std::optional<double> t1_s);
// /api/events: the newest `limit` events with id > `after_id` of `robot`
// (empty: every robot), oldest first.
std::string EventsJson(const TrialModel& m, int64_t after_id, int limit, const std::string& robot);
// {"epoch":...,"live":...,"t_end_s":...,"stamps":{...}}: the SSE payload.
std::string UpdateJson(const TrialModel& m, uint64_t epoch);

}  // namespace swarm::dashboard
