// What the factories of the two board bodies (`epuck-spi`, `pipuck`) share:
// their --body-opt set and their camera.
//
// Options: BUS=fake (the board's test double), BUS_device=PATH (overrides
// the config's device), camera=off|fake (no camera / the fake V4L2 device
// behind the real capture code), BUS being `spi` or `i2c`.
#pragma once

#include <memory>
#include <string>

#include "robot_agent/body/body_registry.h"
#include "robot_agent/camera/camera.h"

namespace swarm::body {

// Throws std::invalid_argument naming the first option that is not one of the
// above, e.g. "--body-opt x=1: not a pipuck option (i2c=fake, ...)";
// `a_body` is the body with its article ("a pipuck", "an epuck-spi").
void CheckBoardBodyOptions(const BodyContext& context, const std::string& bus, const std::string& a_body);

// How a board's camera classifies: OpenCV's own worker threads or one thread.
enum class OpenCvThreads { kDefault, kOne };

// The camera of the config file's `camera:` section and the camera= option,
// or null when the body's config (`body_camera_enabled`), the camera config
// or camera=off disables it. Throws naming the file and key on a bad config.
std::unique_ptr<camera::Camera> MakeBoardCamera(const BodyContext& context, bool body_camera_enabled,
                                                OpenCvThreads threads);

}  // namespace swarm::body
