#include "ground_station/report/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <opencv2/imgproc.hpp>

#include "ground_station/report/plot.h"

namespace swarm::report {
namespace {

using analysis::TrialAnalysis;

std::string Fmt(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::vector<cv::Point2d> ArenaOutline(const analysis::ArenaPolygon& arena) {
  std::vector<cv::Point2d> out;
  for (const auto& p : arena.vertices) out.emplace_back(p.x_m, p.y_m);
  if (!out.empty()) out.push_back(out.front());
  return out;
}

void DrawArena(Axes& ax, const analysis::ArenaPolygon& arena) {
  ax.Polyline(ArenaOutline(arena), colors::kBlack, 2);
  for (const auto& hole : arena.holes) {
    std::vector<cv::Point2d> h;
    for (const auto& p : hole) h.emplace_back(p.x_m, p.y_m);
    if (!h.empty()) h.push_back(h.front());
    ax.Polyline(h, colors::kBlack, 2);
  }
}

Range Pad(Range r, double frac) {
  const double pad = std::max(1e-3, frac * (r.hi - r.lo));
  return {r.lo - pad, r.hi + pad};
}

// A map plot of [x] x [y] (m) padded by 3 %, `plot_w_px` wide and as high as
// the equal aspect wants within [250, 900] px.
struct MapFrame {
  Range x, y;
  int plot_w_px = 0;
  int plot_h_px = 0;
};
MapFrame MapFrameFor(Range x, Range y, int plot_w_px) {
  MapFrame f{Pad(x, 0.03), Pad(y, 0.03), plot_w_px, 0};
  f.plot_h_px = std::clamp(static_cast<int>(plot_w_px * (f.y.hi - f.y.lo) / (f.x.hi - f.x.lo)), 250, 900);
  return f;
}

// Coverage map cell colours (BGR).
const cv::Vec3b kOutsideColor(215, 215, 215);
const cv::Vec3b kCoveredColor(245, 200, 150);
const cv::Vec3b kBandColor(200, 225, 240);
const cv::Vec3b kBandCoveredColor(170, 200, 220);

}  // namespace

// Where a robot's track changes hands (a sim stand-in took over): a ring and
// "REAL->SIM" (or "SIM->SIM") at the stand-in's first truth pose.
void MarkHandovers(Axes& ax, const analysis::RobotResult& r) {
  for (size_t i = 1; i < r.segments.size(); ++i) {
    const analysis::SegmentResult& s = r.segments[i];
    if (!s.start_W) continue;
    const char* from = r.segments[i - 1].segment.kind == wire::AgentKind::kSim ? "SIM" : "REAL";
    ax.Dot(s.start_W->x_m, s.start_W->y_m, 8, colors::kBlack, false);
    ax.Label(s.start_W->x_m, s.start_W->y_m, std::string(from) + "->SIM " + Fmt("%.0f s", s.t_start_s), colors::kBlack,
             {10, -10});
  }
}

cv::Mat DrawCoverageCurve(const TrialAnalysis& a, int width_px) {
  const int h = width_px * 11 / 20;
  cv::Mat img = Canvas(width_px, h);
  const double t_end = std::max(1.0, a.duration_s);
  Axes ax(img, cv::Rect(90, 50, width_px - 120, h - 120), {0.0, t_end}, {0.0, 1.0});
  char title[160];
  if (a.t95_s) {
    std::snprintf(title, sizeof title, "Coverage C(t): final %.1f %%, T95 = %.1f s", 100 * a.coverage_final, *a.t95_s);
  } else {
    std::snprintf(title, sizeof title, "Coverage C(t): final %.1f %%, 95 %% not reached%s", 100 * a.coverage_final,
                  a.coverage_levelled_off ? " (levelled off)" : "");
  }
  ax.DrawFrame("time since START (s)", "coverage C (fraction of coverable area)", title);
  ax.HorizontalLine(0.95, colors::kRed, 1, true);
  ax.Label(0.0, 0.95, "95 %", colors::kRed, {6, -6});
  std::vector<cv::Point2d> pts;
  pts.emplace_back(0.0, 0.0);
  for (const auto& p : a.coverage->series()) pts.emplace_back(p.t_s, p.coverage);
  ax.Polyline(pts, colors::kBlue, 2);
  if (a.t95_s) {
    ax.VerticalLine(*a.t95_s, colors::kRed, 1, true);
    ax.Dot(*a.t95_s, 0.95, 5, colors::kRed);
    ax.Label(*a.t95_s, 0.05, "T95 = " + Fmt("%.1f s", *a.t95_s), colors::kRed, {6, 0});
  }
  return img;
}

cv::Mat DrawCoverageMap(const TrialAnalysis& a, int width_px) {
  const analysis::CoverageGrid& g = *a.coverage;
  const Range xr = Pad({a.bounds.x_min_m, a.bounds.x_max_m}, 0.03);
  const Range yr = Pad({a.bounds.y_min_m, a.bounds.y_max_m}, 0.03);
  const int plot_w = width_px - 290;
  const int plot_h = static_cast<int>(plot_w * (yr.hi - yr.lo) / (xr.hi - xr.lo));
  cv::Mat img = Canvas(width_px, std::max(300, plot_h + 120));
  Axes ax(img, cv::Rect(90, 50, plot_w, plot_h), xr, yr, true);
  // Cells: covered light blue, uncovered white, the wall-clearance band
  // (arena, not coverable) hatched beige (darker where a body did pass over
  // it), outside the arena grey. Row 0 of the image is the highest y.
  cv::Mat cells(g.rows(), g.cols(), CV_8UC3);
  for (int j = 0; j < g.rows(); ++j) {
    cv::Vec3b* row = cells.ptr<cv::Vec3b>(g.rows() - 1 - j);
    for (int i = 0; i < g.cols(); ++i) {
      row[i] = !g.InArena(i, j)     ? kOutsideColor
               : !g.Coverable(i, j) ? (g.Covered(i, j) ? kBandCoveredColor : kBandColor)
               : g.Covered(i, j)    ? kCoveredColor
                                    : cv::Vec3b(255, 255, 255);
    }
  }
  ax.Image(cells, g.x0_m(), g.y0_m(), g.x0_m() + g.cols() * g.cell_m(), g.y0_m() + g.rows() * g.cell_m());
  char title[160];
  std::snprintf(title, sizeof title, "Coverage map (mocap frame, %.0f mm cells): %.1f %% of coverable area, %.1f %% of arena",
                1000 * g.cell_m(), 100 * a.coverage_final, 100 * a.coverage_whole_final);
  ax.DrawFrame("x (m)", "y (m)", title);
  DrawArena(ax, a.arena);
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  for (size_t k = 0; k < a.robots.size(); ++k) {
    std::vector<cv::Point2d> path;
    path.reserve(a.robots[k].truth.poses().size());
    for (const auto& p : a.robots[k].truth.poses()) path.emplace_back(p.x_m, p.y_m);
    ax.Polyline(path, colors::Series(k), 1);
    legend.emplace_back(a.robots[k].agent.robot_id + " truth", colors::Series(k));
    MarkHandovers(ax, a.robots[k]);
  }
  size_t misrecognised = 0;
  for (const auto& r : a.robots) {
    for (const auto& c : r.events.collisions) {
      if (!c.judged) continue;
      const bool robot = c.classified == wire::ObstacleKind::kRobot;
      ax.Dot(c.x_m, c.y_m, 4, robot ? colors::kGreen : colors::kRed);
      if (c.misrecognised()) {
        ax.Dot(c.x_m, c.y_m, 7, colors::kBlack, false);
        ++misrecognised;
      }
    }
  }
  const int lx = 90 + plot_w + 15;
  Legend(img, {lx, 50}, legend);
  const int ly = 50 + 18 * static_cast<int>(legend.size()) + 30;
  cv::circle(img, {lx + 10, ly}, 4, colors::kRed, cv::FILLED, cv::LINE_AA);
  PutText(img, "said boundary", {lx + 22, ly + 5});
  cv::circle(img, {lx + 10, ly + 20}, 4, colors::kGreen, cv::FILLED, cv::LINE_AA);
  PutText(img, "said robot", {lx + 22, ly + 25});
  cv::circle(img, {lx + 10, ly + 40}, 7, colors::kBlack, 1, cv::LINE_AA);
  PutText(img, "misrecognised: " + std::to_string(misrecognised), {lx + 22, ly + 45});
  cv::rectangle(img, cv::Rect(lx + 4, ly + 56, 12, 12), cv::Scalar(kCoveredColor), cv::FILLED);
  PutText(img, "covered", {lx + 22, ly + 67});
  cv::rectangle(img, cv::Rect(lx + 4, ly + 76, 12, 12), cv::Scalar(kBandColor), cv::FILLED);
  PutText(img, "wall clearance " + Fmt("%.0f mm", 1000 * g.wall_clearance_m()), {lx + 22, ly + 87});
  PutText(img, "robot's position at", {lx, ly + 115}, 0.4, colors::kGrey);
  PutText(img, "each classified collision", {lx, ly + 130}, 0.4, colors::kGrey);
  return img;
}

cv::Mat DrawRobot(const TrialAnalysis& a, const analysis::RobotResult& r, int width_px) {
  const analysis::RobotAlignment& al = r.alignment;
  Range xr{a.bounds.x_min_m, a.bounds.x_max_m}, yr{a.bounds.y_min_m, a.bounds.y_max_m};
  for (const auto& p : al.aligned) {
    xr = {std::min({xr.lo, p.se2_x_m, p.truth_x_m}), std::max({xr.hi, p.se2_x_m, p.truth_x_m})};
    yr = {std::min({yr.lo, p.se2_y_m, p.truth_y_m}), std::max({yr.hi, p.se2_y_m, p.truth_y_m})};
  }
  const MapFrame frame = MapFrameFor(xr, yr, width_px - 300);
  const int plot_w = frame.plot_w_px;
  cv::Mat img = Canvas(width_px, frame.plot_h_px + 120);
  Axes ax(img, cv::Rect(90, 50, plot_w, frame.plot_h_px), frame.x, frame.y, true);
  ax.DrawFrame("x (m)", "y (m)", r.agent.robot_id + ": truth vs dead reckoning aligned into the arena (mocap frame)");
  DrawArena(ax, a.arena);
  std::vector<cv::Point2d> truth, se2, sim2;
  for (const auto& p : al.aligned) {
    truth.emplace_back(p.truth_x_m, p.truth_y_m);
    se2.emplace_back(p.se2_x_m, p.se2_y_m);
    sim2.emplace_back(p.sim2_x_m, p.sim2_y_m);
  }
  if (al.aligned.empty()) {
    for (const auto& p : r.truth.poses()) truth.emplace_back(p.x_m, p.y_m);
  }
  ax.Polyline(sim2, colors::kBlue, 1);
  ax.Polyline(se2, colors::kRed, 1);
  ax.Polyline(truth, colors::kBlack, 1);
  if (!truth.empty()) ax.Dot(truth.front().x, truth.front().y, 5, colors::kGreen);
  MarkHandovers(ax, r);
  const int lx = 90 + plot_w + 15;
  Legend(img, {lx, 50},
         {{"truth (mocap)", colors::kBlack}, {"odometry, SE(2) fit", colors::kRed}, {"odometry, Sim(2) fit", colors::kBlue}});
  int y = 50 + 3 * 18 + 40;
  auto line = [&](const std::string& s) {
    PutText(img, s, {lx, y});
    y += 20;
  };
  auto opt = [](const char* fmt, const std::optional<double>& v) { return v ? Fmt(fmt, *v) : std::string("n/a"); };
  line(std::string("status: ") + analysis::ToString(al.status));
  if (al.status != analysis::AlignmentStatus::kOk) {
    PutText(img, al.detail.substr(0, 34), {lx, y}, 0.38, colors::kRed);
    y += 20;
  }
  line("pairs: " + std::to_string(al.pairs));
  line("scale s: " + opt("%.3f", al.scale) + " (60 s windows), whole " + opt("%.3f", al.scale_whole));
  line("extent ratio x: " + opt("%.0f %%", al.extent_ratio_x ? std::optional<double>(100 * *al.extent_ratio_x) : std::nullopt));
  line("extent ratio y: " + opt("%.0f %%", al.extent_ratio_y ? std::optional<double>(100 * *al.extent_ratio_y) : std::nullopt));
  line("ATE SE(2): " + opt("%.3f m", al.ate_rmse_m));
  line("ATE Sim(2): " + opt("%.3f m", al.ate_rmse_sim2_m));
  line("drift: " + opt("%.3f m/m", al.drift_per_m));
  line("true path: " + Fmt("%.1f m", al.truth_path_m));
  line("odom path: " + Fmt("%.1f m", al.odom_path_m));
  line("green dot: first pair");
  return img;
}

cv::Mat DrawSelfMap(const analysis::RobotResult& r, double robot_radius_m, int width_px) {
  Range xr{0.0, 0.0}, yr{0.0, 0.0};
  std::vector<cv::Point2d> path;
  path.reserve(r.odom.poses().size());
  for (const auto& p : r.odom.poses()) path.emplace_back(p.x_m, p.y_m);
  auto grow = [&](double x, double y) {
    xr = {std::min(xr.lo, x - robot_radius_m), std::max(xr.hi, x + robot_radius_m)};
    yr = {std::min(yr.lo, y - robot_radius_m), std::max(yr.hi, y + robot_radius_m)};
  };
  for (const cv::Point2d& p : path) grow(p.x, p.y);
  for (const auto& p : r.boundary_points_odom) grow(p.x_m, p.y_m);
  for (const auto& p : r.robot_points_odom) grow(p.x_m, p.y_m);
  const MapFrame frame = MapFrameFor(xr, yr, width_px - 290);
  const int plot_w = frame.plot_w_px;
  cv::Mat img = Canvas(width_px, frame.plot_h_px + 120);
  Axes ax(img, cv::Rect(90, 50, plot_w, frame.plot_h_px), frame.x, frame.y, true);
  ax.DrawFrame("x (m)", "y (m)", r.agent.robot_id + ": self-map, the robot's own dead-reckoned frame (the thesis's maps)");
  // The body's swept band: a line as wide as the body, in pixels of this plot.
  const double px_per_m = plot_w / std::max(1e-9, frame.x.hi - frame.x.lo);
  const int body_px = std::max(1, static_cast<int>(std::lround(2.0 * robot_radius_m * px_per_m)));
  ax.Polyline(path, cv::Scalar(kCoveredColor), body_px);
  ax.Polyline(path, colors::kBlue, 1);
  for (const auto& p : r.boundary_points_odom) ax.Dot(p.x_m, p.y_m, 4, colors::kRed);
  for (const auto& p : r.robot_points_odom) ax.Dot(p.x_m, p.y_m, 4, colors::kGreen);
  if (!path.empty()) ax.Cross(path.front().x, path.front().y, 6, colors::kBlack, 2);
  const int lx = 90 + plot_w + 15;
  Legend(img, {lx, 50}, {{"dead-reckoned path", colors::kBlue}});
  int y = 50 + 18 + 30;
  cv::rectangle(img, cv::Rect(lx + 4, y - 11, 12, 12), cv::Scalar(kCoveredColor), cv::FILLED);
  PutText(img, "swept by the body", {lx + 22, y});
  cv::circle(img, {lx + 10, y + 20}, 4, colors::kRed, cv::FILLED, cv::LINE_AA);
  PutText(img, "boundary points: " + std::to_string(r.boundary_points_odom.size()), {lx + 22, y + 25});
  cv::circle(img, {lx + 10, y + 40}, 4, colors::kGreen, cv::FILLED, cv::LINE_AA);
  PutText(img, "robot points: " + std::to_string(r.robot_points_odom.size()), {lx + 22, y + 45});
  PutText(img, "cross: START (origin)", {lx, y + 70}, 0.4, colors::kGrey);
  const analysis::RobotAlignment& al = r.alignment;
  auto pct = [](const std::optional<double>& v) { return v ? Fmt("%.0f %%", 100 * *v) : std::string("n/a"); };
  PutText(img, "head extent x: " + pct(al.head_extent_ratio_x), {lx, y + 95});
  PutText(img, "head extent y: " + pct(al.head_extent_ratio_y), {lx, y + 115});
  return img;
}

namespace {

// Mean and sample standard deviation of what was added.
struct MeanSd {
  double sum = 0, sum2 = 0;
  int n = 0;
  void Add(double v) { sum += v, sum2 += v * v, ++n; }
  double mean() const { return n ? sum / n : 0.0; }
  double sd() const { return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0.0; }
};

// The robots' error ratios (%) and ATE (m) across robots, and the tops of
// the two panels' y axes.
struct ErrorStats {
  MeanSd ex, ey, sc, ate;
  double top = 150.0;   // %
  double ate_top = 0.05;  // m
};

ErrorStats ErrorStatsOf(const TrialAnalysis& a) {
  ErrorStats s;
  for (const auto& r : a.robots) {
    const auto& al = r.alignment;
    if (al.extent_ratio_x) s.ex.Add(100 * *al.extent_ratio_x);
    if (al.extent_ratio_y) s.ey.Add(100 * *al.extent_ratio_y);
    if (al.scale) s.sc.Add(100 * *al.scale);
    if (al.ate_rmse_m) s.ate.Add(*al.ate_rmse_m);
    for (const auto& v : {al.extent_ratio_x, al.extent_ratio_y, al.scale}) {
      if (v) s.top = std::max(s.top, 100 * *v);
    }
    if (al.ate_rmse_m) s.ate_top = std::max(s.ate_top, *al.ate_rmse_m);
  }
  s.top = std::max({s.top, s.ex.mean() + s.ex.sd(), s.ey.mean() + s.ey.sd(), s.sc.mean() + s.sc.sd()});
  s.ate_top = std::max(s.ate_top, s.ate.mean() + s.ate.sd());
  return s;
}

// Bar `slot` of `slots` in group g (one group a robot, the last the mean).
void Bar(Axes& axes, double g, int slot, int slots, const std::optional<double>& v, const cv::Scalar& color) {
  if (!v) return;
  const double w = 0.8 / slots;
  const double x0 = g + 0.1 + slot * w;
  axes.Box(x0, 0.0, x0 + w * 0.9, *v, color);
}

// mean +/- sd at x.
void Whisker(cv::Mat& img, Axes& axes, double x, double mean, double sd) {
  const cv::Point p0 = axes.ToPixel(x, mean - sd), p1 = axes.ToPixel(x, mean + sd);
  cv::line(img, p0, p1, colors::kBlack, 1, cv::LINE_AA);
  cv::line(img, p0 + cv::Point(-5, 0), p0 + cv::Point(5, 0), colors::kBlack, 1);
  cv::line(img, p1 + cv::Point(-5, 0), p1 + cv::Point(5, 0), colors::kBlack, 1);
}

void GroupLabel(cv::Mat& img, Axes& axes, double g, const std::string& s) {
  const cv::Point p = axes.ToPixel(g + 0.5, axes.y().lo);
  PutText(img, s, {p.x - TextWidth(s, 0.42) / 2, p.y + 20}, 0.42);
}

std::optional<double> Percent(const std::optional<double>& v) {
  return v ? std::optional<double>(100 * *v) : std::nullopt;
}

// Top panel: extent ratios and scale in percent (Table 4-3).
void DrawRatioPanel(cv::Mat& img, const TrialAnalysis& a, const ErrorStats& st, cv::Rect area, int legend_x) {
  const size_t n = a.robots.size();
  const double groups = static_cast<double>(n + 1);  // robots + mean
  Axes ax(img, area, {0.0, groups}, {0.0, st.top * 1.1});
  ax.set_x_tick_labels(false);
  ax.DrawFrame("", "error ratio (%)", "Self-scale error per robot (thesis Table 4-3); 100 % = no error");
  ax.HorizontalLine(100.0, colors::kBlack, 1, true);
  const cv::Scalar cx = colors::Series(0), cy = colors::Series(1), cs = colors::Series(2);
  for (size_t k = 0; k < n; ++k) {
    const auto& al = a.robots[k].alignment;
    const double g = static_cast<double>(k);
    Bar(ax, g, 0, 3, Percent(al.extent_ratio_x), cx);
    Bar(ax, g, 1, 3, Percent(al.extent_ratio_y), cy);
    Bar(ax, g, 2, 3, Percent(al.scale), cs);
    GroupLabel(img, ax, g, a.robots[k].agent.robot_id);
  }
  const double gm = static_cast<double>(n);
  const double w3 = 0.8 / 3;
  if (st.ex.n) Bar(ax, gm, 0, 3, st.ex.mean(), cx), Whisker(img, ax, gm + 0.1 + 0.45 * w3, st.ex.mean(), st.ex.sd());
  if (st.ey.n) Bar(ax, gm, 1, 3, st.ey.mean(), cy), Whisker(img, ax, gm + 0.1 + 1.45 * w3, st.ey.mean(), st.ey.sd());
  if (st.sc.n) Bar(ax, gm, 2, 3, st.sc.mean(), cs), Whisker(img, ax, gm + 0.1 + 2.45 * w3, st.sc.mean(), st.sc.sd());
  GroupLabel(img, ax, gm, "mean +/- sd");
  Legend(img, {legend_x, area.y}, {{"extent ratio x", cx}, {"extent ratio y", cy}, {"scale s, Sim(2)", cs}});
}

// Bottom panel: ATE after SE(2), m.
void DrawAtePanel(cv::Mat& img, const TrialAnalysis& a, const ErrorStats& st, cv::Rect area, int legend_x) {
  const size_t n = a.robots.size();
  const double groups = static_cast<double>(n + 1);  // robots + mean
  const cv::Scalar ca = colors::Series(3);
  Axes ax2(img, area, {0.0, groups}, {0.0, st.ate_top * 1.15});
  ax2.set_x_tick_labels(false);
  ax2.DrawFrame("", "ATE RMSE (m)", "Trajectory error after the SE(2) fit");
  for (size_t k = 0; k < n; ++k) {
    Bar(ax2, static_cast<double>(k), 0, 1, a.robots[k].alignment.ate_rmse_m, ca);
    GroupLabel(img, ax2, static_cast<double>(k), a.robots[k].agent.robot_id);
  }
  const double gm = static_cast<double>(n);
  if (st.ate.n) {
    Bar(ax2, gm, 0, 1, st.ate.mean(), ca);
    Whisker(img, ax2, gm + 0.5, st.ate.mean(), st.ate.sd());
  }
  GroupLabel(img, ax2, gm, "mean +/- sd");
  Legend(img, {legend_x, area.y}, {{"ATE RMSE, SE(2)", ca}});
}

}  // namespace

cv::Mat DrawErrors(const TrialAnalysis& a, int width_px) {
  const int panel_h = 300;
  cv::Mat img = Canvas(width_px, 2 * panel_h + 175);
  const ErrorStats stats = ErrorStatsOf(a);
  const int plot_w = width_px - 90 - 190;
  const int lx = 90 + plot_w + 15;
  DrawRatioPanel(img, a, stats, cv::Rect(90, 50, plot_w, panel_h), lx);
  DrawAtePanel(img, a, stats, cv::Rect(90, 50 + panel_h + 80, plot_w, panel_h), lx);
  return img;
}

}  // namespace swarm::report
