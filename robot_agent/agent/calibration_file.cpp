#include "robot_agent/agent/calibration_file.h"

#include <algorithm>
#include <cstdio>
#include <span>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "common/yaml_file.h"
#include "robot_agent/controller/odometry.h"

namespace swarm::agent {
namespace {

using wire::OdometryMode;

// Error prefix for a node: "FILE:LINE: robots.epuck1.time.turn_scale".
struct Where {
  const std::string& path;
  std::string Of(const YAML::Node& n, const std::string& key) const {
    return path + ":" + std::to_string(n.Mark().line + 1) + ": " + key;
  }
};

double Number(const YAML::Node& n, const Where& w, const std::string& key) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(w.Of(n, key) + ": must be a number");
  }
}

int Count(const YAML::Node& n, const Where& w, const std::string& key) {
  try {
    const int v = n.as<int>();
    if (v >= 0) return v;
  } catch (const YAML::Exception&) {
  }
  throw std::invalid_argument(w.Of(n, key) + ": must be a count (integer >= 0)");
}

void RequireMap(const YAML::Node& n, const Where& w, const std::string& key) {
  if (!n.IsMap()) throw std::invalid_argument(w.Of(n, key) + ": must be a map");
}

// A key of a sub-map of an entry and the member it fills.
template <typename T>
using Field = std::pair<const char*, T CalibrationEntry::*>;

// `sd:` and `segments:`.
constexpr Field<double> kSdFields[] = {{"distance_scale", &CalibrationEntry::distance_scale_sd},
                                       {"turn_scale", &CalibrationEntry::turn_scale_sd},
                                       {"curvature_rad_per_m", &CalibrationEntry::curvature_rad_per_m_sd}};
constexpr Field<int> kSegmentFields[] = {{"straight", &CalibrationEntry::straight_segments},
                                         {"turn", &CalibrationEntry::turn_segments},
                                         {"dropped", &CalibrationEntry::dropped_segments}};

// A map of the fields `fields` names, each read with `read`; any other key is
// an error.
template <typename T>
void ReadFields(const YAML::Node& n, const Where& w, const std::string& key, std::span<const Field<T>> fields,
                T (*read)(const YAML::Node&, const Where&, const std::string&), CalibrationEntry& e) {
  RequireMap(n, w, key);
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    const std::string full = key + "." + k;
    const auto field = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return k == f.first; });
    if (field == fields.end()) throw std::invalid_argument(w.Of(kv.first, full) + ": unknown key");
    e.*(field->second) = read(kv.second, w, full);
  }
}

CalibrationEntry ReadEntry(const YAML::Node& n, const Where& w, const std::string& key) {
  RequireMap(n, w, key);
  CalibrationEntry e;
  bool have_distance = false, have_turn = false, have_curvature = false;
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    const std::string full = key + "." + k;
    const YAML::Node& v = kv.second;
    if (k == "distance_scale") {
      e.calibration.distance_scale = Number(v, w, full);
      have_distance = true;
    } else if (k == "turn_scale") {
      e.calibration.turn_scale = Number(v, w, full);
      have_turn = true;
    } else if (k == "curvature_rad_per_m") {
      e.calibration.curvature_rad_per_m = Number(v, w, full);
      have_curvature = true;
    } else if (k == "sd") {
      ReadFields<double>(v, w, full, kSdFields, Number, e);
    } else if (k == "segments") {
      ReadFields<int>(v, w, full, kSegmentFields, Count, e);
    } else if (k == "fitted_from") {
      if (!v.IsSequence()) throw std::invalid_argument(w.Of(v, full) + ": must be a list of log paths");
      for (const auto& f : v) e.fitted_from.push_back(f.as<std::string>());
    } else if (k == "wheel_diameter_left_mm") {
      e.wheel_diameter_left_mm = Number(v, w, full);
    } else if (k == "wheel_diameter_right_mm") {
      e.wheel_diameter_right_mm = Number(v, w, full);
    } else if (k == "wheelbase_mm") {
      e.wheelbase_mm = Number(v, w, full);
    } else {
      throw std::invalid_argument(w.Of(kv.first, full) + ": unknown key");
    }
  }
  if (!have_distance || !have_turn || !have_curvature) {
    throw std::invalid_argument(w.Of(n, key) +
                                ": needs distance_scale, turn_scale and curvature_rad_per_m");
  }
  try {
    controller::ValidatedCalibration(e.calibration);
  } catch (const std::invalid_argument& err) {
    // "OdometryCalibration.turn_scale = -1: ..." -> "robots.ID.MODE.turn_scale = -1: ..."
    // at the line of the field that failed.
    std::string msg = err.what();
    const std::string prefix = "OdometryCalibration.";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    const YAML::Node field = n[msg.substr(0, msg.find(' '))];
    throw std::invalid_argument(w.Of(field ? field : n, key) + "." + msg);
  }
  return e;
}

std::optional<OdometryMode> ModeOf(const std::string& key) {
  if (key == "time") return OdometryMode::kTime;
  if (key == "encoder") return OdometryMode::kEncoder;
  return std::nullopt;
}

}  // namespace

const char* OdometryModeKey(OdometryMode mode) { return mode == OdometryMode::kEncoder ? "encoder" : "time"; }

std::optional<wire::OdometryCalibration> CalibrationFile::Find(const std::string& robot_id, OdometryMode mode) const {
  const auto robot = robots.find(robot_id);
  if (robot == robots.end()) return std::nullopt;
  const auto entry = robot->second.find(mode);
  if (entry == robot->second.end()) return std::nullopt;
  return entry->second.calibration;
}

std::vector<wire::RobotCalibration> CalibrationFile::ToWire() const {
  std::vector<wire::RobotCalibration> out;
  for (const auto& [id, modes] : robots) {
    for (const auto& [mode, entry] : modes) out.push_back({id, mode, entry.calibration});
  }
  return out;
}

CalibrationFile LoadCalibrationFile(const std::string& path) {
  const YAML::Node root = common::LoadYamlFile(path, "cannot read calibration file");
  const Where w{path};
  if (!root.IsMap()) throw std::invalid_argument(path + ": a calibration file is a map with version: and robots:");
  if (!root["version"]) throw std::invalid_argument(path + ": version: missing (this reader knows version 1)");
  if (!root["robots"]) throw std::invalid_argument(path + ": robots: missing");
  CalibrationFile file;
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k == "version") {
      if (Count(kv.second, w, "version") != CalibrationFile::kVersion) {
        throw std::invalid_argument(w.Of(kv.second, "version") + " = " + kv.second.as<std::string>() +
                                    ": this reader knows version 1");
      }
    } else if (k == "robots") {
      RequireMap(kv.second, w, "robots");
      for (const auto& robot : kv.second) {
        const std::string id = robot.first.as<std::string>();
        const std::string rkey = "robots." + id;
        RequireMap(robot.second, w, rkey);
        for (const auto& m : robot.second) {
          const std::string mkey = m.first.as<std::string>();
          const std::optional<OdometryMode> mode = ModeOf(mkey);
          if (!mode) throw std::invalid_argument(w.Of(m.first, rkey + "." + mkey) + ": must be time or encoder");
          file.robots[id][*mode] = ReadEntry(m.second, w, rkey + "." + mkey);
        }
      }
    } else {
      throw std::invalid_argument(w.Of(kv.first, k) + ": unknown key (version, robots)");
    }
  }
  return file;
}

std::string CalibrationFileText(const CalibrationFile& file) {
  std::ostringstream out;
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  out << "# Odometry calibration (swarm-gs calibrate). Applied per robot and odometry mode:\n"
         "#   ds' = distance_scale * ds; dyaw' = turn_scale * dyaw + curvature_rad_per_m * ds'\n"
         "# robot_agent --calibration FILE, or a trial spec's calibration: FILE.\n"
      << "version: " << CalibrationFile::kVersion << "\n"
      << "robots:\n";
  for (const auto& [id, modes] : file.robots) {
    out << "  " << id << ":\n";
    for (const auto& [mode, e] : modes) {
      out << "    " << OdometryModeKey(mode) << ":\n"
          << "      distance_scale: " << num(e.calibration.distance_scale) << "       # true / believed distance\n"
          << "      turn_scale: " << num(e.calibration.turn_scale) << "           # true / believed turn\n"
          << "      curvature_rad_per_m: " << num(e.calibration.curvature_rad_per_m)
          << "  # heading drift per metre straight, CCW positive\n"
          << "      sd: {distance_scale: " << num(e.distance_scale_sd) << ", turn_scale: " << num(e.turn_scale_sd)
          << ", curvature_rad_per_m: " << num(e.curvature_rad_per_m_sd) << "}\n"
          << "      segments: {straight: " << e.straight_segments << ", turn: " << e.turn_segments
          << ", dropped: " << e.dropped_segments << "}\n";
      out << "      fitted_from: [";
      for (size_t i = 0; i < e.fitted_from.size(); ++i) {
        YAML::Emitter quoted;  // a path may hold YAML's special characters
        quoted << YAML::DoubleQuoted << e.fitted_from[i];
        out << (i ? ", " : "") << quoted.c_str();
      }
      out << "]\n";
      if (mode == OdometryMode::kEncoder && e.wheelbase_mm > 0.0) {
        out << "      wheel_diameter_left_mm: " << num(e.wheel_diameter_left_mm) << "\n"
            << "      wheel_diameter_right_mm: " << num(e.wheel_diameter_right_mm) << "\n"
            << "      wheelbase_mm: " << num(e.wheelbase_mm) << "\n";
      }
    }
  }
  return out.str();
}

}  // namespace swarm::agent
