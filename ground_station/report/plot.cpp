#include "ground_station/report/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace swarm::report {

std::vector<double> NiceTicks(Range r, int target) {
  std::vector<double> out;
  const double span = r.hi - r.lo;
  if (!(span > 0.0) || !std::isfinite(span) || target < 1) return {r.lo};
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(r.lo / step - 1e-9) * step;
  for (double v = first; v <= r.hi + 1e-9 * step; v += step) out.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return out;
}

std::string TickLabel(double v, double step) {
  int decimals = 0;
  if (step > 0 && step < 1) decimals = std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

namespace colors {
cv::Scalar Series(size_t index) {
  static const cv::Scalar kPalette[] = {
      {180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}, {189, 103, 148},
      {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23},
  };
  return kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
}
}  // namespace colors

cv::Mat Canvas(int width_px, int height_px) { return cv::Mat(height_px, width_px, CV_8UC3, cv::Scalar(255, 255, 255)); }

void PutText(cv::Mat& canvas, const std::string& text, cv::Point origin, double scale, const cv::Scalar& color,
             int thickness) {
  cv::putText(canvas, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, color, thickness, cv::LINE_AA);
}

int TextWidth(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline).width;
}

void Legend(cv::Mat& canvas, cv::Point at, const std::vector<std::pair<std::string, cv::Scalar>>& entries) {
  int width = 0;
  for (const auto& e : entries) width = std::max(width, TextWidth(e.first));
  const int row = 18;
  const cv::Rect box(at.x, at.y, width + 44, row * static_cast<int>(entries.size()) + 8);
  cv::rectangle(canvas, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(canvas, box, colors::kGrey, 1);
  for (size_t i = 0; i < entries.size(); ++i) {
    const int y = at.y + 4 + row * static_cast<int>(i) + row / 2;
    cv::line(canvas, {at.x + 6, y}, {at.x + 30, y}, entries[i].second, 2, cv::LINE_AA);
    PutText(canvas, entries[i].first, {at.x + 36, y + 5});
  }
}

Axes::Axes(cv::Mat& canvas, cv::Rect area, Range x, Range y, bool equal_aspect)
    : canvas_(canvas), area_(area), x_(x), y_(y) {
  if (!(x_.hi > x_.lo)) x_ = {x_.lo - 0.5, x_.lo + 0.5};
  if (!(y_.hi > y_.lo)) y_ = {y_.lo - 0.5, y_.lo + 0.5};
  if (equal_aspect) {
    const double sx = area_.width / (x_.hi - x_.lo);
    const double sy = area_.height / (y_.hi - y_.lo);
    if (sx > sy) {
      const double half = 0.5 * area_.width / sy, mid = 0.5 * (x_.lo + x_.hi);
      x_ = {mid - half, mid + half};
    } else {
      const double half = 0.5 * area_.height / sx, mid = 0.5 * (y_.lo + y_.hi);
      y_ = {mid - half, mid + half};
    }
  }
}

cv::Point Axes::ToPixel(double x, double y) const {
  const double u = area_.x + (x - x_.lo) / (x_.hi - x_.lo) * area_.width;
  const double v = area_.y + area_.height - (y - y_.lo) / (y_.hi - y_.lo) * area_.height;
  return {static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v))};
}

void Axes::DrawFrame(const std::string& x_label, const std::string& y_label, const std::string& title) {
  const auto xt = NiceTicks(x_, std::max(2, area_.width / 90));
  const auto yt = NiceTicks(y_, std::max(2, area_.height / 60));
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    if (!x_tick_labels_) break;
    const cv::Point p = ToPixel(v, y_.lo);
    cv::line(canvas_, {p.x, area_.y}, {p.x, area_.y + area_.height}, colors::kGrid, 1);
    cv::line(canvas_, {p.x, area_.y + area_.height}, {p.x, area_.y + area_.height + 5}, colors::kBlack, 1);
    const std::string s = TickLabel(v, xstep);
    PutText(canvas_, s, {p.x - TextWidth(s) / 2, area_.y + area_.height + 20});
  }
  for (double v : yt) {
    const cv::Point p = ToPixel(x_.lo, v);
    cv::line(canvas_, {area_.x, p.y}, {area_.x + area_.width, p.y}, colors::kGrid, 1);
    cv::line(canvas_, {area_.x - 5, p.y}, {area_.x, p.y}, colors::kBlack, 1);
    const std::string s = TickLabel(v, ystep);
    PutText(canvas_, s, {area_.x - 8 - TextWidth(s), p.y + 5});
  }
  cv::rectangle(canvas_, area_, colors::kBlack, 1);
  PutText(canvas_, x_label, {area_.x + area_.width / 2 - TextWidth(x_label) / 2, area_.y + area_.height + 42});
  // Vertical y label: draw horizontally on a small image and rotate it.
  if (!y_label.empty()) {
    const int w = TextWidth(y_label) + 4;
    cv::Mat label(22, w, CV_8UC3, cv::Scalar(255, 255, 255));
    PutText(label, y_label, {2, 16});
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int x0 = std::max(0, area_.x - 75);
    const int y0 = std::max(0, area_.y + area_.height / 2 - w / 2);
    const cv::Rect dst(x0, y0, rotated.cols, rotated.rows);
    if ((dst & cv::Rect(0, 0, canvas_.cols, canvas_.rows)) == dst) rotated.copyTo(canvas_(dst));
  }
  PutText(canvas_, title, {area_.x, area_.y - 12}, 0.55, colors::kBlack, 1);
}

namespace {
void DashedSegment(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& color, int thickness) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double dash = 8.0, gap = 5.0;
  for (double s = 0.0; s < len; s += dash + gap) {
    const double e = std::min(len, s + dash);
    const cv::Point p(static_cast<int>(a.x + (b.x - a.x) * s / len), static_cast<int>(a.y + (b.y - a.y) * s / len));
    const cv::Point q(static_cast<int>(a.x + (b.x - a.x) * e / len), static_cast<int>(a.y + (b.y - a.y) * e / len));
    cv::line(img, p, q, color, thickness, cv::LINE_AA);
  }
}
}  // namespace

void Axes::Polyline(const std::vector<cv::Point2d>& data, const cv::Scalar& color, int thickness, bool dashed) {
  if (data.size() < 2) return;
  cv::Mat roi = canvas_(area_);
  std::vector<cv::Point> px;
  px.reserve(data.size());
  const cv::Point off(area_.x, area_.y);
  // Drop points closer than ~1.5 px to the last kept one: invisible, and
  // 100 Hz paths would otherwise cost most of the drawing time.
  for (size_t i = 0; i < data.size(); ++i) {
    const cv::Point p = ToPixel(data[i].x, data[i].y) - off;
    if (!px.empty() && i + 1 < data.size()) {
      const cv::Point d = p - px.back();
      if (d.x * d.x + d.y * d.y < 2) continue;
    }
    px.push_back(p);
  }
  if (dashed) {
    for (size_t i = 1; i < px.size(); ++i) DashedSegment(roi, px[i - 1], px[i], color, thickness);
  } else {
    cv::polylines(roi, px, false, color, thickness, cv::LINE_AA);  // clipped to the plot area
  }
}

void Axes::HorizontalLine(double y, const cv::Scalar& color, int thickness, bool dashed) {
  Polyline({{x_.lo, y}, {x_.hi, y}}, color, thickness, dashed);
}

void Axes::VerticalLine(double x, const cv::Scalar& color, int thickness, bool dashed) {
  Polyline({{x, y_.lo}, {x, y_.hi}}, color, thickness, dashed);
}

void Axes::Dot(double x, double y, int radius_px, const cv::Scalar& color, bool filled) {
  cv::circle(canvas_, ToPixel(x, y), radius_px, color, filled ? cv::FILLED : 1, cv::LINE_AA);
}

void Axes::Cross(double x, double y, int half_px, const cv::Scalar& color, int thickness) {
  const cv::Point p = ToPixel(x, y);
  cv::line(canvas_, p + cv::Point(-half_px, -half_px), p + cv::Point(half_px, half_px), color, thickness, cv::LINE_AA);
  cv::line(canvas_, p + cv::Point(-half_px, half_px), p + cv::Point(half_px, -half_px), color, thickness, cv::LINE_AA);
}

void Axes::Label(double x, double y, const std::string& text, const cv::Scalar& color, cv::Point offset_px) {
  PutText(canvas_, text, ToPixel(x, y) + offset_px, 0.45, color);
}

void Axes::Box(double x0, double y0, double x1, double y1, const cv::Scalar& color, bool filled) {
  const cv::Rect r(ToPixel(std::min(x0, x1), std::max(y0, y1)), ToPixel(std::max(x0, x1), std::min(y0, y1)));
  cv::rectangle(canvas_, r & area_, color, filled ? cv::FILLED : 1);
}

void Axes::Image(const cv::Mat& bgr, double x0, double y0, double x1, double y1) {
  const cv::Point tl = ToPixel(x0, y1), br = ToPixel(x1, y0);
  const cv::Rect dst = cv::Rect(tl, br) & cv::Rect(0, 0, canvas_.cols, canvas_.rows);
  if (dst.width <= 0 || dst.height <= 0 || bgr.empty()) return;
  cv::Mat scaled;
  cv::resize(bgr, scaled, cv::Size(br.x - tl.x, br.y - tl.y), 0, 0, cv::INTER_NEAREST);
  const cv::Rect src(dst.x - tl.x, dst.y - tl.y, dst.width, dst.height);
  scaled(src).copyTo(canvas_(dst));
}

}  // namespace swarm::report
