// Strict reading of one YAML mapping: typed getters that record which keys were
// used, so the unknown ones can be reported (with their line) at the end; and
// the file and YAML-syntax prologue every spec reader starts with. For the
// spec loaders (spec_loader.cpp, the sweep spec in ground_station/sweep).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "idl/enum_names.h"
#include "spec/spec_error.h"

namespace swarm::spec {

// Physical dimensions of unit-suffixed keys and the suffixes each accepts.
enum class Dimension { kLength, kAngle, kTime, kSpeed, kAngularRate };

class YamlMap {
 public:
  // `node` must be a map (else a SpecError at its line); `path` is its key
  // path ("controller", "robots[2]"), "" for the document root.
  YamlMap(const YAML::Node& node, std::string path, std::string file);

  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }
  std::string KeyPath(std::string_view key) const;

  bool Has(std::string_view key) const;
  // Marks `key` used and returns its value node (invalid node if absent).
  YAML::Node Take(std::string_view key);
  YAML::Node Require(std::string_view key);  // SpecError "missing required key"

  // Scalars. A present value of the wrong type or out of [lo, hi] is a SpecError.
  std::optional<double> Number(std::string_view key, double lo, double hi);
  std::optional<int64_t> Integer(std::string_view key, int64_t lo, int64_t hi);
  std::optional<bool> Bool(std::string_view key);
  std::optional<std::string> String(std::string_view key);
  // One of `choices`; the error lists them.
  std::optional<std::string> Choice(std::string_view key, const std::vector<std::string>& choices);
  // The same for an enum, spelled as `names` spells it.
  template <typename E, std::size_t N>
  std::optional<E> Choice(std::string_view key, const EnumNames<E, N>& names) {
    const std::optional<std::string> v = Choice(key, std::vector<std::string>(names.names.begin(), names.names.end()));
    return v ? names.Parse(*v) : std::nullopt;
  }

  // A unit-suffixed quantity: looks for `base` + one of the dimension's
  // suffixes ("impact_range" + "_mm"), converts to SI and checks [lo, hi] in SI.
  // Two spellings of one quantity is an error.
  std::optional<double> Quantity(std::string_view base, Dimension dim, double lo_si, double hi_si);

  // Errors at this map's or at a key's position.
  [[noreturn]] void Fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void FailAt(const YAML::Node& at, std::string_view key, const std::string& message) const;

  // SpecError for the first key no getter asked for.
  void RejectUnknown() const;

 private:
  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::vector<std::string> used_;
  std::vector<std::pair<std::string, Dimension>> quantity_bases_;  // for "unknown unit" hints
};

// Human form of a number for messages (no trailing zeros).
std::string FormatNumber(double v);

// The whole text of the spec file `path`. A missing or unreadable file is a
// SpecError at line 0: "cannot read the file".
std::string ReadSpecFile(const std::string& path);

// `text` as one YAML document; `file` names it in errors. Bad syntax is a
// SpecError at the parser's line and column: "YAML syntax error: ...".
YAML::Node ParseSpecYaml(const std::string& text, const std::string& file);

}  // namespace swarm::spec
