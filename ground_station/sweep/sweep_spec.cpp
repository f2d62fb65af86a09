#include "ground_station/sweep/sweep_spec.h"

#include <cmath>
#include <sstream>

#include "common/hash.h"
#include "common/strings.h"
#include "spec/spec_loader.h"
#include "spec/yaml_map.h"

namespace swarm::sweep {

const char* MetricName(MetricKind kind) {
  switch (kind) {
    case MetricKind::kCoverage: return "coverage";
    case MetricKind::kMisrecognition: return "misrecognition";
    case MetricKind::kSelfScale: return "self_scale";
    case MetricKind::kEscape: return "escape";
    case MetricKind::kMemory: return "memory";
  }
  return "?";
}

std::vector<std::string> GridPoint::Values(const std::vector<SweepParam>& params) const {
  std::vector<std::string> out;
  for (size_t k = 0; k < params.size(); ++k) out.push_back(params[k].values[index[k]]);
  return out;
}

std::string GridPoint::Label(const std::vector<SweepParam>& params) const {
  std::string out;
  for (size_t k = 0; k < params.size(); ++k) {
    out += (k ? ";" : "") + params[k].key + "=" + params[k].values[index[k]];
  }
  return out;
}

namespace {

int LineOf(const YAML::Node& n) { return std::max(0, n.Mark().line) + 1; }
int ColumnOf(const YAML::Node& n) { return std::max(0, n.Mark().column) + 1; }

[[noreturn]] void FailAt(const std::string& file, const YAML::Node& at, const std::string& key, const std::string& msg) {
  throw spec::SpecError(file, LineOf(at), ColumnOf(at), key, msg);
}

// The text with the top-level `sweep:` block replaced by empty lines, so the
// trial loader sees only the base spec and still reports true line numbers.
std::string BlankSweepSection(const std::string& text) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool top_level = !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
    if (top_level) inside = line.rfind("sweep:", 0) == 0 || line.rfind("sweep :", 0) == 0;
    out << (inside ? "" : line) << "\n";
  }
  return out.str();
}

// Sets `key` (dotted map path) in `root` to `value`; "robots.count" keeps the
// first N robot slots. Returns an error message, empty on success.
std::string SetKey(YAML::Node root, const std::string& key, const YAML::Node& value) {
  if (key == "robots.count") {
    YAML::Node robots = root["robots"];
    int n = 0;
    try {
      n = value.as<int>();
    } catch (const YAML::Exception&) {
      return "robots.count must be an integer, got '" + value.Scalar() + "'";
    }
    if (!robots.IsSequence() || n < 1 || static_cast<size_t>(n) > robots.size()) {
      return "robots.count = " + std::to_string(n) + ": must be in [1, " +
             std::to_string(robots.IsSequence() ? robots.size() : 0) + "] (the base spec's robot slots)";
    }
    YAML::Node kept(YAML::NodeType::Sequence);
    for (int i = 0; i < n; ++i) kept.push_back(YAML::Clone(robots[i]));
    root["robots"] = kept;
    return "";
  }
  const std::vector<std::string> parts = common::SplitAt(key, '.');
  YAML::Node node;
  node.reset(root);
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node[parts[i]] || node[parts[i]].IsNull()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = node[parts[i]];
    if (!next.IsMap()) return "'" + parts[i] + "' is not a section of the trial spec";
    node.reset(next);
  }
  node[parts.back()] = YAML::Clone(value);
  return "";
}

void CheckKeyName(const std::string& file, const YAML::Node& at, const std::string& key) {
  const std::string where = "sweep.grid." + key;
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos) {
    FailAt(file, at, where, "expected a trial-spec key path like controller.memory_time_s");
  }
  if (key == "sim.seed") FailAt(file, at, where, "the seed is not swept: every repetition gets its own (sweep.reps)");
  if (key.rfind("robots.", 0) == 0 && key != "robots.count") {
    FailAt(file, at, where, "only robots.count (the first N slots of robots:) can be swept in the robots list");
  }
  if (key == "trial" || key.rfind("dds.", 0) == 0 || key.rfind("log_path", 0) == 0) {
    FailAt(file, at, where, "not a trial parameter (sweeps run in batch mode, without DDS or a log)");
  }
}

}  // namespace

uint64_t TrialSeed(uint64_t base_seed, int rep) {
  // SplitMix64 of (base, rep): well spread, stable across platforms.
  const uint64_t z = SplitMix64Finalize(base_seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(rep) + 1);
  return z & 0x7FFFFFFFFFFFFFFFull;  // the trial spec's seed is a non-negative int64
}

std::vector<GridPoint> ExpandGrid(const SweepSpec& sweep) {
  std::vector<GridPoint> out;
  GridPoint p;
  p.index.assign(sweep.params.size(), 0);
  if (sweep.params.empty()) return {p};
  while (true) {
    out.push_back(p);
    size_t k = sweep.params.size();
    while (k > 0) {
      --k;
      if (++p.index[k] < sweep.params[k].values.size()) break;
      p.index[k] = 0;
      if (k == 0) return out;
    }
  }
}

spec::TrialSpec BuildTrialSpec(const SweepSpec& sweep, const GridPoint& point, uint64_t seed) {
  YAML::Node root = YAML::Clone(sweep.base_yaml);
  for (size_t k = 0; k < sweep.params.size(); ++k) {
    const SweepParam& p = sweep.params[k];
    const std::string err = SetKey(root, p.key, p.nodes[point.index[k]]);
    if (!err.empty()) {
      throw spec::SpecError(sweep.source_path, p.value_lines[point.index[k]], p.value_columns[point.index[k]],
                            "sweep.grid." + p.key, err);
    }
  }
  if (!root["sim"] || root["sim"].IsNull()) root["sim"] = YAML::Node(YAML::NodeType::Map);
  root["sim"]["seed"] = static_cast<int64_t>(seed);
  try {
    return spec::ParseTrialSpec(YAML::Dump(root), sweep.source_path);
  } catch (const spec::SpecError& e) {
    // Point at the swept value the trial loader rejected, else at the first
    // swept value of this point: the base alone was valid, so the point is the cause.
    size_t at = 0;
    for (size_t k = 0; k < sweep.params.size(); ++k) {
      if (e.key() == sweep.params[k].key || e.key().rfind(sweep.params[k].key + ".", 0) == 0) at = k;
    }
    if (sweep.params.empty()) throw;
    const SweepParam& p = sweep.params[at];
    throw spec::SpecError(sweep.source_path, p.value_lines[point.index[at]], p.value_columns[point.index[at]],
                          "sweep.grid." + p.key,
                          "at " + point.Label(sweep.params) + ": " + (e.key().empty() ? "" : e.key() + ": ") + e.message());
  }
}

namespace {

// sweep.grid: each swept key (a spec key, once) with its non-empty list of
// distinct scalar values, and where each stands in the file.
void ParseGrid(spec::YamlMap& m, const std::string& file, SweepSpec& out) {
  const YAML::Node grid = m.Require("grid");
  if (!grid.IsMap() || grid.size() == 0) m.FailAt(grid, "grid", "expected a mapping of spec keys to value lists");
  for (auto it = grid.begin(); it != grid.end(); ++it) {
    SweepParam p;
    p.key = it->first.Scalar();
    p.line = LineOf(it->first);
    CheckKeyName(file, it->first, p.key);
    for (const SweepParam& other : out.params) {
      if (other.key == p.key) FailAt(file, it->first, "sweep.grid." + p.key, "swept twice");
    }
    const YAML::Node values = it->second;
    if (!values.IsSequence() || values.size() == 0) {
      FailAt(file, values, "sweep.grid." + p.key, "expected a non-empty list of values, e.g. [100, 150, 200]");
    }
    for (size_t i = 0; i < values.size(); ++i) {
      if (!values[i].IsScalar()) FailAt(file, values[i], "sweep.grid." + p.key, "values must be scalars");
      const std::string v = values[i].Scalar();
      for (const std::string& seen : p.values) {
        if (seen == v) FailAt(file, values[i], "sweep.grid." + p.key, "value '" + v + "' listed twice");
      }
      if (v.find_first_of(",;=\"\n") != std::string::npos) {
        FailAt(file, values[i], "sweep.grid." + p.key, "values must not contain , ; = or quotes (they name results.csv rows)");
      }
      p.values.push_back(v);
      p.nodes.push_back(YAML::Clone(values[i]));
      p.value_lines.push_back(LineOf(values[i]));
      p.value_columns.push_back(ColumnOf(values[i]));
    }
    out.params.push_back(std::move(p));
  }
}

// sweep.thesis (optional): the thesis's value at some grid points, each
// {at: [one value per swept key], value: V}.
void ParseThesis(spec::YamlMap& m, const std::string& file, SweepSpec& out) {
  if (!m.Has("thesis")) return;
  const YAML::Node thesis = m.Take("thesis");
  if (!thesis.IsSequence()) m.FailAt(thesis, "thesis", "expected a list of {at: [values...], value: V}");
  for (size_t i = 0; i < thesis.size(); ++i) {
    const std::string key = "thesis[" + std::to_string(i) + "]";
    spec::YamlMap t(thesis[i], "sweep." + key, file);
    const YAML::Node at = t.Require("at");
    if (!at.IsSequence() || at.size() != out.params.size()) {
      t.FailAt(at, "at", "expected one value per swept key (" + std::to_string(out.params.size()) + ")");
    }
    ThesisValue tv;
    for (size_t k = 0; k < at.size(); ++k) {
      const std::string v = at[k].Scalar();
      const auto& vals = out.params[k].values;
      if (std::find(vals.begin(), vals.end(), v) == vals.end()) {
        t.FailAt(at[k], "at", "'" + v + "' is not a value of " + out.params[k].key);
      }
      tv.at.push_back(v);
    }
    const YAML::Node value = t.Require("value");
    if (!value.IsScalar()) t.FailAt(value, "value", "expected a number or text");
    tv.value = value.Scalar();
    t.RejectUnknown();
    out.thesis.push_back(tv);
  }
}

}  // namespace

SweepSpec ParseSweepSpec(const std::string& text, const std::string& file) {
  const YAML::Node root = spec::ParseSpecYaml(text, file);
  if (!root.IsMap()) throw spec::SpecError(file, 1, 1, "", "a sweep spec is a trial spec mapping with a sweep: section");
  const YAML::Node section = root["sweep"];
  if (!section) throw spec::SpecError(file, 1, 1, "sweep", "missing required key (the sweep: section)");

  SweepSpec out;
  out.source_path = file;
  out.text = text;
  // The base spec, in place: its own errors keep their true lines.
  out.base = spec::ParseTrialSpec(BlankSweepSection(text), file);
  out.base_yaml = YAML::Clone(root);
  out.base_yaml.remove("sweep");

  try {
    spec::YamlMap m(section, "sweep", file);
    if (!m.Has("metric")) m.Fail("metric", "missing required key (coverage | misrecognition | self_scale | escape | memory)");
    const std::string metric = *m.Choice("metric", {"coverage", "misrecognition", "self_scale", "escape", "memory"});
    out.metric = metric == "coverage"         ? MetricKind::kCoverage
                 : metric == "misrecognition" ? MetricKind::kMisrecognition
                 : metric == "self_scale"     ? MetricKind::kSelfScale
                 : metric == "escape"         ? MetricKind::kEscape
                                              : MetricKind::kMemory;
    out.reps = static_cast<int>(m.Integer("reps", 1, 100000).value_or(out.reps));
    const std::string figure = m.Choice("figure", {"curves", "coverage_maps"}).value_or("curves");
    out.figure = figure == "curves" ? FigureKind::kCurves : FigureKind::kCoverageMaps;
    out.escape_distance_m = m.Quantity("escape_distance", spec::Dimension::kLength, 0.01, 10.0).value_or(out.escape_distance_m);

    if (m.Has("coverage_inset_m")) {
      m.Fail("coverage_inset_m",
             "removed: coverage is always on the coverable area; set analysis.wall_clearance_mm in the trial spec");
    }
    ParseGrid(m, file, out);
    ParseThesis(m, file, out);
    m.RejectUnknown();
  } catch (const YAML::Exception& e) {
    throw spec::SpecError(file, e.mark.line + 1, e.mark.column + 1, "sweep", e.msg);
  }
  // Every point once, so a bad value fails now and not after an hour of sweeping.
  for (const GridPoint& p : ExpandGrid(out)) BuildTrialSpec(out, p, out.base.sim.seed);
  return out;
}

SweepSpec LoadSweepSpec(const std::string& path) { return ParseSweepSpec(spec::ReadSpecFile(path), path); }

}  // namespace swarm::sweep
