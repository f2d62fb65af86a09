// The board bodies' factories. Kept apart from the bodies so that they (and
// their tests) never touch a device.
#include "robot_agent/body/board_body_factory.h"

#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>
#include <utility>

#include "robot_agent/body/epuck_spi_body.h"
#include "robot_agent/body/i2c_fake_epuck2.h"
#include "robot_agent/body/pipuck_body.h"
#include "robot_agent/body/spi_fake_dspic.h"
#include "robot_agent/body/spi_spidev.h"
#include "robot_agent/camera/async_camera.h"
#include "robot_agent/camera/camera_config.h"
#include "robot_agent/camera/frame_source.h"

namespace swarm::body {

namespace {

// How a board's camera classifies: OpenCV's own worker threads or one thread.
enum class OpenCvThreads { kDefault, kOne };

// What tells one board body's factory from the other's.
struct BoardBus {
  std::string bus;        // "spi" / "i2c": the options BUS=fake and BUS_device=PATH
  std::string a_body;     // the body with its article, for messages ("an epuck-spi")
  OpenCvThreads threads;  // how its camera classifies
};

// Throws std::invalid_argument naming the first option that is not one of
// the board bodies'.
void CheckBoardBodyOptions(const BodyContext& context, const BoardBus& board) {
  const std::string& bus = board.bus;
  for (const auto& [key, value] : context.options) {
    const bool known = (key == bus && value == "fake") || key == bus + "_device" ||
                       (key == "camera" && (value == "off" || value == "fake"));
    if (!known) {
      throw std::invalid_argument("--body-opt " + key + "=" + value + ": not " + board.a_body + " option (" + bus +
                                  "=fake, " + bus + "_device=PATH, camera=off|fake)");
    }
  }
}

// The camera of the config file's `camera:` section and the camera= option,
// or null when the body's config (`body_camera_enabled`), the camera config
// or camera=off disables it. Throws naming the file and key on a bad config.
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

// A board body `BoardBodyT`: checks the options, loads the config file with
// `load` (all defaults without one), applies BUS_device=PATH to the config's
// `bus_options`.path, makes the camera, then the device (`Fake` for BUS=fake,
// else `Real(bus options)`) and the body.
template <typename BoardBodyT, typename Fake, typename Real, typename Config, typename BusOptions>
std::unique_ptr<Body> MakeBoardBody(const BodyContext& context, const BoardBus& board,
                                    Config (*load)(const std::string& file), BusOptions Config::*bus_options) {
  CheckBoardBodyOptions(context, board);
  Config config;
  if (!context.config_file.empty()) config = load(context.config_file);
  BusOptions& bus = config.*bus_options;
  if (auto it = context.options.find(board.bus + "_device"); it != context.options.end()) bus.path = it->second;
  std::unique_ptr<camera::Camera> cam = MakeBoardCamera(context, config.camera_enabled, board.threads);
  if (context.options.count(board.bus)) return std::make_unique<BoardBodyT>(config, std::make_unique<Fake>(), std::move(cam));
  return std::make_unique<BoardBodyT>(config, std::make_unique<Real>(bus), std::move(cam));
}

}  // namespace

std::unique_ptr<Body> MakeEpuckSpiBody(const BodyContext& context) {
  // One classification thread is enough, and OpenCV's own worker threads
  // would compete with the 10 ms control loop (one core on the e-puck's
  // ARM9); single-threaded is also faster under load (bench/camera_classify.sh).
  return MakeBoardBody<EpuckSpiBody, spi::FakeDspic, spi::SpidevDevice>(
      context, {"spi", "an epuck-spi", OpenCvThreads::kOne}, LoadEpuckSpiConfig, &EpuckSpiConfig::spi);
}

std::unique_ptr<Body> MakePipuckBody(const BodyContext& context) {
  return MakeBoardBody<PipuckBody, i2c::FakeEpuck2, i2c::I2cDevDevice>(
      context, {"i2c", "a pipuck", OpenCvThreads::kDefault}, LoadPipuckConfig, &PipuckConfig::i2c);
}

}  // namespace swarm::body
