#include "ground_station/cli/json_lines.h"

#include "ground_station/spec/controller_params_io.h"

namespace swarm::cli {

namespace {

using spec::JsonNumber;
using spec::JsonString;

// Builds {"k":v,...} in field order.
class Obj {
 public:
  Obj& Str(const char* k, const std::string& v) { return Raw(k, JsonString(v)); }
  Obj& Num(const char* k, double v) { return Raw(k, JsonNumber(v)); }
  Obj& Int(const char* k, int64_t v) { return Raw(k, std::to_string(v)); }
  Obj& UInt(const char* k, uint64_t v) { return Raw(k, std::to_string(v)); }
  Obj& Bool(const char* k, bool v) { return Raw(k, v ? "true" : "false"); }
  Obj& Raw(const char* k, const std::string& v) {
    out_ += out_.size() > 1 ? "," : "";
    out_ += JsonString(k);
    out_ += ':';
    out_ += v;
    return *this;
  }
  std::string Done() { return out_ + "}"; }

 private:
  std::string out_ = "{";
};

std::string Pose(const wire::Pose2D& p) {
  return Obj().Num("x_m", p.x_m).Num("y_m", p.y_m).Num("yaw_rad", p.yaw_rad).Done();
}

template <size_t N>
std::string Array(const std::array<uint16_t, N>& a) {
  std::string out = "[";
  for (size_t i = 0; i < N; ++i) {
    if (i) out += ',';
    out += std::to_string(a[i]);
  }
  return out + "]";
}

}  // namespace

std::string ToJson(const wire::TrialCommand& s, int64_t recv_ns) {
  std::string ids = "[";
  for (size_t i = 0; i < s.robot_ids.size(); ++i) {
    if (i) ids += ',';
    ids += JsonString(s.robot_ids[i]);
  }
  ids += "]";
  return Obj()
      .Str("topic", "swarm/trial")
      .Int("recv_ns", recv_ns)
      .Str("trial_id", s.trial_id)
      .Str("action", spec::TrialActionName(s.action))
      .UInt("seq", s.seq)
      .Int("t_ns", s.t_ns)
      .Raw("params", spec::ControllerParamsJson(s.params))
      .Raw("robot_ids", ids)
      .UInt("seed", s.seed)
      .Num("duration_s", s.duration_s)
      .Done();
}

std::string ToJson(const wire::AgentStatus& s, int64_t recv_ns) {
  return Obj()
      .Str("topic", "swarm/status")
      .Int("recv_ns", recv_ns)
      .Str("robot_id", s.robot_id)
      .Str("kind", spec::AgentKindName(s.kind))
      .Str("state", spec::AgentStateName(s.state))
      .Str("trial_id", s.trial_id)
      .Str("dds_vendor", s.dds_vendor)
      .Str("mocap_subject", s.mocap_subject)
      .Str("host", s.host)
      .Int("t_ns", s.t_ns)
      .UInt("overruns", s.overruns)
      .Str("message", s.message)
      .Done();
}

std::string ToJson(const wire::Telemetry& s, int64_t recv_ns) {
  return Obj()
      .Str("topic", "swarm/telemetry")
      .Int("recv_ns", recv_ns)
      .Str("robot_id", s.robot_id)
      .Str("trial_id", s.trial_id)
      .UInt("seq", s.seq)
      .Int("t_ns", s.t_ns)
      .Raw("pose", Pose(s.pose))
      .Str("fsm_state", spec::FsmStateName(s.fsm_state))
      .Raw("ir", Array(s.ir))
      .Num("wheel_left_m_s", s.wheel_left_m_s)
      .Num("wheel_right_m_s", s.wheel_right_m_s)
      .UInt("memory_size", s.memory_size)
      .UInt("memory_robot", s.memory_robot)
      .UInt("memory_boundary", s.memory_boundary)
      .Num("odom_distance_m", s.odom_distance_m)
      .UInt("overruns", s.overruns)
      .UInt("tick", s.tick)
      .Done();
}

std::string ToJson(const wire::RobotEvent& s, int64_t recv_ns) {
  return Obj()
      .Str("topic", "swarm/events")
      .Int("recv_ns", recv_ns)
      .Str("robot_id", s.robot_id)
      .Str("trial_id", s.trial_id)
      .UInt("seq", s.seq)
      .Int("t_ns", s.t_ns)
      .Str("kind", spec::EventKindName(s.kind))
      .Raw("pose", Pose(s.pose))
      .Num("point_x_m", s.point_x_m)
      .Num("point_y_m", s.point_y_m)
      .Str("obstacle_kind", spec::ObstacleKindName(s.obstacle_kind))
      .Str("camera_class", spec::CameraClassName(s.camera_class))
      .Int("sensor", s.sensor)
      .Num("angle_rad", s.angle_rad)
      .UInt("memory_size", s.memory_size)
      .Str("detail", s.detail)
      .Done();
}

std::string ToJson(const wire::MocapPose& s, int64_t recv_ns) {
  return Obj()
      .Str("topic", "mocap/pose")
      .Int("recv_ns", recv_ns)
      .Str("subject", s.subject)
      .UInt("frame", s.frame)
      .Int("t_ns", s.t_ns)
      .Num("x_m", s.x_m)
      .Num("y_m", s.y_m)
      .Num("z_m", s.z_m)
      .Num("qx", s.qx)
      .Num("qy", s.qy)
      .Num("qz", s.qz)
      .Num("qw", s.qw)
      .Bool("occluded", s.occluded)
      .Done();
}

std::string ToJson(const wire::VirtualProximity& s, int64_t recv_ns) {
  return Obj()
      .Str("topic", "sim/virtual_ir")
      .Int("recv_ns", recv_ns)
      .Str("robot_id", s.robot_id)
      .Int("t_ns", s.t_ns)
      .Raw("ir", Array(s.ir))
      .Done();
}

}  // namespace swarm::cli
