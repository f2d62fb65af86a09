#include "vicon_bridge/pose_assembler.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "vicon_bridge/rotation.h"

namespace swarm::vicon {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool AllZero(const TrackerObject& o) {
  for (int k = 0; k < 3; ++k) {
    if (o.translation_mm[k] != 0.0 || o.rotation_rad[k] != 0.0) return false;
  }
  return true;
}

}  // namespace

void PoseAssemblerOptions::Validate() const {
  if (!(frame_rate_hz > 0.0) || !std::isfinite(frame_rate_hz) || frame_rate_hz > 10000.0) {
    throw std::invalid_argument("frame_rate_hz: must be in (0, 10000], got " + std::to_string(frame_rate_hz));
  }
}

PoseAssembler::PoseAssembler(const PoseAssemblerOptions& options, SubjectMap subjects)
    : options_(options), subjects_(std::move(subjects)) {
  options_.Validate();
}

int64_t PoseAssembler::FrameTimeNs(uint64_t frame_number) const {
  // long double keeps ns precision for 32-bit frame numbers at any rate.
  return static_cast<int64_t>(std::llround(static_cast<long double>(frame_number) * 1e9L /
                                           static_cast<long double>(options_.frame_rate_hz)));
}

wire::MocapPose PoseAssembler::Occluded(const std::string& subject, uint64_t frame) const {
  wire::MocapPose pose;
  pose.subject = subject;
  pose.frame = frame;
  pose.t_ns = FrameTimeNs(frame);
  pose.x_m = pose.y_m = pose.z_m = kNaN;
  pose.qx = pose.qy = pose.qz = pose.qw = kNaN;
  pose.occluded = true;
  return pose;
}

void PoseAssembler::CloseFrame(std::vector<wire::MocapPose>& out) {
  if (!have_frame_ || !options_.report_absent_as_occluded) return;
  for (const std::string& subject : known_) {
    if (seen_current_.count(subject) == 0) {
      out.push_back(Occluded(subject, current_frame_));
      ++counts_.occluded_absent;
      ++counts_.published;
    }
  }
}

void PoseAssembler::AddObjects(uint64_t frame_number, const std::vector<TrackerObject>& objects,
                               std::vector<wire::MocapPose>& out, const std::vector<bool>* occluded) {
  bool late = false;
  if (!have_frame_ || frame_number > current_frame_ || current_frame_ - frame_number > kFrameResetThreshold) {
    CloseFrame(out);
    have_frame_ = true;
    current_frame_ = frame_number;
    seen_current_.clear();
  } else if (frame_number < current_frame_) {
    late = true;  // reordered datagram: publish its data, but it does not reopen that frame
  }

  for (size_t i = 0; i < objects.size(); ++i) {
    const TrackerObject& object = objects[i];
    std::optional<std::string> subject = subjects_.Map(object.name);
    if (!subject) {
      ++counts_.filtered;
      continue;
    }
    if (late) ++counts_.late_objects;
    const bool is_occluded = (occluded != nullptr && i < occluded->size() && (*occluded)[i]);
    if (is_occluded || AllZero(object)) {
      ++(is_occluded ? counts_.occluded_flagged : counts_.occluded_zero);
      out.push_back(Occluded(*subject, frame_number));
    } else {
      wire::MocapPose& pose = out.emplace_back();
      pose.subject = *subject;
      pose.frame = frame_number;
      pose.t_ns = FrameTimeNs(frame_number);
      pose.x_m = object.translation_mm[0] * 1e-3;
      pose.y_m = object.translation_mm[1] * 1e-3;
      pose.z_m = object.translation_mm[2] * 1e-3;
      const Quaternion q =
          QuaternionFromViconEulerXyz(object.rotation_rad[0], object.rotation_rad[1], object.rotation_rad[2]);
      pose.qx = q.x;
      pose.qy = q.y;
      pose.qz = q.z;
      pose.qw = q.w;
      pose.occluded = false;
    }
    ++counts_.published;
    if (!late) {
      known_.insert(*subject);
      seen_current_.insert(*subject);
    }
  }
}

void PoseAssembler::Flush(std::vector<wire::MocapPose>& out) {
  CloseFrame(out);
  seen_current_.clear();
  have_frame_ = false;
}

}  // namespace swarm::vicon
