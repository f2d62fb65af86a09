#include "ground_station/report/report_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace swarm::report {

std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string Num(const std::optional<double>& v) { return v ? Num(*v) : std::string(); }

std::string Opt(const char* fmt, const std::optional<double>& v, double mul) {
  if (!v) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, mul * *v);
  return buf;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string CoverageLevelledOffText(const analysis::TrialAnalysis& a) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "coverage levelled off at %.1f %% below the target: the wall clearance (%.0f mm) is smaller than the "
                "robots' real stand-off from the walls, or part of the arena is out of reach; raise "
                "analysis.wall_clearance_mm or look at the coverage map",
                100 * a.coverage_final, 1000 * a.coverage->wall_clearance_m());
  return buf;
}

}  // namespace swarm::report
