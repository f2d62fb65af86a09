#include "robot_agent/camera/camera_config.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "robot_agent/camera/yaml_fields.h"

namespace swarm::camera {

void Validate(const CameraConfig& c) {
  if (c.capture.device.empty()) throw std::invalid_argument("camera.device: empty");
  if (c.capture.width_px < 16 || c.capture.height_px < 16) {
    throw std::invalid_argument("camera.width_px/height_px = " + std::to_string(c.capture.width_px) + "x" +
                                std::to_string(c.capture.height_px) + ": must be >= 16");
  }
  if (c.capture.pixel_format.size() != 4) {
    throw std::invalid_argument("camera.pixel_format = '" + c.capture.pixel_format + "': a 4-character V4L2 code (UYVY, YUYV, RGB3, BGR3, GREY)");
  }
  if (c.capture.buffers < 1 || c.capture.buffers > 8) {
    throw std::invalid_argument("camera.buffers = " + std::to_string(c.capture.buffers) + ": must be in 1..8");
  }
  if (c.capture.read_timeout_ms < 10 || c.capture.read_timeout_ms > 10000) {
    throw std::invalid_argument("camera.read_timeout_ms = " + std::to_string(c.capture.read_timeout_ms) + ": must be in 10..10000");
  }
  if (c.capture.flush_frames < 0 || c.capture.flush_frames > 10) {
    throw std::invalid_argument("camera.flush_frames = " + std::to_string(c.capture.flush_frames) + ": must be in 0..10");
  }
  Validate(c.classifier);
}

namespace {
void ReadRange(const std::string& file, const YAML::Node& camera, const char* key, HsvRange& r) {
  const YAML::Node node = camera[key];
  const std::string path = std::string("camera.") + key;
  yaml::RequireMap(file, node, path);
  yaml::RejectUnknownKeys(file, node, path, {"hue_min_deg", "hue_max_deg", "sat_min_frac", "val_min_frac", "min_area_frac"});
  yaml::Read(file, node, path, "hue_min_deg", r.hue_min_deg);
  yaml::Read(file, node, path, "hue_max_deg", r.hue_max_deg);
  yaml::Read(file, node, path, "sat_min_frac", r.sat_min_frac);
  yaml::Read(file, node, path, "val_min_frac", r.val_min_frac);
  yaml::Read(file, node, path, "min_area_frac", r.min_area_frac);
}
}  // namespace

CameraConfig ParseCameraConfig(const YAML::Node& root, const std::string& file) {
  CameraConfig c;
  if (!root || root.IsNull()) return c;
  if (!root.IsMap()) yaml::Fail(file, root, "<root>", "must be a mapping");
  const YAML::Node camera = root["camera"];
  if (!camera || camera.IsNull()) return c;
  yaml::RequireMap(file, camera, "camera");
  yaml::RejectUnknownKeys(file, camera, "camera",
                          {"enabled", "device", "width_px", "height_px", "pixel_format", "buffers", "read_timeout_ms", "flush_frames", "process_width_px",
                           "open_kernel_px", "robot", "boundary"});
  yaml::Read(file, camera, "camera", "enabled", c.enabled);
  yaml::Read(file, camera, "camera", "device", c.capture.device);
  yaml::Read(file, camera, "camera", "width_px", c.capture.width_px);
  yaml::Read(file, camera, "camera", "height_px", c.capture.height_px);
  yaml::Read(file, camera, "camera", "pixel_format", c.capture.pixel_format);
  yaml::Read(file, camera, "camera", "buffers", c.capture.buffers);
  yaml::Read(file, camera, "camera", "read_timeout_ms", c.capture.read_timeout_ms);
  yaml::Read(file, camera, "camera", "flush_frames", c.capture.flush_frames);
  yaml::Read(file, camera, "camera", "process_width_px", c.classifier.process_width_px);
  yaml::Read(file, camera, "camera", "open_kernel_px", c.classifier.open_kernel_px);
  ReadRange(file, camera, "robot", c.classifier.robot);
  ReadRange(file, camera, "boundary", c.classifier.boundary);
  yaml::ValidateAtKey(file, root, [&] { Validate(c); });  // e.g. "robot.yaml:9: camera.robot.sat_min_frac = 2: ..."
  return c;
}

CameraConfig LoadCameraConfig(const std::string& file) { return ParseCameraConfig(yaml::LoadFile(file), file); }

namespace {
void EmitRange(YAML::Emitter& out, const char* key, const HsvRange& r, const char* comment) {
  out << YAML::Key << key << YAML::Comment(comment) << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "hue_min_deg" << YAML::Value << r.hue_min_deg;
  out << YAML::Key << "hue_max_deg" << YAML::Value << r.hue_max_deg;
  out << YAML::Key << "sat_min_frac" << YAML::Value << r.sat_min_frac;
  out << YAML::Key << "val_min_frac" << YAML::Value << r.val_min_frac;
  out << YAML::Key << "min_area_frac" << YAML::Value << r.min_area_frac;
  out << YAML::EndMap;
}
}  // namespace

std::string CameraConfigYaml(const CameraConfig& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(4);
  out << YAML::BeginMap << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << c.enabled;
  out << YAML::Key << "device" << YAML::Value << c.capture.device;
  out << YAML::Key << "width_px" << YAML::Value << c.capture.width_px;
  out << YAML::Key << "height_px" << YAML::Value << c.capture.height_px;
  out << YAML::Key << "pixel_format" << YAML::Value << c.capture.pixel_format;
  out << YAML::Key << "buffers" << YAML::Value << c.capture.buffers;
  out << YAML::Key << "read_timeout_ms" << YAML::Value << c.capture.read_timeout_ms;
  out << YAML::Key << "flush_frames" << YAML::Value << c.capture.flush_frames;
  out << YAML::Key << "process_width_px" << YAML::Value << c.classifier.process_width_px;
  out << YAML::Key << "open_kernel_px" << YAML::Value << c.classifier.open_kernel_px;
  EmitRange(out, "robot", c.classifier.robot, "red marker");
  EmitRange(out, "boundary", c.classifier.boundary, "blue boundary paper");
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarm::camera
