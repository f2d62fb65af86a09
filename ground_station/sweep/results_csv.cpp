#include "ground_station/sweep/results_csv.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/strings.h"

namespace swarm::sweep {

std::string TrialKey(const std::vector<std::string>& params, int rep) {
  std::string k;
  for (const std::string& p : params) k += p + ",";
  return k + "rep=" + std::to_string(rep);
}

std::vector<std::string> ResultsTable::Header() const {
  std::vector<std::string> h = param_columns;
  h.push_back("rep");
  h.push_back("seed");
  h.insert(h.end(), metric_columns.begin(), metric_columns.end());
  h.push_back("trial_wall_s");
  return h;
}

int ResultsTable::MetricIndex(const std::string& name) const {
  for (size_t i = 0; i < metric_columns.size(); ++i) {
    if (metric_columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// A row's cells; carriage returns (a file edited on Windows) are dropped.
std::vector<std::string> SplitCsv(std::string line) {
  std::erase(line, '\r');
  return common::SplitAt(line, ',');
}

bool ParseNumber(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

std::string FormatValue(const std::optional<double>& v) {
  if (!v) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", *v);
  return buf;
}

std::string FormatRow(const ResultRow& row) {
  std::vector<std::string> cells = row.params;
  cells.push_back(std::to_string(row.rep));
  cells.push_back(std::to_string(row.seed));
  for (const auto& m : row.metrics) cells.push_back(FormatValue(m));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", row.trial_wall_s);
  cells.push_back(buf);
  return common::JoinWithCommas(cells);
}

ResultsTable ReadResults(const std::filesystem::path& path, const std::vector<std::string>& param_columns,
                         const std::vector<std::string>& metric_columns) {
  ResultsTable t;
  t.param_columns = param_columns;
  t.metric_columns = metric_columns;
  std::ifstream in(path);
  if (!in) return t;
  std::string line;
  if (!std::getline(in, line)) return t;
  const std::string expected = common::JoinWithCommas(t.Header());
  if (SplitCsv(line) != t.Header()) {
    throw std::runtime_error(path.string() + ":1: the header '" + line + "' is not this sweep's ('" + expected +
                             "'): another sweep wrote it; use another --out or delete it");
  }
  const size_t cells = t.Header().size();
  std::set<std::string> seen;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = SplitCsv(line);
    if (c.size() != cells) continue;  // cut short by a kill: the trial runs again
    ResultRow r;
    size_t k = 0;
    for (; k < param_columns.size(); ++k) r.params.push_back(c[k]);
    double v = 0;
    if (!ParseNumber(c[k++], &v)) continue;
    r.rep = static_cast<int>(v);
    r.seed = std::strtoull(c[k++].c_str(), nullptr, 10);
    bool ok = true;
    for (size_t m = 0; m < metric_columns.size(); ++m, ++k) {
      if (c[k].empty()) {
        r.metrics.push_back(std::nullopt);
      } else if (ParseNumber(c[k], &v)) {
        r.metrics.push_back(v);
      } else {
        ok = false;
      }
    }
    if (!ok || !ParseNumber(c[k], &r.trial_wall_s)) continue;
    if (!seen.insert(TrialKey(r.params, r.rep)).second) continue;
    t.rows.push_back(std::move(r));
  }
  return t;
}

ResultsWriter::ResultsWriter(const std::filesystem::path& path, const ResultsTable& existing) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  // The kept rows go to a temporary file renamed over the old one, so a kill
  // here never loses finished trials.
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream t(tmp, std::ios::trunc);
    if (!t) throw std::runtime_error(tmp.string() + ": cannot write");
    t << common::JoinWithCommas(existing.Header()) << "\n";
    for (const ResultRow& r : existing.rows) t << FormatRow(r) << "\n";
    if (!t.flush()) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
  out_.open(path, std::ios::app);
  if (!out_) throw std::runtime_error(path.string() + ": cannot write");
}

void ResultsWriter::Append(const ResultRow& row) {
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << FormatRow(row) << "\n";
  out_.flush();
}

}  // namespace swarm::sweep
