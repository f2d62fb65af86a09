// Synthetic front-camera frames rendered with OpenCV, for the classifier's
// tests, the calibration's tests and the benchmark (no recorded frames are
// needed): a red e-puck marker at a distance, the blue boundary paper at a
// distance, or neither (white arena, grey clutter, a far-away robot), under
// an illuminance factor with sensor noise that grows as the light falls.
// Geometry: the e-puck camera's 48 deg horizontal field of view on 640 px
// (focal length about 719 px), marker radius 35 mm, boundary paper 50 mm high.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "idl/wire_types.h"

namespace swarm::camera {

enum class SceneKind { kRobot, kBoundary, kEmpty, kClutter, kFarRobot };

struct SceneSpec {
  SceneKind kind = SceneKind::kEmpty;
  double distance_m = 0.2;  // to the marker / the paper (kRobot, kBoundary, kFarRobot)
  double light = 1.0;       // illuminance factor: 1 = lab light (~310 lux), 0.1 = very dark
  double noise_sigma = 3.0; // sensor noise std dev, 8-bit grey levels (before the light factor's gain)
  uint64_t seed = 1;        // position jitter and noise
  int width_px = 640;
  int height_px = 480;
};

// The ground truth class a perfect classifier would answer for the scene
// (kFarRobot and kClutter: kNeither).
wire::CameraClass TruthOf(SceneKind kind);
const char* SceneName(SceneKind kind);

cv::Mat RenderScene(const SceneSpec& spec);

struct LabelledFrame {
  cv::Mat bgr;
  wire::CameraClass truth = wire::CameraClass::kNeither;
  std::string name;  // e.g. "robot d=0.10 light=0.45 seed=3"
};

// A standard test set: robots at 0.05-0.45 m, boundaries at 0.05-0.40 m and
// the three kinds of neither, each at the given light level (noise rising as
// light falls: sigma = 3 / light, capped at 25), `repeats` seeds each.
std::vector<LabelledFrame> StandardSet(double light, int repeats, uint64_t seed);

}  // namespace swarm::camera
