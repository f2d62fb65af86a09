#include "robot_agent/body/board_body_options.h"

#include <opencv2/core.hpp>

#include <stdexcept>

#include "robot_agent/camera/async_camera.h"
#include "robot_agent/camera/camera_config.h"
#include "robot_agent/camera/frame_source.h"

namespace swarm::body {

void CheckBoardBodyOptions(const BodyContext& context, const std::string& bus, const std::string& a_body) {
  for (const auto& [key, value] : context.options) {
    const bool known = (key == bus && value == "fake") || key == bus + "_device" ||
                       (key == "camera" && (value == "off" || value == "fake"));
    if (!known) {
      throw std::invalid_argument("--body-opt " + key + "=" + value + ": not " + a_body + " option (" + bus +
                                  "=fake, " + bus + "_device=PATH, camera=off|fake)");
    }
  }
}

std::unique_ptr<camera::Camera> MakeBoardCamera(const BodyContext& context, bool body_camera_enabled,
                                                OpenCvThreads threads) {
  camera::CameraConfig camera_config;
  if (!context.config_file.empty()) camera_config = camera::LoadCameraConfig(context.config_file);
  if (auto it = context.options.find("camera"); it != context.options.end()) {
    if (it->second == "off") body_camera_enabled = false;
    if (it->second == "fake") camera_config.capture.device = "fake";
  }
  if (!body_camera_enabled || !camera_config.enabled) return nullptr;
  if (threads == OpenCvThreads::kOne) cv::setNumThreads(1);
  return std::make_unique<camera::AsyncCamera>(camera::MakeFrameSource(camera_config.capture), camera_config.classifier,
                                               camera_config.capture.flush_frames);
}

}  // namespace swarm::body
