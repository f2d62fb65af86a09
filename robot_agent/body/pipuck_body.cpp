#include "robot_agent/body/pipuck_body.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <stdexcept>

#include "robot_agent/body/board_body_options.h"
#include "robot_agent/body/body_registry.h"
#include "robot_agent/body/i2c_fake_epuck2.h"
#include "robot_agent/camera/yaml_fields.h"

namespace swarm::body {

namespace y = camera::yaml;
constexpr uint16_t kIrMax = 4095;

void Validate(const PipuckConfig& c) {
  i2c::Validate(c.i2c);
  Validate(c.motion);
  Validate(c.fault);
  if (c.sensor_period_ticks < 1 || c.sensor_period_ticks > 100) {
    throw std::invalid_argument("i2c.sensor_period_ticks = " + std::to_string(c.sensor_period_ticks) + ": must be in 1..100");
  }
  if (c.fault.retry_interval_ticks < c.sensor_period_ticks) {
    throw std::invalid_argument("fault.retry_interval_ticks = " + std::to_string(c.fault.retry_interval_ticks) +
                                ": must be >= i2c.sensor_period_ticks (" + std::to_string(c.sensor_period_ticks) +
                                "): probes must not exceed the e-puck2's transaction rate");
  }
}

PipuckConfig ParsePipuckConfig(const YAML::Node& root, const std::string& file) {
  PipuckConfig c;
  c.source = file;
  if (!root || root.IsNull()) return c;
  if (!root.IsMap()) y::Fail(file, root, "<root>", "must be a mapping");
  const YAML::Node bus = root["i2c"];
  y::RequireMap(file, bus, "i2c");
  y::RejectUnknownKeys(file, bus, "i2c", {"device", "address", "timeout_ms", "sensor_period_ticks"});
  y::Read(file, bus, "i2c", "device", c.i2c.path);
  y::Read(file, bus, "i2c", "address", c.i2c.address);
  y::Read(file, bus, "i2c", "timeout_ms", c.i2c.timeout_ms);
  y::Read(file, bus, "i2c", "sensor_period_ticks", c.sensor_period_ticks);
  ReadMotionAndFault(root, file, c.motion, c.fault);
  const YAML::Node cam = root["camera"];
  y::RequireMap(file, cam, "camera");
  y::Read(file, cam, "camera", "enabled", c.camera_enabled);
  try {
    Validate(c);
  } catch (const std::invalid_argument& e) {
    y::RethrowAtKey(file, root, e);
  }
  return c;
}

PipuckConfig LoadPipuckConfig(const std::string& file) { return ParsePipuckConfig(y::LoadFile(file), file); }

PipuckBody::PipuckBody(const PipuckConfig& config, std::unique_ptr<i2c::I2cDevice> device,
                       std::unique_ptr<camera::Camera> camera)
    : config_(config), device_(std::move(device)), camera_(std::move(camera)), fault_("pipuck", config.fault) {
  Validate(config_);
  if (!device_) throw std::invalid_argument("PipuckBody: no I2C device");
}

PipuckBody::~PipuckBody() { Stop(); }

i2c::Sensors PipuckBody::Transact(int16_t left_steps_s, int16_t right_steps_s) {
  i2c::Actuators a;
  a.left_steps_s = left_steps_s;
  a.right_steps_s = right_steps_s;
  i2c::SensorPacket rx{};
  device_->Transfer(i2c::EncodeActuators(a, static_cast<int16_t>(config_.motion.max_command_steps_s)), rx);
  i2c::Sensors s;
  try {
    s = i2c::DecodeSensors(rx);
  } catch (const i2c::I2cError& e) {
    throw i2c::I2cError(device_->name() + ": " + e.what() + " (corrupt or short read)");
  }
  ++readings_.transfers;
  readings_.raw = s;
  readings_.steps = steps_.Update(s.left_steps, s.right_steps);
  ticks_since_transfer_ = 0;
  have_reading_ = true;
  return s;
}

void PipuckBody::EnterFault(const std::string& why) {
  ++readings_.faults;
  const std::string message = fault_.Enter(why);
  Stop();  // the e-puck2 keeps its last speeds: stop it if the bus lets us
  throw std::runtime_error(message);
}

controller::SensorFrame PipuckBody::Frame() {
  controller::SensorFrame frame;
  for (std::size_t i = 0; i < frame.ir.size(); ++i) frame.ir[i] = std::min(readings_.raw.proximity[i], kIrMax);
  frame.steps = readings_.steps;
  if (camera_) {
    if (auto answer = camera_->Poll()) frame.camera = *answer;
  }
  return frame;
}

controller::SensorFrame PipuckBody::Exchange(const controller::WheelCommand& command) {
  if (fault_.faulted()) {
    fault_.Retry<i2c::I2cError>([&] { Transact(0, 0); }, readings_.faults);
    readings_.command = StepCommand{};
    return Frame();
  }
  const StepCommand steps = WheelSpeedsToSteps(command.left_m_s, command.right_m_s, config_.motion);
  if (command.camera_request && camera_) camera_->Request();
  ++ticks_since_transfer_;
  if (!have_reading_ || ticks_since_transfer_ >= config_.sensor_period_ticks) {
    try {
      Transact(steps.left_steps_s, steps.right_steps_s);
    } catch (const i2c::I2cError& e) {
      EnterFault(e.what());
    }
    readings_.command = steps;
  }
  return Frame();
}

void PipuckBody::Stop() noexcept {
  try {
    Transact(0, 0);
    readings_.command = StepCommand{};
  } catch (...) {
    // Must not throw; Exchange() reports the fault.
  }
}

std::unique_ptr<Body> MakePipuckBody(const BodyContext& context) {
  CheckBoardBodyOptions(context, "i2c", "a pipuck");
  PipuckConfig config;
  if (!context.config_file.empty()) config = LoadPipuckConfig(context.config_file);
  if (auto it = context.options.find("i2c_device"); it != context.options.end()) config.i2c.path = it->second;
  std::unique_ptr<camera::Camera> cam = MakeBoardCamera(context, config.camera_enabled, OpenCvThreads::kDefault);
  std::unique_ptr<i2c::I2cDevice> device;
  if (context.options.count("i2c")) {
    device = std::make_unique<i2c::FakeEpuck2>();
  } else {
    device = std::make_unique<i2c::I2cDevDevice>(config.i2c);
  }
  return std::make_unique<PipuckBody>(config, std::move(device), std::move(cam));
}

}  // namespace swarm::body
