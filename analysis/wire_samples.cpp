#include "analysis/wire_samples.h"

#include <cmath>

#include "common/angles.h"

namespace swarm::analysis {

namespace {

// The fields a record and its DDS sample hold under the same name and unit
// (analysis/samples.h, idl/wire_fields.h), copied either way.
#define SWARM_TRUTH_SHARED(F) F(subject) F(frame) F(t_ns) F(x_m) F(y_m) F(z_m) F(occluded)
#define SWARM_ROBOT_SHARED(F) F(robot_id) F(seq) F(t_ns)
#define SWARM_EVENT_SHARED(F) \
  F(kind) F(point_x_m) F(point_y_m) F(obstacle_kind) F(camera_class) F(sensor) F(angle_rad) F(detail)
#define SWARM_COPY(name) to.name = from.name;
template <typename From, typename To>
void CopyTruthFields(const From& from, To& to) {
  SWARM_TRUTH_SHARED(SWARM_COPY)
}
template <typename From, typename To>
void CopyRobotFields(const From& from, To& to) {
  SWARM_ROBOT_SHARED(SWARM_COPY)
}
template <typename From, typename To>
void CopyEventFields(const From& from, To& to) {
  SWARM_EVENT_SHARED(SWARM_COPY)
}
#undef SWARM_COPY
#undef SWARM_EVENT_SHARED
#undef SWARM_ROBOT_SHARED
#undef SWARM_TRUTH_SHARED

// A robot's record (OdomSample, EventSample) with the fields it shares with
// its sample, and the flat pose of the sample's nested one (odom frame).
template <typename Record, typename Sample>
Record RobotRecord(const Sample& w, int64_t recv_ns) {
  Record r;
  CopyRobotFields(w, r);
  r.recv_ns = recv_ns;
  r.x_m = w.pose.x_m;
  r.y_m = w.pose.y_m;
  r.yaw_rad = w.pose.yaw_rad;
  return r;
}

// The other way: a robot's sample from its record.
template <typename Sample, typename Record>
Sample RobotSample(const Record& r, const std::string& trial_id) {
  Sample w;
  CopyRobotFields(r, w);
  w.trial_id = trial_id;
  w.pose = {r.x_m, r.y_m, r.yaw_rad};
  return w;
}

}  // namespace

double YawOf(const wire::MocapPose& m) { return QuaternionYaw(m.qx, m.qy, m.qz, m.qw); }

TruthSample ToTruthSample(const wire::MocapPose& m, int64_t recv_ns) {
  TruthSample t;
  CopyTruthFields(m, t);
  t.recv_ns = recv_ns;
  t.yaw_rad = YawOf(m);
  return t;
}

OdomSample ToOdomSample(const wire::Telemetry& t, int64_t recv_ns) {
  OdomSample o = RobotRecord<OdomSample>(t, recv_ns);
  o.fsm_state = t.fsm_state;
  o.odom_distance_m = t.odom_distance_m;
  return o;
}

EventSample ToEventSample(const wire::RobotEvent& e, int64_t recv_ns) {
  EventSample s = RobotRecord<EventSample>(e, recv_ns);
  CopyEventFields(e, s);
  return s;
}

wire::MocapPose ToMocapPose(const TruthSample& s) {
  wire::MocapPose m;
  CopyTruthFields(s, m);
  m.qz = std::sin(s.yaw_rad / 2);
  m.qw = std::cos(s.yaw_rad / 2);
  return m;
}

wire::Telemetry ToTelemetry(const OdomSample& s, const std::string& trial_id) {
  wire::Telemetry t = RobotSample<wire::Telemetry>(s, trial_id);
  t.fsm_state = s.fsm_state;
  t.odom_distance_m = s.odom_distance_m;
  return t;
}

wire::RobotEvent ToRobotEvent(const EventSample& s, const std::string& trial_id) {
  wire::RobotEvent e = RobotSample<wire::RobotEvent>(s, trial_id);
  CopyEventFields(s, e);
  return e;
}

}  // namespace swarm::analysis
