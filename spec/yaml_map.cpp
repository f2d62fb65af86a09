#include "spec/yaml_map.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace swarm::spec {

SpecError::SpecError(std::string file, int line, int column, std::string key, std::string message)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         (key.empty() ? std::string() : key + ": ") + message),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      message_(std::move(message)) {}

namespace {

struct UnitSuffix {
  const char* suffix;
  double to_si;
};

// Longest suffixes first so "_mm_s" is not read as "_s".
const std::vector<UnitSuffix>& Suffixes(Dimension dim) {
  static const std::vector<UnitSuffix> kLength = {{"_mm", 1e-3}, {"_cm", 1e-2}, {"_m", 1.0}};
  static const std::vector<UnitSuffix> kAngle = {{"_deg", M_PI / 180.0}, {"_rad", 1.0}};
  static const std::vector<UnitSuffix> kTime = {{"_ms", 1e-3}, {"_min", 60.0}, {"_s", 1.0}};
  static const std::vector<UnitSuffix> kSpeed = {{"_mm_s", 1e-3}, {"_cm_s", 1e-2}, {"_m_s", 1.0}};
  static const std::vector<UnitSuffix> kRate = {{"_deg_s", M_PI / 180.0}, {"_rad_s", 1.0}};
  switch (dim) {
    case Dimension::kLength: return kLength;
    case Dimension::kAngle: return kAngle;
    case Dimension::kTime: return kTime;
    case Dimension::kSpeed: return kSpeed;
    case Dimension::kAngularRate: return kRate;
  }
  return kLength;
}

std::string SuffixList(Dimension dim) {
  std::string out;
  for (const auto& s : Suffixes(dim)) out += (out.empty() ? "" : ", ") + std::string(s.suffix);
  return out;
}

bool ParseDouble(const std::string& text, double* out) {
  if (text.empty()) return false;
  const std::string lower = [&] {
    std::string l = text;
    std::transform(l.begin(), l.end(), l.begin(), ::tolower);
    return l;
  }();
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool IsPlainScalar(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!"; }

std::string Describe(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing (null)";
  return "'" + n.Scalar() + "'";
}

}  // namespace

std::string FormatNumber(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string ReadSpecFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(path, 0, 0, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node ParseSpecYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(file, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
}

YamlMap::YamlMap(const YAML::Node& node, std::string path, std::string file)
    : node_(node), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.IsMap()) {
    FailAt(node_, "", "expected a mapping (key: value lines), got " + Describe(node_));
  }
  // yaml-cpp keeps duplicate keys silently; a spec must not.
  std::vector<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) FailAt(it->first, "", "keys must be plain names");
    const std::string& key = it->first.Scalar();
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) FailAt(it->first, key, "key given twice");
    seen.push_back(key);
  }
}

std::string YamlMap::KeyPath(std::string_view key) const {
  if (key.empty()) return path_;
  if (path_.empty()) return std::string(key);
  return path_ + "." + std::string(key);
}

bool YamlMap::Has(std::string_view key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return true;
  }
  return false;
}

YAML::Node YamlMap::Take(std::string_view key) {
  used_.emplace_back(key);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node YamlMap::Require(std::string_view key) {
  if (!Has(key)) Fail(key, "missing required key");
  return Take(key);
}

void YamlMap::Fail(std::string_view key, const std::string& message) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) FailAt(it->first, key, message);
  }
  FailAt(node_, key, message);
}

void YamlMap::FailAt(const YAML::Node& at, std::string_view key, const std::string& message) const {
  const YAML::Mark mark = at.Mark();
  // Null marks (line -1) happen for synthesised nodes: report line 1.
  throw SpecError(file_, std::max(0, mark.line) + 1, std::max(0, mark.column) + 1, KeyPath(key), message);
}

std::optional<double> YamlMap::Number(std::string_view key, double lo, double hi) {
  if (!Has(key)) {
    used_.emplace_back(key);
    return std::nullopt;
  }
  const YAML::Node v = Take(key);
  double out = 0.0;
  if (!IsPlainScalar(v) || !ParseDouble(v.Scalar(), &out)) {
    FailAt(v, key, "expected a number, got " + Describe(v));
  }
  if (out < lo || out > hi) {
    FailAt(v, key, "must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "], got " + v.Scalar());
  }
  return out;
}

std::optional<int64_t> YamlMap::Integer(std::string_view key, int64_t lo, int64_t hi) {
  if (!Has(key)) {
    used_.emplace_back(key);
    return std::nullopt;
  }
  const YAML::Node v = Take(key);
  const std::string& text = v.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long out = IsPlainScalar(v) && !text.empty() ? std::strtoll(text.c_str(), &end, 10) : 0;
  if (!IsPlainScalar(v) || text.empty() || errno != 0 || end != text.c_str() + text.size()) {
    FailAt(v, key, "expected an integer, got " + Describe(v));
  }
  if (out < lo || out > hi) {
    FailAt(v, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + text);
  }
  return out;
}

std::optional<bool> YamlMap::Bool(std::string_view key) {
  if (!Has(key)) {
    used_.emplace_back(key);
    return std::nullopt;
  }
  const YAML::Node v = Take(key);
  std::string t = v.IsScalar() ? v.Scalar() : "";
  std::transform(t.begin(), t.end(), t.begin(), ::tolower);
  if (IsPlainScalar(v) && (t == "true" || t == "yes" || t == "on")) return true;
  if (IsPlainScalar(v) && (t == "false" || t == "no" || t == "off")) return false;
  FailAt(v, key, "expected true or false, got " + Describe(v));
}

std::optional<std::string> YamlMap::String(std::string_view key) {
  if (!Has(key)) {
    used_.emplace_back(key);
    return std::nullopt;
  }
  const YAML::Node v = Take(key);
  if (!v.IsScalar()) FailAt(v, key, "expected a string, got " + Describe(v));
  return v.Scalar();
}

std::optional<std::string> YamlMap::Choice(std::string_view key, const std::vector<std::string>& choices) {
  std::optional<std::string> v = String(key);
  if (!v) return v;
  if (std::find(choices.begin(), choices.end(), *v) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : " | ") + c;
    Fail(key, "must be one of " + list + ", got '" + *v + "'");
  }
  return v;
}

std::optional<double> YamlMap::Quantity(std::string_view base, Dimension dim, double lo_si, double hi_si) {
  quantity_bases_.emplace_back(std::string(base), dim);
  std::optional<double> out;
  std::string found_key;
  for (const auto& s : Suffixes(dim)) {
    const std::string key = std::string(base) + s.suffix;
    if (!Has(key)) continue;
    if (out) Fail(key, "given twice (also as " + found_key + ")");
    const double raw = *Number(key, -1e300, 1e300);
    const double si = raw * s.to_si;
    // Compare with a relative tolerance so e.g. 5000 mm passes a 5 m limit.
    const double tol = 1e-12 * std::max({1.0, std::abs(lo_si), std::abs(hi_si)});
    if (si < lo_si - tol || si > hi_si + tol) {
      Fail(key, "must be in [" + FormatNumber(lo_si / s.to_si) + ", " + FormatNumber(hi_si / s.to_si) +
                    "] (" + std::string(s.suffix).substr(1) + "), got " + FormatNumber(raw));
    }
    out = si;
    found_key = key;
  }
  return out;
}

void YamlMap::RejectUnknown() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string& key = it->first.Scalar();
    if (std::find(used_.begin(), used_.end(), key) != used_.end()) continue;
    for (const auto& [base, dim] : quantity_bases_) {
      if (key.rfind(base + "_", 0) == 0) {
        FailAt(it->first, key, "unknown key or unit (" + base + " takes " + SuffixList(dim) + ")");
      }
    }
    FailAt(it->first, key, "unknown key");
  }
}

}  // namespace swarm::spec
