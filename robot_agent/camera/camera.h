// The front camera as the robot body sees it: an asynchronous classifier.
// The controller asks for one classification (WheelCommand.camera_request)
// and gets the answer a few 10 ms ticks later (SensorFrame.camera); the
// capture and the colour classification run off the control loop's thread,
// so a slow camera never stretches a tick. No OpenCV in this header.
#pragma once

#include <optional>

#include "idl/wire_types.h"

namespace swarm::camera {

class Camera {
 public:
  virtual ~Camera() = default;
  // Asks for one classification of a frame captured after this call. A
  // request while another is still being served is merged into it (one
  // answer), so a controller that repeats its request every tick still gets
  // its answer.
  virtual void Request() = 0;
  // The answer to the pending request, exactly once, as soon as it is ready
  // (kRobot, kBoundary or kNeither; kNone if the capture failed); nullopt
  // while none is ready. Never blocks.
  virtual std::optional<wire::CameraClass> Poll() = 0;
};

}  // namespace swarm::camera
