// The thesis's colour test on one front-camera frame (§3.2): the e-pucks
// carry a red marker and the arena boundary is lined with blue paper.
//   enough red pixels            -> kRobot    (checked first: a robot in front
//                                              of the wall is a robot)
//   else enough blue pixels      -> kBoundary
//   else                         -> kNeither  (nothing recognisable: far
//                                              away, too dark, or neither)
// Mapping these classes to an obstacle kind is the controller's job
// (thesis: robot or neither -> robot, otherwise boundary).
//
// A pixel is "red" / "blue" if its HSV value is inside the class's range;
// the frame is first shrunk to process_width_px (speed, and averaging of
// sensor noise) and the masks are opened with a small kernel so isolated
// noise pixels of low-lux frames do not count.
#pragma once

#include <opencv2/core.hpp>

#include "idl/wire_types.h"

namespace swarm::camera {

// One colour's acceptance region. Hue in degrees [0, 360); a range with
// hue_min_deg > hue_max_deg wraps through 0 (red: 340 -> 20).
struct HsvRange {
  double hue_min_deg = 0.0;
  double hue_max_deg = 0.0;
  double sat_min_frac = 0.0;   // saturation lower bound, 0..1
  double val_min_frac = 0.0;   // value (brightness) lower bound, 0..1
  double min_area_frac = 0.0;  // share of the frame's pixels that must match, 0..1
  bool operator==(const HsvRange&) const = default;
};

struct ClassifierConfig {
  HsvRange robot{340.0, 20.0, 0.45, 0.25, 0.02};      // red marker
  HsvRange boundary{195.0, 255.0, 0.40, 0.20, 0.08};  // blue paper
  int process_width_px = 160;  // frames are resized to this width first (keeps the aspect)
  int open_kernel_px = 3;      // opening kernel on the masks (1 = no opening)
  bool operator==(const ClassifierConfig&) const = default;
};

// Throws std::invalid_argument naming the field, e.g.
// "camera.robot.sat_min_frac = 1.5: must be in [0, 1]".
void Validate(const ClassifierConfig& config);

struct Classification {
  wire::CameraClass camera_class = wire::CameraClass::kNeither;
  double robot_frac = 0.0;     // share of pixels matching the robot range
  double boundary_frac = 0.0;  // share of pixels matching the boundary range
};

class ColorClassifier {
 public:
  // Throws std::invalid_argument if the config is invalid.
  explicit ColorClassifier(const ClassifierConfig& config);

  // `bgr`: 8-bit, 3 channels (OpenCV's BGR order), any size.
  // Throws std::invalid_argument for an empty or non-8UC3 frame.
  Classification Classify(const cv::Mat& bgr) const;

  // The matching-pixel share of one range on a frame already converted to
  // (shrunk) HSV; used by the calibration to score candidate ranges.
  double MatchFraction(const cv::Mat& hsv_small, const HsvRange& range) const;
  // Shrinks to process_width_px and converts to HSV.
  cv::Mat Preprocess(const cv::Mat& bgr) const;

  const ClassifierConfig& config() const { return config_; }

 private:
  ClassifierConfig config_;
  cv::Mat kernel_;
};

}  // namespace swarm::camera
