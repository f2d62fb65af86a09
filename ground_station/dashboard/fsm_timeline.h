// FsmTimeline: one robot's controller state over trial time, run-length coded,
// and its server-side downsampling into fixed time bins for the page.
//
// Telemetry arrives at up to 100 Hz but the state changes a few times a
// second; storing only the changes keeps a 15-minute, 50-robot trial small.
// Binned() gives, per bin, the state the robot spent most of that bin in, so
// the page draws robots x bins cells however long the trial is.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarm::dashboard {

class FsmTimeline {
 public:
  struct Segment {
    int64_t t_start_ns = 0;  // trial time the state was first seen
    int state = 0;           // index into the model's state name table
  };

  // A telemetry sample: the robot was in `state` at `t_ns`. Older samples
  // than the last one are ignored.
  void Add(int64_t t_ns, int state);

  // `bins` cells covering [t0_ns, t1_ns): the state with the longest time in
  // each cell, -1 where nothing is known (before the first sample or after the
  // last one).
  std::vector<int> Binned(int64_t t0_ns, int64_t t1_ns, int bins) const;

  const std::vector<Segment>& segments() const { return segments_; }
  int64_t last_t_ns() const { return last_t_ns_; }

 private:
  std::vector<Segment> segments_;
  int64_t last_t_ns_ = 0;
};

}  // namespace swarm::dashboard
