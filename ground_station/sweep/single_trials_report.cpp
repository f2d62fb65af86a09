// WriteSingleTrials (single_trials.h): a sweep directory's trials grouped by
// the first swept key, the single-trial chances per series, the table and the
// strip figure.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "ground_station/report/plot.h"
#include "ground_station/sweep/single_trials.h"
#include "ground_station/sweep/summary.h"
#include "ground_station/sweep/sweep_outputs.h"
#include "ground_station/sweep/sweep_runner.h"

namespace swarm::sweep {

namespace {

// One series: the other keys' values fixed, a group per value of the first key.
struct Series {
  std::string label;                       // "controller.odometry = time", or "ours"
  std::vector<std::vector<double>> values; // per first-key value, display units
  std::vector<std::string> thesis;         // per first-key value, as written ("" = none)
};

// An empty cell of a censorable column (T95, escape time: the event did not
// happen before the cap) is ranked above every observed value, as in
// summary.h: +infinity. Other empty cells are left out.
bool Censorable(const SweepSpec& sweep, const std::string& column) {
  for (const MainMetric& m : TableMetrics(sweep)) {
    if (m.column == column && m.censorable) return true;
  }
  return false;
}

std::vector<Series> GroupSeries(const SweepSpec& sweep, const ResultsTable& results, int column, double scale) {
  const bool censorable = Censorable(sweep, results.metric_columns[static_cast<size_t>(column)]);
  const size_t k = sweep.params[0].values.size();
  std::map<std::string, size_t> index;  // label -> series
  std::vector<Series> out;
  for (const GridPoint& p : ExpandGrid(sweep)) {
    const std::vector<std::string> values = p.Values(sweep.params);
    std::string label;
    for (size_t i = 1; i < sweep.params.size(); ++i) {
      label += (label.empty() ? "" : ", ") + sweep.params[i].key + " = " + values[i];
    }
    if (label.empty()) label = "ours";
    if (!index.count(label)) {
      index[label] = out.size();
      out.push_back({label, std::vector<std::vector<double>>(k), std::vector<std::string>(k)});
    }
    Series& s = out[index[label]];
    const size_t g = p.index[0];
    s.thesis[g] = ThesisAt(sweep, values);
    for (const ResultRow& r : results.rows) {
      const std::optional<double>& v = r.metrics[static_cast<size_t>(column)];
      if (r.params != values) continue;
      if (v) s.values[g].push_back(*v * scale);
      if (!v && censorable) s.values[g].push_back(std::numeric_limits<double>::infinity());
    }
  }
  return out;
}

// Median of one group (censored values are +infinity: summary.h's ranking).
double Median(const std::vector<double>& values) {
  std::vector<std::optional<double>> v;
  for (double x : values) v.push_back(std::isinf(x) ? std::nullopt : std::optional<double>(x));
  const Summary s = Summarize(v, true);
  if (!s.median) return 0.0;
  return s.median->censored ? std::numeric_limits<double>::infinity() : s.median->value;
}

// The series' thesis values when every group has a numeric one, else empty.
std::vector<double> Reference(const Series& s) {
  std::vector<double> ref;
  for (const std::string& t : s.thesis) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size()) return {};
    ref.push_back(v);
  }
  return ref;
}

std::string Percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * share);
  return buf;
}

std::string Number(double v) {
  if (std::isinf(v)) return "censored";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

void WriteSeriesTable(std::ostringstream& md, const SweepSpec& sweep, const Series& s, const SingleTrialChances& c) {
  const SweepParam& key = sweep.params[0];
  md << "\n## " << s.label << "\n\n| " << key.key
     << " | trials | median | single trials min - max | largest of the single trials in | thesis |\n"
        "|---|---|---|---|---|---|\n";
  for (size_t g = 0; g < key.values.size(); ++g) {
    md << "| " << key.values[g] << " | " << s.values[g].size() << " | " << Number(Median(s.values[g]))
       << " | " << Number(c.min[g]) << " - " << Number(c.max[g]) << " | " << Percent(c.largest_share[g]) << " | "
       << (s.thesis[g].empty() ? "-" : s.thesis[g]) << " |\n";
  }
  if (!c.reference_largest) return;
  const size_t top = *c.reference_largest;
  md << "\nThe thesis's largest is at " << key.key << " = " << key.values[top] << ": one trial per value, drawn from "
     << "ours, puts the largest there in " << Percent(c.largest_share[top]) << " of draws; their largest minus "
     << "smallest is at least the thesis's in " << Percent(*c.range_at_least_reference)
     << "; they come out in the thesis's whole order (pairs it ties left free) in "
     << Percent(*c.same_order_as_reference) << ".\n";
}

// Every trial as a dot (spread sideways by rep; censored ones are not drawn),
// the median as a bar, the thesis as a cross; one colour per series.
cv::Mat DrawStrips(const SweepSpec& sweep, const std::vector<Series>& series, const std::string& y_label) {
  const SweepParam& key = sweep.params[0];
  const size_t k = key.values.size();
  double lo = 1e300, hi = -1e300;
  for (const Series& s : series) {
    for (const auto& g : s.values) {
      for (double v : g) {
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
    }
    for (double t : Reference(s)) lo = std::min(lo, t), hi = std::max(hi, t);
  }
  if (!(hi >= lo)) lo = 0, hi = 1;
  const double pad = 0.08 * std::max(hi - lo, 1e-9);
  cv::Mat img = report::Canvas(1000, 560);
  report::Axes ax(img, cv::Rect(90, 50, 600, 440), report::Range{-0.6, static_cast<double>(k) - 0.4},
                  report::Range{lo - pad, hi + pad});
  ax.set_x_tick_labels(false);
  ax.DrawFrame(key.key, y_label, sweep.base.name + ": every trial (dots), medians (bars), thesis (crosses)");
  for (size_t g = 0; g < k; ++g) ax.Label(static_cast<double>(g), lo - pad, key.values[g], report::colors::kBlack, {-4, 18});
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  const double width = 0.7 / static_cast<double>(series.size());
  for (size_t si = 0; si < series.size(); ++si) {
    const Series& s = series[si];
    const cv::Scalar c = report::colors::Series(si);
    const std::vector<double> ref = Reference(s);
    for (size_t g = 0; g < k; ++g) {
      const double x0 = static_cast<double>(g) - 0.35 + width * static_cast<double>(si);
      const size_t n = s.values[g].size();
      for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.values[g][i])) continue;  // censored: counted in the table, not drawn
        ax.Dot(x0 + width * (0.15 + 0.7 * static_cast<double>(i) / std::max<size_t>(1, n - 1)), s.values[g][i], 3, c);
      }
      const double median = Median(s.values[g]);
      if (!s.values[g].empty() && std::isfinite(median)) ax.Polyline({{x0, median}, {x0 + width, median}}, c, 3);
      if (!ref.empty()) ax.Cross(x0 + 0.5 * width, ref[g], 7, c, 2);
    }
    legend.emplace_back(s.label, c);
  }
  report::Legend(img, {700, 60}, legend);
  return img;
}

}  // namespace

std::vector<std::filesystem::path> WriteSingleTrials(const SweepSpec& sweep, const std::filesystem::path& dir,
                                                     const SingleTrialsRequest& request) {
  const ResultsTable results = ReadSweepResults(sweep, dir);
  const int column = results.MetricIndex(request.column);
  if (column < 0) throw std::invalid_argument("no column '" + request.column + "' in this sweep's results.csv");
  const std::vector<Series> series = GroupSeries(sweep, results, column, request.scale);

  std::ostringstream md;
  md << "# Single trials of `" << request.column << "`" << (request.scale != 1.0 ? " (x " + Number(request.scale) + ")" : "")
     << " against " << sweep.params[0].key << "\n\n"
     << request.draw.draws << " draws (seed " << request.draw.seed << ") of one trial per value of "
     << sweep.params[0].key << ", each taken at random from our trials at that value, as the thesis ran one trial "
        "per value. \"largest of the single trials in\": the share of draws whose largest value is there (ties "
        "shared).\n";
  for (const Series& s : series) {
    SingleTrialOptions o = request.draw;
    o.reference = Reference(s);
    bool all = true;
    for (const auto& g : s.values) all = all && !g.empty();
    if (!all) {
      md << "\n## " << s.label << "\n\n(a value without trials: not drawn)\n";
      continue;
    }
    WriteSeriesTable(md, sweep, s, DrawSingleTrials(s.values, o));
  }
  const std::filesystem::path md_path = dir / ("single_trials_" + request.column + ".md");
  const std::filesystem::path png_path = dir / ("single_trials_" + request.column + ".png");
  {
    std::ofstream out(md_path);
    if (!out) throw std::runtime_error(md_path.string() + ": cannot write");
    out << md.str();
  }
  const std::string y_label = request.column + (request.scale != 1.0 ? " (x " + Number(request.scale) + ")" : "");
  if (!cv::imwrite(png_path.string(), DrawStrips(sweep, series, y_label))) {
    throw std::runtime_error(png_path.string() + ": cannot write");
  }
  return {md_path, png_path};
}

}  // namespace swarm::sweep
