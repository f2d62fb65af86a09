// Turns Tracker objects (wire units, one frame possibly over several
// datagrams) into MocapPose samples (SI, quaternion) for mocap/pose.
//
// - Renames / filters subjects with a SubjectMap.
// - Occlusion: the UDP object stream has no occluded flag. Tracker (like the
//   DataStream SDK, which reports occluded segments as zero translation and
//   rotation) sends an all-zero pose for an object it cannot see, and some
//   setups simply leave the object out. Both are published as
//   occluded = true: an all-zero pose at once, an absent subject (seen in an
//   earlier frame) when the next frame number starts. An occluded sample's
//   pose fields are NaN, so it can never pass as a valid pose at the origin.
// - t_ns is the source clock: frame_number * 1e9 / frame_rate_hz (Tracker's
//   frame 0 is its clock's origin). Host receive time is not a MocapPose
//   field: the bridge writes each sample as soon as its datagram is parsed,
//   so the DDS source timestamp readers get (SampleInfo::source_timestamp_ns)
//   is the host receive time plus the parse time (microseconds).
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "idl/wire_types.h"
#include "vicon_bridge/subject_map.h"
#include "vicon_bridge/tracker_packet.h"

namespace swarm::vicon {

struct PoseAssemblerOptions {
  double frame_rate_hz = 100.0;          // Tracker's frame rate: t_ns = frame / rate
  bool report_absent_as_occluded = true; // subject missing from a frame -> occluded sample
  void Validate() const;                 // throws std::invalid_argument naming the field
};

struct AssemblerCounts {
  uint64_t published = 0;        // samples emitted (including occluded)
  uint64_t occluded_zero = 0;    // all-zero poses turned into occluded samples
  uint64_t occluded_absent = 0;  // absent subjects reported as occluded
  uint64_t occluded_flagged = 0; // marked occluded by the source (CSV empty cells)
  uint64_t filtered = 0;         // objects dropped by the subject map
  uint64_t late_objects = 0;     // objects of a frame older than the current one (published anyway)
};

class PoseAssembler {
 public:
  PoseAssembler(const PoseAssemblerOptions& options, SubjectMap subjects);

  // Adds the objects of one datagram (or CSV row) of `frame_number`. Appends
  // the samples to publish to `out`. A new, higher frame number first closes
  // the previous frame (absent subjects -> occluded).
  // `occluded[i]` (optional, CSV) marks object i as occluded regardless of its values.
  void AddObjects(uint64_t frame_number, const std::vector<TrackerObject>& objects,
                  std::vector<wire::MocapPose>& out, const std::vector<bool>* occluded = nullptr);

  // Closes the current frame (at the end of a replay).
  void Flush(std::vector<wire::MocapPose>& out);

  int64_t FrameTimeNs(uint64_t frame_number) const;
  const AssemblerCounts& counts() const { return counts_; }

 private:
  void CloseFrame(std::vector<wire::MocapPose>& out);
  wire::MocapPose Occluded(const std::string& subject, uint64_t frame) const;

  PoseAssemblerOptions options_;
  SubjectMap subjects_;
  bool have_frame_ = false;
  uint64_t current_frame_ = 0;
  std::set<std::string> known_;        // published names seen so far
  std::set<std::string> seen_current_; // published names seen in current_frame_
  AssemblerCounts counts_;
};

}  // namespace swarm::vicon
