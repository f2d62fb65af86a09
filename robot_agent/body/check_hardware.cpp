#include "robot_agent/body/check_hardware.h"

#include <chrono>
#include <exception>
#include <memory>
#include <thread>

#include "idl/wire_names.h"

namespace swarm::body {

namespace {

constexpr auto kTick = std::chrono::milliseconds(10);

std::string Join(const controller::SensorFrame& f) {
  char buf[160];
  int n = std::snprintf(buf, sizeof buf, "ir=[%u %u %u %u %u %u %u %u]", f.ir[0], f.ir[1], f.ir[2], f.ir[3], f.ir[4],
                        f.ir[5], f.ir[6], f.ir[7]);
  if (f.steps && n > 0) {
    std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ", steps=[%d %d]", (*f.steps)[0], (*f.steps)[1]);
  }
  return buf;
}

// Camera: one request, then poll every tick until the answer or the timeout.
bool CheckCamera(Body& body, std::FILE* out, const CheckHardwareOptions& options) {
  controller::WheelCommand request;
  request.camera_request = true;
  for (int tick = 0; tick < options.camera_timeout_ticks; ++tick) {
    controller::SensorFrame f;
    try {
      f = body.Exchange(tick == 0 ? request : controller::WheelCommand{});
    } catch (const std::exception& e) {
      std::fprintf(out, "camera: not checked: the body failed meanwhile: %s\n", e.what());
      return false;
    }
    if (f.camera != wire::CameraClass::kNone) {
      std::fprintf(out, "camera: ok: answered %s after %d ticks\n", wire::LowerName(f.camera).data(), tick);
      return true;
    }
    std::this_thread::sleep_for(kTick);
  }
  std::fprintf(out, "camera: FAILED: no answer within %d ticks (capture failing or too slow)\n",
               options.camera_timeout_ticks);
  return false;
}

}  // namespace

bool CheckHardware(const std::string& body_name, const BodyContext& context, std::FILE* out,
                   const CheckHardwareOptions& options) {
  std::fprintf(out, "check-hardware body=%s\n", body_name.c_str());
  std::unique_ptr<Body> body;
  try {
    body = BuiltinBodies().Make(body_name, context);
  } catch (const std::exception& e) {
    std::fprintf(out, "body: FAILED: %s\n", e.what());
    return false;
  }
  controller::SensorFrame last;
  int good = 0;
  std::string error;
  for (int i = 0; i < options.exchanges; ++i) {
    try {
      last = body->Exchange(controller::WheelCommand{});
      ++good;
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::this_thread::sleep_for(kTick);
  }
  const bool body_ok = good == options.exchanges;
  if (body_ok) {
    std::fprintf(out, "body: ok: %d exchanges, %s\n", good, Join(last).c_str());
  } else {
    std::fprintf(out, "body: FAILED: %d of %d exchanges good; last error: %s\n", good, options.exchanges, error.c_str());
  }
  bool camera_ok = true;
  if (!body->has_camera()) {
    std::fprintf(out, "camera: none (disabled in the config or by --body-opt camera=off)\n");
  } else if (body_ok) {
    camera_ok = CheckCamera(*body, out, options);
  } else {
    std::fprintf(out, "camera: not checked (the body failed)\n");
  }
  body->Stop();
  return body_ok && camera_ok;
}

}  // namespace swarm::body
