#include "robot_agent/camera/color_classifier.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::camera {

namespace {
void InUnit(double v, const std::string& name) {
  if (!(v >= 0.0 && v <= 1.0)) throw std::invalid_argument(name + " = " + std::to_string(v) + ": must be in [0, 1]");
}
void ValidateRange(const HsvRange& r, const std::string& name) {
  for (auto [v, field] : {std::pair{r.hue_min_deg, "hue_min_deg"}, std::pair{r.hue_max_deg, "hue_max_deg"}}) {
    if (!(v >= 0.0 && v < 360.0)) {
      throw std::invalid_argument(name + "." + field + " = " + std::to_string(v) + ": must be in [0, 360)");
    }
  }
  InUnit(r.sat_min_frac, name + ".sat_min_frac");
  InUnit(r.val_min_frac, name + ".val_min_frac");
  InUnit(r.min_area_frac, name + ".min_area_frac");
  if (r.min_area_frac <= 0.0) {
    throw std::invalid_argument(name + ".min_area_frac = 0: must be > 0 (or every frame would match)");
  }
}
// OpenCV's 8-bit HSV: H in [0, 180) (degrees / 2), S and V in [0, 255].
int Hue8(double deg) { return static_cast<int>(std::lround(deg / 2.0)) % 180; }
int Unit8(double frac) { return static_cast<int>(std::lround(frac * 255.0)); }
}  // namespace

void Validate(const ClassifierConfig& config) {
  ValidateRange(config.robot, "camera.robot");
  ValidateRange(config.boundary, "camera.boundary");
  if (config.process_width_px < 16 || config.process_width_px > 4096) {
    throw std::invalid_argument("camera.process_width_px = " + std::to_string(config.process_width_px) +
                                ": must be in 16..4096");
  }
  if (config.open_kernel_px < 1 || config.open_kernel_px > 15) {
    throw std::invalid_argument("camera.open_kernel_px = " + std::to_string(config.open_kernel_px) +
                                ": must be in 1..15");
  }
}

ColorClassifier::ColorClassifier(const ClassifierConfig& config) : config_(config) {
  Validate(config_);
  if (config_.open_kernel_px > 1) {
    kernel_ = cv::getStructuringElement(cv::MORPH_RECT, {config_.open_kernel_px, config_.open_kernel_px});
  }
}

cv::Mat ColorClassifier::Preprocess(const cv::Mat& bgr) const {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("ColorClassifier: frame must be a non-empty 8-bit 3-channel BGR image");
  }
  cv::Mat small;
  if (bgr.cols > config_.process_width_px) {
    const int height = std::max(1, static_cast<int>(std::lround(bgr.rows * double(config_.process_width_px) / bgr.cols)));
    cv::resize(bgr, small, {config_.process_width_px, height}, 0, 0, cv::INTER_AREA);
  } else {
    small = bgr;
  }
  cv::Mat hsv;
  cv::cvtColor(small, hsv, cv::COLOR_BGR2HSV);
  return hsv;
}

double ColorClassifier::MatchFraction(const cv::Mat& hsv, const HsvRange& r) const {
  const int h_lo = Hue8(r.hue_min_deg), h_hi = Hue8(r.hue_max_deg);
  const int s_lo = Unit8(r.sat_min_frac), v_lo = Unit8(r.val_min_frac);
  cv::Mat mask;
  if (h_lo <= h_hi) {
    cv::inRange(hsv, cv::Scalar(h_lo, s_lo, v_lo), cv::Scalar(h_hi, 255, 255), mask);
  } else {  // wraps through hue 0
    cv::Mat upper;
    cv::inRange(hsv, cv::Scalar(h_lo, s_lo, v_lo), cv::Scalar(179, 255, 255), mask);
    cv::inRange(hsv, cv::Scalar(0, s_lo, v_lo), cv::Scalar(h_hi, 255, 255), upper);
    mask |= upper;
  }
  if (!kernel_.empty()) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel_);
  return static_cast<double>(cv::countNonZero(mask)) / static_cast<double>(mask.total());
}

Classification ColorClassifier::Classify(const cv::Mat& bgr) const {
  const cv::Mat hsv = Preprocess(bgr);
  Classification c;
  c.robot_frac = MatchFraction(hsv, config_.robot);
  c.boundary_frac = MatchFraction(hsv, config_.boundary);
  if (c.robot_frac >= config_.robot.min_area_frac) {
    c.camera_class = wire::CameraClass::kRobot;
  } else if (c.boundary_frac >= config_.boundary.min_area_frac) {
    c.camera_class = wire::CameraClass::kBoundary;
  } else {
    c.camera_class = wire::CameraClass::kNeither;
  }
  return c;
}

}  // namespace swarm::camera
