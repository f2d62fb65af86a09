// MakeEpuckSpiBody: the real hardware wiring (spidev + V4L2 camera) from one
// robot YAML. Kept apart from epuck_spi_body.cpp so that file (and its tests)
// never touch a device.
#include <memory>

#include "robot_agent/body/epuck_spi_body.h"
#include "robot_agent/camera/async_camera.h"
#include "robot_agent/camera/camera_config.h"
#include "robot_agent/camera/frame_source.h"

namespace swarm::body {

std::unique_ptr<Body> MakeEpuckSpiBody(const std::string& robot_yaml) {
  const EpuckSpiConfig config = LoadEpuckSpiConfig(robot_yaml);
  std::unique_ptr<camera::Camera> cam;
  if (config.camera_enabled) {
    const camera::CameraConfig cc = camera::LoadCameraConfig(robot_yaml);
    cam = std::make_unique<camera::AsyncCamera>(std::make_unique<camera::VideoCaptureSource>(cc.capture), cc.classifier,
                                                cc.capture.flush_frames);
  }
  return std::make_unique<EpuckSpiBody>(config, std::make_unique<spi::SpidevDevice>(config.spi), std::move(cam));
}

}  // namespace swarm::body
