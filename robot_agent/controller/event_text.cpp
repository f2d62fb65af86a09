#include "robot_agent/controller/event_text.h"

#include <cstdio>

#include "idl/wire_names.h"

namespace swarm::controller {

std::string EventToText(uint64_t tick, const Event& e) {
  // Print -0.000000 as 0.000000 so a sign of zero cannot break the golden file.
  auto z = [](double v) { return (v > -5e-7 && v < 5e-7) ? 0.0 : v; };
  char buf[384];
  std::snprintf(buf, sizeof buf,
                "tick=%llu %s pose=%.6f,%.6f,%.6f point=%.6f,%.6f obstacle=%s camera=%s sensor=%d angle=%.6f memory=%u",
                static_cast<unsigned long long>(tick), wire::LowerName(e.kind).data(), z(e.pose_odom.x_m),
                z(e.pose_odom.y_m), z(e.pose_odom.yaw_rad), z(e.point_x_m), z(e.point_y_m),
                wire::LowerName(e.obstacle_kind).data(), wire::LowerName(e.camera_class).data(),
                static_cast<int>(e.sensor), z(e.angle_rad), e.memory_size);
  return buf;
}

}  // namespace swarm::controller
