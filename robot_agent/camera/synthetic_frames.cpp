#include "robot_agent/camera/synthetic_frames.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace swarm::camera {

namespace {
constexpr double kFocalPx = 719.0;  // 320 px / tan(24 deg)
constexpr double kMarkerRadiusM = 0.035;
constexpr double kPaperHeightM = 0.05;
constexpr double kCameraHeightM = 0.02;
}  // namespace

wire::CameraClass TruthOf(SceneKind kind) {
  switch (kind) {
    case SceneKind::kRobot: return wire::CameraClass::kRobot;
    case SceneKind::kBoundary: return wire::CameraClass::kBoundary;
    default: return wire::CameraClass::kNeither;
  }
}

const char* SceneName(SceneKind kind) {
  switch (kind) {
    case SceneKind::kRobot: return "robot";
    case SceneKind::kBoundary: return "boundary";
    case SceneKind::kEmpty: return "empty";
    case SceneKind::kClutter: return "clutter";
    case SceneKind::kFarRobot: return "far-robot";
  }
  return "?";
}

cv::Mat RenderScene(const SceneSpec& spec) {
  cv::RNG rng(spec.seed * 7919 + 17);
  const int w = spec.width_px, h = spec.height_px;
  const double scale = w / 640.0;  // geometry is defined at 640 px
  const int horizon = h / 2 + static_cast<int>(rng.uniform(-10, 10) * scale);
  // White arena wall above the horizon, light grey floor below.
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(225, 228, 230));
  cv::rectangle(img, {0, horizon}, {w, h}, cv::Scalar(196, 200, 204), cv::FILLED);

  const double jitter_x = rng.uniform(-0.15, 0.15) * w;
  switch (spec.kind) {
    case SceneKind::kRobot:
    case SceneKind::kFarRobot: {
      const double d = spec.kind == SceneKind::kFarRobot ? std::max(spec.distance_m, 1.2) : spec.distance_m;
      const int r = std::max(1, static_cast<int>(kFocalPx * scale * kMarkerRadiusM / d));
      const cv::Point c(static_cast<int>(w / 2 + jitter_x * std::min(1.0, d / 0.2)), horizon);
      // The e-puck body (grey) under its red marker ring.
      cv::circle(img, c + cv::Point(0, r / 3), r, cv::Scalar(70, 70, 70), cv::FILLED, cv::LINE_AA);
      cv::circle(img, c, r, cv::Scalar(30, 30, 200), cv::FILLED, cv::LINE_AA);
      break;
    }
    case SceneKind::kBoundary: {
      // Blue paper from the floor line up to its height, across the frame.
      const int top = horizon - static_cast<int>(kFocalPx * scale * (kPaperHeightM - kCameraHeightM) / spec.distance_m);
      const int bottom = horizon + static_cast<int>(kFocalPx * scale * kCameraHeightM / spec.distance_m);
      cv::rectangle(img, {0, std::max(0, top)}, {w, std::min(h, bottom)}, cv::Scalar(170, 60, 25), cv::FILLED);
      break;
    }
    case SceneKind::kClutter: {
      // Grey and beige boxes, a yellowish cable: colours that are neither red nor blue.
      for (int i = 0; i < 4; ++i) {
        const cv::Point a(rng.uniform(0, w - 60), rng.uniform(0, h - 60));
        const cv::Scalar colours[] = {{120, 120, 120}, {150, 180, 200}, {60, 200, 220}, {90, 140, 90}};
        cv::rectangle(img, a, a + cv::Point(rng.uniform(30, 160), rng.uniform(30, 120)), colours[i], cv::FILLED);
      }
      break;
    }
    case SceneKind::kEmpty:
      break;
  }
  cv::GaussianBlur(img, img, {5, 5}, 1.2);  // lens softness

  // Illuminance: everything darker, and the sensor's gain makes noise
  // relatively larger. Noise is added after the light factor.
  cv::Mat f;
  img.convertTo(f, CV_32FC3, spec.light);
  cv::Mat noise(f.size(), CV_32FC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, spec.noise_sigma);
  f += noise;
  cv::Mat out;
  f.convertTo(out, CV_8UC3);  // saturates to [0, 255]
  return out;
}

std::vector<LabelledFrame> StandardSet(double light, int repeats, uint64_t seed) {
  struct Case { SceneKind kind; double d; };
  const Case cases[] = {
      {SceneKind::kRobot, 0.05}, {SceneKind::kRobot, 0.10}, {SceneKind::kRobot, 0.20},
      {SceneKind::kRobot, 0.30}, {SceneKind::kRobot, 0.45},
      {SceneKind::kBoundary, 0.05}, {SceneKind::kBoundary, 0.10}, {SceneKind::kBoundary, 0.20},
      {SceneKind::kBoundary, 0.40},
      {SceneKind::kEmpty, 0.0}, {SceneKind::kClutter, 0.0}, {SceneKind::kFarRobot, 1.5},
  };
  std::vector<LabelledFrame> out;
  for (int k = 0; k < repeats; ++k) {
    for (const Case& c : cases) {
      SceneSpec spec;
      spec.kind = c.kind;
      spec.distance_m = c.d;
      spec.light = light;
      spec.noise_sigma = std::min(25.0, 3.0 / light);
      spec.seed = seed + 1000 * static_cast<uint64_t>(k) + out.size();
      std::ostringstream name;
      name << SceneName(c.kind) << " d=" << c.d << " light=" << light << " seed=" << spec.seed;
      out.push_back({RenderScene(spec), TruthOf(c.kind), name.str()});
    }
  }
  return out;
}

}  // namespace swarm::camera
