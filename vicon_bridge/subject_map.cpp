#include "vicon_bridge/subject_map.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "common/yaml_file.h"

namespace swarm::vicon {
namespace {

std::string Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

std::string Where(const std::string& path, const YAML::Node& node, const std::string& key) {
  // yaml-cpp marks are 0-based.
  return path + ":" + std::to_string(node.Mark().line + 1) + ": " + key;
}

}  // namespace

bool IsValidSubjectName(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (c < 0x20 || c > 0x7e) return false;
  }
  return true;
}

void SubjectMap::AddEntry(std::string_view entry) {
  const auto eq = entry.find('=');
  if (eq == std::string_view::npos) {
    throw std::invalid_argument("--map '" + std::string(entry) + "': expected VICON_NAME=PUBLISHED_NAME");
  }
  Add(Trim(entry.substr(0, eq)), Trim(entry.substr(eq + 1)), "--map '" + std::string(entry) + "'");
}

void SubjectMap::Add(const std::string& vicon_name, const std::string& published_name, const std::string& where) {
  if (!IsValidSubjectName(vicon_name)) {
    throw std::invalid_argument(where + ": Vicon subject name must be non-empty printable ASCII");
  }
  if (!IsValidSubjectName(published_name)) {
    throw std::invalid_argument(where + ": published subject name must be non-empty printable ASCII");
  }
  if (auto it = map_.find(vicon_name); it != map_.end() && it->second != published_name) {
    throw std::invalid_argument(where + ": Vicon subject '" + vicon_name + "' is already mapped to '" +
                                it->second + "'");
  }
  if (auto it = reverse_.find(published_name); it != reverse_.end() && it->second != vicon_name) {
    throw std::invalid_argument(where + ": published name '" + published_name + "' is already used by '" +
                                it->second + "'");
  }
  map_[vicon_name] = published_name;
  reverse_[published_name] = vicon_name;
}

void SubjectMap::LoadYamlFile(const std::string& path) {
  const YAML::Node root = common::LoadYamlFile(path, "cannot open the subject map file");
  if (!root.IsMap()) {
    throw std::invalid_argument(path + ": expected a map with a 'subjects' key");
  }
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "subjects" && key != "pass_unmapped") {
      throw std::invalid_argument(Where(path, kv.first, key) + ": unknown key (expected 'subjects', 'pass_unmapped')");
    }
  }
  const YAML::Node subjects = root["subjects"];
  if (!subjects || !subjects.IsMap()) {
    throw std::invalid_argument(path + ": 'subjects' must be a map of Vicon name: published name");
  }
  for (const auto& kv : subjects) {
    const std::string vicon_name = kv.first.as<std::string>();
    if (!kv.second.IsScalar()) {
      throw std::invalid_argument(Where(path, kv.second, "subjects." + vicon_name) +
                                  ": expected a published subject name");
    }
    Add(vicon_name, kv.second.as<std::string>(), Where(path, kv.first, "subjects." + vicon_name));
  }
  if (const YAML::Node pass = root["pass_unmapped"]) {
    try {
      pass_unmapped_ = pass.as<bool>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(Where(path, pass, "pass_unmapped") + ": expected true or false");
    }
  }
}

std::optional<std::string> SubjectMap::Map(const std::string& vicon_name) const {
  if (auto it = map_.find(vicon_name); it != map_.end()) return it->second;
  if (map_.empty() || pass_unmapped_) return vicon_name;
  return std::nullopt;
}

std::vector<std::string> SubjectMap::MappedViconNames() const {
  std::vector<std::string> names;
  for (const auto& [vicon, published] : map_) names.push_back(vicon);
  return names;
}

}  // namespace swarm::vicon
