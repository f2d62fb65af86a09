// Minimal 2D plotting on an OpenCV canvas for the report's PNG figures:
// axes with "nice" ticks, labels, grid, polylines, markers and a legend.
// Data coordinates are whatever the caller plots (seconds, metres in the
// mocap frame); y grows upwards on the figure.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace swarm::report {

struct Range {
  double lo = 0.0;
  double hi = 1.0;
};

// Tick values at 1, 2 or 5 x 10^k spacing covering `r`, about `target` of them.
std::vector<double> NiceTicks(Range r, int target);
// A tick label without trailing zeros ("0.25", "100", "1.5").
std::string TickLabel(double v, double step);

// Colours (BGR) used across the figures.
namespace colors {
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kRed(40, 40, 220);
const cv::Scalar kBlue(200, 110, 30);
const cv::Scalar kGreen(60, 160, 60);
const cv::Scalar kGrey(150, 150, 150);
// A distinct colour per series index (robots).
cv::Scalar Series(size_t index);
}  // namespace colors

class Axes {
 public:
  // Plots into `area` of `canvas`. With equal_aspect the data ranges are
  // widened so one metre is as long on x as on y.
  Axes(cv::Mat& canvas, cv::Rect area, Range x, Range y, bool equal_aspect = false);

  cv::Point ToPixel(double x, double y) const;
  cv::Rect area() const { return area_; }
  Range x() const { return x_; }
  Range y() const { return y_; }

  // Numeric x tick labels on or off (off for category axes, e.g. bar groups).
  void set_x_tick_labels(bool on) { x_tick_labels_ = on; }
  // Frame, grid, ticks with labels, axis labels and a title above.
  void DrawFrame(const std::string& x_label, const std::string& y_label, const std::string& title);
  void Polyline(const std::vector<cv::Point2d>& data, const cv::Scalar& color, int thickness = 1,
                bool dashed = false);
  void HorizontalLine(double y, const cv::Scalar& color, int thickness = 1, bool dashed = false);
  void VerticalLine(double x, const cv::Scalar& color, int thickness = 1, bool dashed = false);
  void Dot(double x, double y, int radius_px, const cv::Scalar& color, bool filled = true);
  void Cross(double x, double y, int half_px, const cv::Scalar& color, int thickness = 1);
  // Text anchored at a data point, offset in pixels.
  void Label(double x, double y, const std::string& text, const cv::Scalar& color, cv::Point offset_px = {4, -4});
  // Filled rectangle between data corners.
  void Box(double x0, double y0, double x1, double y1, const cv::Scalar& color, bool filled = true);
  // Paints an image (row 0 = top = highest y) over the data rectangle [x0,x1]x[y0,y1].
  void Image(const cv::Mat& bgr, double x0, double y0, double x1, double y1);

 private:
  cv::Mat& canvas_;
  cv::Rect area_;
  Range x_, y_;
  bool x_tick_labels_ = true;
};

// Text helpers on the canvas, pixel coordinates.
void PutText(cv::Mat& canvas, const std::string& text, cv::Point origin, double scale = 0.45,
             const cv::Scalar& color = colors::kBlack, int thickness = 1);
int TextWidth(const std::string& text, double scale = 0.45, int thickness = 1);
// A legend box at top-left pixel `at`: one coloured line sample per entry.
void Legend(cv::Mat& canvas, cv::Point at, const std::vector<std::pair<std::string, cv::Scalar>>& entries);

// A white canvas.
cv::Mat Canvas(int width_px, int height_px);

}  // namespace swarm::report
