#include "ground_station/report/plot.h"

#include <gtest/gtest.h>

namespace swarm::report {
namespace {

TEST(PlotTest, NiceTicksUseOneTwoFiveSteps) {
  const auto t = NiceTicks({0.0, 600.0}, 6);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 100.0);
  EXPECT_LE(t.back(), 600.0);
  const auto u = NiceTicks({-0.03, 1.53}, 8);
  EXPECT_DOUBLE_EQ(u[1] - u[0], 0.2);
  EXPECT_DOUBLE_EQ(u.front(), 0.0);
  EXPECT_EQ(TickLabel(0.2, 0.2), "0.2");
  EXPECT_EQ(TickLabel(100, 50), "100");
  EXPECT_EQ(TickLabel(0.25, 0.05), "0.25");
}

TEST(PlotTest, EqualAspectKeepsMetresSquare) {
  cv::Mat img = Canvas(800, 600);
  Axes ax(img, cv::Rect(0, 0, 800, 400), {0.0, 1.0}, {0.0, 1.0}, true);
  const cv::Point o = ax.ToPixel(0, 0), x1 = ax.ToPixel(1, 0), y1 = ax.ToPixel(0, 1);
  EXPECT_EQ(x1.x - o.x, o.y - y1.y);  // 1 m is as long on x as on y
  EXPECT_EQ(o.y, 400);                 // y grows upwards
}

TEST(PlotTest, PolylineDrawsInsideThePlotArea) {
  cv::Mat img = Canvas(200, 200);
  Axes ax(img, cv::Rect(50, 50, 100, 100), {0.0, 1.0}, {0.0, 1.0});
  ax.Polyline({{-1.0, 0.5}, {2.0, 0.5}}, colors::kBlack, 1);
  EXPECT_EQ(img.at<cv::Vec3b>(100, 10), cv::Vec3b(255, 255, 255));  // clipped outside
  EXPECT_NE(img.at<cv::Vec3b>(100, 100), cv::Vec3b(255, 255, 255));
}

}  // namespace
}  // namespace swarm::report
