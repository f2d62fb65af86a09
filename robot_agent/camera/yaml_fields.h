// Small helpers to read a per-robot hardware YAML with errors that name the
// file, the line and the key ("epuck-03.yaml:12: motion.axle_m = -1: must be
// > 0"), and to reject unknown keys (a typo must not silently fall back to a
// default). Shared by the board bodies' configs (robot_agent/body/board_config.*,
// epuck_spi_config.*, pipuck_config.*) and the camera's (camera_config.*).
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>

namespace swarm::camera::yaml {

// Where a node came from: "FILE:LINE" (1-based line).
inline std::string Where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

// Throws std::invalid_argument("FILE:LINE: PATH: MESSAGE").
[[noreturn]] inline void Fail(const std::string& file, const YAML::Node& node, const std::string& path,
                              const std::string& message) {
  throw std::invalid_argument(Where(file, node) + ": " + path + ": " + message);
}

// A mapping (or absent/null: treated as empty); anything else fails.
inline void RequireMap(const std::string& file, const YAML::Node& node, const std::string& path) {
  if (node && !node.IsNull() && !node.IsMap()) Fail(file, node, path, "must be a mapping");
}

// Every key of `node` must be in `known`.
inline void RejectUnknownKeys(const std::string& file, const YAML::Node& node, const std::string& path,
                              std::initializer_list<const char*> known) {
  if (!node || !node.IsMap()) return;
  const std::set<std::string> allowed(known.begin(), known.end());
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
      Fail(file, kv.first, path.empty() ? key : path + "." + key, "unknown key (known: " + list + ")");
    }
  }
}

// Reads node[key] into `value` if present (keeps the default otherwise).
template <typename T>
void Read(const std::string& file, const YAML::Node& node, const std::string& path, const char* key, T& value) {
  if (!node || !node.IsMap()) return;
  const YAML::Node child = node[key];
  if (!child) return;
  const std::string full = path.empty() ? key : path + "." + key;
  if (!child.IsScalar()) Fail(file, child, full, "must be a scalar");
  try {
    value = child.as<T>();
  } catch (const YAML::Exception&) {
    Fail(file, child, full, "cannot read '" + child.Scalar() + "' as the expected type");
  }
}

// Re-throws a validation error ("motion.axle_m = -1: must be > 0") prefixed
// with FILE:LINE of the key it names, found by walking `root` along the
// dotted path before the first ' ', ':' or '/'; the deepest existing node
// gives the line.
[[noreturn]] inline void RethrowAtKey(const std::string& file, const YAML::Node& root, const std::exception& error) {
  const std::string what = error.what();
  std::string rest = what.substr(0, what.find_first_of(" :/"));
  YAML::Node where;  // Node::reset, never operator= (that overwrites the node referred to)
  where.reset(root);
  while (!rest.empty() && where.IsMap()) {
    const std::size_t dot = rest.find('.');
    const std::string key = rest.substr(0, dot);
    if (!where[key]) break;
    where.reset(where[key]);
    rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
  }
  throw std::invalid_argument(Where(file, where) + ": " + what);
}

// Runs `validate()`, the check of values read from `root`; a
// std::invalid_argument it throws is re-thrown at the line of the key it
// names (RethrowAtKey): "robot.yaml:12: motion.axle_m = -1: must be > 0".
template <typename Validate>
void ValidateAtKey(const std::string& file, const YAML::Node& root, Validate validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    RethrowAtKey(file, root, e);
  }
}

// Loads a YAML file; a syntax error names the file and line.
inline YAML::Node LoadFile(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(file + ": cannot open");
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace swarm::camera::yaml
