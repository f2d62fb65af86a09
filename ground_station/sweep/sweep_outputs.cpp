#include "ground_station/sweep/sweep_outputs.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ground_station/report/figures.h"
#include "ground_station/report/plot.h"
#include "ground_station/sweep/summary.h"
#include "ground_station/sweep/sweep_runner.h"
#include "ground_station/sweep/sweep_trial.h"

namespace swarm::sweep {

std::vector<MainMetric> TableMetrics(const SweepSpec& sweep) {
  switch (sweep.metric) {
    case MetricKind::kCoverage:
      return {{"t95_s", "T95 (s)", true, 1.0, 0},
              {"coverage_final", "final coverage (%)", false, 100.0, 1},
              {"coverage_whole_final", "whole-arena coverage (%)", false, 100.0, 1}};
    case MetricKind::kMisrecognition:
      return {{"misrecognition_rate", "boundary misrecognition (%)", false, 100.0, 1},
              {"boundary_collisions", "boundary collisions", false, 1.0, 0},
              {"boundary_misrecognised", "misrecognised", false, 1.0, 0}};
    case MetricKind::kSelfScale:
      return {{"extent_product", "error ratio x*y (%)", false, 100.0, 0},
              {"extent_ratio_x", "extent ratio x (%)", false, 100.0, 0},
              {"extent_ratio_y", "extent ratio y (%)", false, 100.0, 0},
              {"scale", "Sim(2) scale", false, 1.0, 2}};
    case MetricKind::kEscape:
      return {{"escape_s", "escape time (s)", true, 1.0, 1}, {"contacts", "contacts", false, 1.0, 0}};
    case MetricKind::kMemory:
      return {{"t95_s", "T95 (s)", true, 1.0, 0},
              {"banned_per_robot_min", "banned repels per robot-minute", false, 1.0, 2},
              {"banned_share", "banned share of repels (%)", false, 100.0, 1},
              {"repels_obstacle", "obstacle repels", false, 1.0, 0},
              {"points_robot", "robot points stored", false, 1.0, 0}};
  }
  return {};
}

std::string ThesisAt(const SweepSpec& sweep, const std::vector<std::string>& values) {
  for (const ThesisValue& t : sweep.thesis) {
    if (t.at == values) return t.value;
  }
  return "";
}

namespace {

// The rows of one grid point, in grid order.
struct PointRows {
  GridPoint point;
  std::vector<std::string> values;
  std::vector<const ResultRow*> rows;
  double cap_s = 0.0;  // the point's duration cap
};

std::vector<PointRows> GroupRows(const SweepSpec& sweep, const ResultsTable& results) {
  std::vector<PointRows> out;
  for (const GridPoint& p : ExpandGrid(sweep)) {
    PointRows pr;
    pr.point = p;
    pr.values = p.Values(sweep.params);
    for (const ResultRow& r : results.rows) {
      if (r.params == pr.values) pr.rows.push_back(&r);
    }
    pr.cap_s = BuildTrialSpec(sweep, p, sweep.base.sim.seed).stop.duration_s;
    out.push_back(std::move(pr));
  }
  return out;
}

// One metric over the point's trials. `skip` (>= 0): the index of a 0/1
// column; rows where it is 0 are left out (escape: never reached the dead end).
std::vector<std::optional<double>> Column(const PointRows& pr, int index, int skip = -1) {
  std::vector<std::optional<double>> v;
  for (const ResultRow* r : pr.rows) {
    if (skip >= 0 && r->metrics[static_cast<size_t>(skip)].value_or(0.0) == 0.0) continue;
    v.push_back(index >= 0 ? r->metrics[static_cast<size_t>(index)] : std::nullopt);
  }
  return v;
}

int SkipColumn(const SweepSpec& sweep, const ResultsTable& results) {
  return sweep.metric == MetricKind::kEscape ? results.MetricIndex("entered") : -1;
}

std::string CapText(double cap_s, const MainMetric& m) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "> %.0f", cap_s * m.scale);
  return buf;
}

bool Numeric(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

}  // namespace

std::string MarkdownTable(const SweepSpec& sweep, const ResultsTable& results) {
  const std::vector<MainMetric> metrics = TableMetrics(sweep);
  std::ostringstream md;
  md << "|";
  for (const SweepParam& p : sweep.params) md << " " << p.key << " |";
  md << " reps |";
  if (metrics[0].censorable) md << " censored |";
  for (const MainMetric& m : metrics) md << " " << m.label << " median [IQR] |";
  if (sweep.metric == MetricKind::kMisrecognition) md << " pooled (%) |";
  if (!sweep.thesis.empty()) md << " thesis |";
  md << "\n|";
  const size_t cols = sweep.params.size() + 1 + (metrics[0].censorable ? 1 : 0) + metrics.size() +
                      (sweep.metric == MetricKind::kMisrecognition ? 1 : 0) + (sweep.thesis.empty() ? 0 : 1);
  for (size_t i = 0; i < cols; ++i) md << "---|";
  md << "\n";
  for (const PointRows& pr : GroupRows(sweep, results)) {
    md << "|";
    for (const std::string& v : pr.values) md << " " << v << " |";
    md << " " << pr.rows.size() << " |";
    for (size_t k = 0; k < metrics.size(); ++k) {
      const MainMetric& m = metrics[k];
      const Summary s = Summarize(Column(pr, results.MetricIndex(m.column), SkipColumn(sweep, results)), m.censorable);
      if (k == 0 && m.censorable) md << " " << s.censored << " of " << s.n << " |";
      md << " " << FormatSummary(s, m.digits, CapText(pr.cap_s, m), m.scale);
      if (s.missing > 0) md << " (" << s.missing << " undefined)";
      md << " |";
    }
    if (sweep.metric == MetricKind::kMisrecognition) {
      double mis = 0, all = 0;
      const int im = results.MetricIndex("boundary_misrecognised"), ia = results.MetricIndex("boundary_collisions");
      for (const ResultRow* r : pr.rows) {
        mis += r->metrics[static_cast<size_t>(im)].value_or(0.0);
        all += r->metrics[static_cast<size_t>(ia)].value_or(0.0);
      }
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.0f/%.0f = %.1f", mis, all, all > 0 ? 100.0 * mis / all : 0.0);
      md << " " << (all > 0 ? buf : "-") << " |";
    }
    if (!sweep.thesis.empty()) {
      const std::string t = ThesisAt(sweep, pr.values);
      md << " " << (t.empty() ? "-" : t) << " |";
    }
    md << "\n";
  }
  if (metrics[0].censorable) {
    md << "\n" << metrics[0].label
       << ": a censored trial ended at its duration cap before the event; it is ranked above every observed "
          "value, so a median or quartile is exact when it falls among the observed values and reads \"> cap\" "
          "otherwise (never dropped).\n";
  }
  if (sweep.metric == MetricKind::kEscape) {
    md << "Trials without a contact inside the dead end (entered = 0 in results.csv) are left out of the escape "
          "columns; `reps` counts every trial.\n";
  }
  if (sweep.metric == MetricKind::kCoverage || sweep.metric == MetricKind::kMemory) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "Coverage is on the coverable area: the arena minus a %.0f mm band along every wall (the IR stand-off "
                  "keeps bodies off it; analysis.wall_clearance_mm)%s.\n",
                  1000 * sweep.base.analysis.wall_clearance_m,
                  sweep.metric == MetricKind::kCoverage ? "; whole-arena coverage is shown beside it" : "");
    md << buf;
  }
  if (sweep.metric == MetricKind::kMemory) {
    md << "Memory columns: the robots' own events until the stop, summed over the trial's robots; banned repels come "
          "from a remembered point, obstacle repels from a sensed one (results.csv has every count).\n";
  }
  return md.str();
}

namespace {

// The x positions of the first swept key's values: the values if all are
// numeric (*numeric true), else 0, 1, 2, ...
std::vector<double> XPositions(const SweepParam& xp, bool* numeric) {
  *numeric = true;
  std::vector<double> xs;
  for (const std::string& v : xp.values) {
    double d = 0;
    *numeric = *numeric && Numeric(v, &d);
    xs.push_back(d);
  }
  if (!*numeric) {
    for (size_t i = 0; i < xs.size(); ++i) xs[i] = static_cast<double>(i);
  }
  return xs;
}

// One point of a curve: the quartiles of the main metric at x, the duration
// cap (display units) and the thesis's value there.
struct Pt {
  double x;
  std::optional<Quantile> lo, med, hi;
  double cap;
  std::optional<double> thesis;
  std::string thesis_text;  // a non-numeric thesis entry ("NA")
};

// The curves, one per combination of the other swept keys, and the y range
// they need.
struct Curves {
  std::map<std::string, std::vector<Pt>> series;  // by the other params' label
  std::vector<std::string> order;                 // labels in first-seen order
  double y_max = 0.0, cap_max = 0.0;
};

Curves MakeCurves(const SweepSpec& sweep, const ResultsTable& results, const std::vector<PointRows>& groups,
                  const MainMetric& m, const std::vector<double>& xs) {
  Curves curves;
  auto& series = curves.series;
  auto& order = curves.order;
  double& y_max = curves.y_max;
  double& cap_max = curves.cap_max;
  for (const PointRows& pr : groups) {
    std::string label;
    for (size_t k = 1; k < sweep.params.size(); ++k) {
      // The key's last part keeps the legend short ("memory_time_min = 2").
      const std::string& key = sweep.params[k].key;
      label += (label.empty() ? "" : ", ") + key.substr(key.rfind('.') + 1) + " = " + pr.values[k];
    }
    if (label.empty()) label = "ours";
    if (!series.count(label)) order.push_back(label);
    const Summary s = Summarize(Column(pr, results.MetricIndex(m.column), SkipColumn(sweep, results)), m.censorable);
    Pt p{xs[pr.point.index[0]], s.q1, s.median, s.q3, pr.cap_s * m.scale, std::nullopt};
    double t = 0;
    const std::string thesis_text = ThesisAt(sweep, pr.values);
    if (Numeric(thesis_text, &t)) {
      p.thesis = t;  // in display units, as the table shows it
    } else {
      p.thesis_text = thesis_text;
    }
    for (const auto& q : {s.q1, s.median, s.q3}) {
      if (q && !q->censored) y_max = std::max(y_max, q->value * m.scale);
    }
    if (p.thesis) y_max = std::max(y_max, *p.thesis);
    if (m.censorable && s.censored > 0) cap_max = std::max(cap_max, p.cap);
    series[label].push_back(p);
  }
  return curves;
}

// Median with IQR bars of the main metric against the first swept key.
cv::Mat DrawCurves(const SweepSpec& sweep, const ResultsTable& results, const std::vector<PointRows>& groups) {
  using report::Axes;
  using report::Range;
  const MainMetric m = TableMetrics(sweep)[0];
  const SweepParam& xp = sweep.params[0];
  bool numeric = true;
  const std::vector<double> xs = XPositions(xp, &numeric);
  Curves curves = MakeCurves(sweep, results, groups, m, xs);
  auto& series = curves.series;
  const std::vector<std::string>& order = curves.order;
  const double cap_max = curves.cap_max;
  double y_max = std::max(curves.y_max, cap_max);
  if (!(y_max > 0)) y_max = 1.0;
  const double x_lo = *std::min_element(xs.begin(), xs.end()), x_hi = *std::max_element(xs.begin(), xs.end());
  const double pad = x_hi > x_lo ? 0.08 * (x_hi - x_lo) : 0.5;
  // Wide enough for the legend (at x = 660; its box adds 44 px to the text).
  int legend_px = 0;
  for (const std::string& l : order) legend_px = std::max(legend_px, report::TextWidth(l));
  cv::Mat img = report::Canvas(std::max(1000, 660 + legend_px + 44 + 10), 560);
  Axes ax(img, cv::Rect(90, 50, 560, 440), Range{x_lo - pad, x_hi + pad}, Range{0.0, y_max * 1.1});
  ax.set_x_tick_labels(numeric);
  ax.DrawFrame(xp.key, m.label, sweep.base.name + ": median and IQR over reps" +
                                    (sweep.thesis.empty() ? "" : "; crosses: thesis"));
  if (!numeric) {
    for (size_t i = 0; i < xp.values.size(); ++i) ax.Label(xs[i], 0.0, xp.values[i], report::colors::kBlack, {-12, 18});
  }
  if (cap_max > 0) ax.HorizontalLine(cap_max, report::colors::kGrey, 1, true);
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  const double dx = series.size() > 1 && x_hi > x_lo ? 0.012 * (x_hi - x_lo) : 0.0;
  for (size_t k = 0; k < order.size(); ++k) {
    const cv::Scalar c = report::colors::Series(k);
    std::vector<Pt>& pts = series[order[k]];
    std::sort(pts.begin(), pts.end(), [](const Pt& a, const Pt& b) { return a.x < b.x; });
    const double off = dx * (static_cast<double>(k) - 0.5 * static_cast<double>(order.size() - 1));
    std::vector<cv::Point2d> line;
    for (const Pt& p : pts) {
      auto val = [&](const std::optional<Quantile>& q) { return q->censored ? p.cap : q->value * m.scale; };
      if (!p.med) continue;
      const double x = p.x + off;
      ax.Polyline({{x, val(p.lo)}, {x, val(p.hi)}}, c, 2);
      ax.Dot(x, val(p.med), 5, c, !p.med->censored);
      if (p.med->censored) ax.Label(x, val(p.med), "censored", c);
      line.emplace_back(x, val(p.med));
      if (p.thesis) ax.Cross(p.x, *p.thesis, 6, c, 2);
      if (!p.thesis_text.empty()) ax.Label(p.x, y_max * 1.05, "thesis: " + p.thesis_text, c, {-30, 0});
    }
    ax.Polyline(line, c, 2);
    legend.emplace_back(order[k], c);
  }
  if (cap_max > 0) legend.emplace_back("duration cap (censored above)", report::colors::kGrey);
  report::Legend(img, {660, 60}, legend);
  return img;
}

cv::Mat DrawMaps(const SweepSpec& sweep, const std::vector<PointRows>& groups, int jobs) {
  const TrialSettings settings{sweep.metric, sweep.escape_distance_m};
  std::vector<cv::Mat> maps(groups.size());
  // Specs built on this thread (yaml-cpp nodes are not safe to share across threads).
  const uint64_t seed = TrialSeed(sweep.base.sim.seed, 0);
  std::vector<spec::TrialSpec> specs;
  for (const PointRows& g : groups) specs.push_back(BuildTrialSpec(sweep, g.point, seed));
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next.fetch_add(1); i < groups.size(); i = next.fetch_add(1)) {
      const analysis::TrialAnalysis a = AnalyzeSweepTrial(specs[i], settings);
      cv::Mat map = report::DrawCoverageMap(a, 760);
      cv::Mat strip = report::Canvas(map.cols, 34);
      report::PutText(strip, groups[i].point.Label(sweep.params) + " (rep 0, seed " + std::to_string(seed) + ")",
                      {10, 24}, 0.6, report::colors::kBlack, 1);
      cv::vconcat(strip, map, maps[i]);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, jobs); ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  int h = 0;
  for (const cv::Mat& m : maps) h = std::max(h, m.rows);
  for (cv::Mat& m : maps) {
    if (m.rows < h) cv::vconcat(m, report::Canvas(m.cols, h - m.rows), m);
  }
  cv::Mat out;
  cv::hconcat(maps, out);
  return out;
}

}  // namespace

std::vector<std::filesystem::path> WriteSweepOutputs(const SweepSpec& sweep, const std::filesystem::path& dir,
                                                     const OutputOptions& options) {
  const ResultsTable results = ReadSweepResults(sweep, dir);
  std::vector<std::filesystem::path> files;
  const std::filesystem::path md = dir / "table.md";
  {
    std::ofstream out(md);
    if (!out) throw std::runtime_error(md.string() + ": cannot write");
    out << MarkdownTable(sweep, results);
  }
  files.push_back(md);
  if (!options.figures) return files;
  const std::vector<PointRows> groups = GroupRows(sweep, results);
  const std::filesystem::path png = dir / (sweep.figure == FigureKind::kCurves ? "figure.png" : "coverage_maps.png");
  const cv::Mat img = sweep.figure == FigureKind::kCurves ? DrawCurves(sweep, results, groups)
                                                          : DrawMaps(sweep, groups, options.jobs);
  if (!cv::imwrite(png.string(), img)) throw std::runtime_error(png.string() + ": cannot write");
  files.push_back(png);
  return files;
}

}  // namespace swarm::sweep
