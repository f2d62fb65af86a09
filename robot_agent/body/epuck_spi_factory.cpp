// MakeEpuckSpiBody: the real hardware wiring (spidev + V4L2 camera) from one
// robot YAML. Kept apart from epuck_spi_body.cpp so that file (and its tests)
// never touch a device.
#include <memory>
#include <stdexcept>

#include "robot_agent/body/board_body_options.h"
#include "robot_agent/body/body_registry.h"
#include "robot_agent/body/epuck_spi_body.h"
#include "robot_agent/body/spi_fake_dspic.h"

namespace swarm::body {

std::unique_ptr<Body> MakeEpuckSpiBody(const BodyContext& context) {
  CheckBoardBodyOptions(context, "spi", "an epuck-spi");
  EpuckSpiConfig config;
  if (!context.config_file.empty()) config = LoadEpuckSpiConfig(context.config_file);
  if (auto it = context.options.find("spi_device"); it != context.options.end()) config.spi.path = it->second;
  // One classification thread is enough, and OpenCV's own worker threads
  // would compete with the 10 ms control loop (one core on the e-puck's
  // ARM9); single-threaded is also faster under load (bench/camera_classify.sh).
  std::unique_ptr<camera::Camera> cam = MakeBoardCamera(context, config.camera_enabled, OpenCvThreads::kOne);
  std::unique_ptr<spi::SpiDevice> device;
  if (context.options.count("spi")) {
    device = std::make_unique<spi::FakeDspic>();
  } else {
    device = std::make_unique<spi::SpidevDevice>(config.spi);
  }
  return std::make_unique<EpuckSpiBody>(config, std::move(device), std::move(cam));
}

}  // namespace swarm::body
