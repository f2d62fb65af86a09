#include "spec/spec_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <set>

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "common/angles.h"
#include "spec/sim_spec_builder.h"
#include "spec/yaml_map.h"
#include "robot_agent/agent/calibration_file.h"
#include "robot_agent/controller/params_table.h"
#include "sim_agents/arena.h"
#include "sim_agents/sim_spec.h"

namespace swarm::spec {

namespace {

constexpr double kMaxArena_m = 100.0;

bool ValidName(const std::string& s, bool allow_dot) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || (allow_dot && c == '.');
    if (!ok) return false;
  }
  return true;
}

// [x, y] in metres; `key` is relative to `owner`.
Point2 ParsePoint(const YamlMap& owner, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 2 || !n[0].IsScalar() || !n[1].IsScalar()) {
    owner.FailAt(n, key, "expected a point [x_m, y_m]");
  }
  Point2 p;
  try {
    p.x_m = n[0].as<double>();
    p.y_m = n[1].as<double>();
  } catch (const YAML::Exception&) {
    owner.FailAt(n, key, "expected a point of two numbers [x_m, y_m]");
  }
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || std::abs(p.x_m) > kMaxArena_m ||
      std::abs(p.y_m) > kMaxArena_m) {
    owner.FailAt(n, key, "point coordinates must be finite and within +/-100 m");
  }
  return p;
}

std::vector<Point2> ParsePolygon(const YamlMap& owner, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() < 3) owner.FailAt(n, key, "expected a polygon: a list of at least 3 [x_m, y_m] points");
  std::vector<Point2> poly;
  for (size_t i = 0; i < n.size(); ++i) poly.push_back(ParsePoint(owner, n[i], key + "[" + std::to_string(i) + "]"));
  // Checked here too (sim::Arena does) so the message names the YAML line.
  if (std::abs(sim::SignedArea(sim::ToPolygon(poly))) < 1e-9) owner.FailAt(n, key, "polygon has zero area");
  return poly;
}

void ParseArena(YamlMap m, Arena* arena) {
  if (!m.Has("shape")) m.Fail("shape", "missing required key");
  const std::string shape = *m.Choice("shape", {"rectangle", "dead_end", "polygon"});
  if (shape == "polygon") {
    arena->kind = ArenaShape::Kind::kPolygon;
    arena->outer = ParsePolygon(m, m.Require("outer"), "outer");
  } else if (shape == "rectangle") {
    arena->kind = ArenaShape::Kind::kRectangle;
    if (!m.Has("width_m") && !m.Has("width_mm") && !m.Has("width_cm")) m.Fail("width_m", "missing required key");
    if (!m.Has("height_m") && !m.Has("height_mm") && !m.Has("height_cm")) m.Fail("height_m", "missing required key");
    arena->width_m = *m.Quantity("width", Dimension::kLength, 0.05, kMaxArena_m);
    arena->height_m = *m.Quantity("height", Dimension::kLength, 0.05, kMaxArena_m);
  } else {
    arena->kind = ArenaShape::Kind::kDeadEnd;
    if (!m.Has("theta_deg") && !m.Has("theta_rad")) m.Fail("theta_deg", "missing required key");
    arena->dead_end_wedge = m.Choice("variant", {"corner", "wedge"}).value_or("corner") == "wedge";
    if (arena->dead_end_wedge) {
      arena->theta_rad = *m.Quantity("theta", Dimension::kAngle, 0.0, kPi * 179.0 / 180.0);
      arena->mouth_width_m =
          m.Quantity("mouth_width", Dimension::kLength, 0.08, kMaxArena_m).value_or(arena->mouth_width_m);
      arena->depth_m = m.Quantity("depth", Dimension::kLength, 0.01, kMaxArena_m).value_or(arena->depth_m);
      arena->entry_length_m =
          m.Quantity("entry_length", Dimension::kLength, 0.08, kMaxArena_m).value_or(arena->entry_length_m);
    } else {
      arena->theta_rad = *m.Quantity("theta", Dimension::kAngle, 0.0, kPi * 89.0 / 180.0);
      arena->wall_length_m =
          m.Quantity("wall_length", Dimension::kLength, 0.1, kMaxArena_m).value_or(arena->wall_length_m);
      arena->back_m = m.Quantity("back", Dimension::kLength, 0.1, kMaxArena_m).value_or(arena->back_m);
    }
  }
  if (m.Has("obstacles")) {
    const YAML::Node obs = m.Take("obstacles");
    if (!obs.IsSequence()) m.FailAt(obs, "obstacles", "expected a list of polygons");
    for (size_t i = 0; i < obs.size(); ++i) {
      arena->obstacles.push_back(ParsePolygon(m, obs[i], "obstacles[" + std::to_string(i) + "]"));
    }
  }
  m.RejectUnknown();
  // The polygon from the simulator's geometry (one definition of a dead end),
  // which also checks self-crossing and obstacles outside the outer polygon.
  try {
    const sim::Arena built = sim::BuildArena(*arena);
    arena->outer.clear();
    for (const sim::Vec2& p : built.outer()) arena->outer.push_back({p.x, p.y});
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const size_t colon = what.find(": ");
    const std::string field = colon == std::string::npos ? "" : what.substr(0, colon);
    const std::string key = field.rfind("arena.", 0) == 0 ? field.substr(6) : field == "arena" ? "" : field;
    if (!key.empty() && m.Has(key)) m.Fail(key, what.substr(colon + 2));
    m.Fail("", colon == std::string::npos ? what : what.substr(colon + 2));
  }
  arena->x_min_m = arena->y_min_m = 1e300;
  arena->x_max_m = arena->y_max_m = -1e300;
  for (const Point2& p : arena->outer) {
    arena->x_min_m = std::min(arena->x_min_m, p.x_m);
    arena->y_min_m = std::min(arena->y_min_m, p.y_m);
    arena->x_max_m = std::max(arena->x_max_m, p.x_m);
    arena->y_max_m = std::max(arena->y_max_m, p.y_m);
  }
}

Dimension DimensionOf(controller::ParamUnit unit) {
  using U = controller::ParamUnit;
  switch (unit) {
    case U::kRadian: return Dimension::kAngle;
    case U::kRadianPerSecond: return Dimension::kAngularRate;
    case U::kMetrePerSecond: return Dimension::kSpeed;
    case U::kSecond: return Dimension::kTime;
    case U::kMetre:
    case U::kNone: break;
  }
  return Dimension::kLength;
}

// One controller field as the table (controller/params_table.h) describes it.
void ParseControllerField(YamlMap& m, const controller::ParamField& f, wire::ControllerParams* c) {
  using K = controller::ParamKind;
  switch (f.kind) {
    case K::kReal: {
      const std::optional<double> v = f.unit == controller::ParamUnit::kNone
                                          ? m.Number(f.spec_key, f.spec_min, f.spec_max)
                                          : m.Quantity(f.spec_key, DimensionOf(f.unit), f.spec_min, f.spec_max);
      if (v) f.set(*c, *v);
      return;
    }
    case K::kInteger:
      if (auto v = m.Integer(f.spec_key, static_cast<int64_t>(f.spec_min), static_cast<int64_t>(f.spec_max))) {
        f.set(*c, static_cast<double>(*v));
      }
      return;
    case K::kBool:
      if (auto v = m.Bool(f.spec_key)) f.set(*c, *v ? 1.0 : 0.0);
      return;
    case K::kEnum: {
      // A spec spells an enumerator in lower case ("turn_back").
      std::vector<std::string> choices;
      for (const char* name : f.enumerators) {
        std::string lower(name);
        for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        choices.push_back(lower);
      }
      if (auto v = m.Choice(f.spec_key, choices)) {
        const auto at = std::find(choices.begin(), choices.end(), *v);
        f.set(*c, static_cast<double>(at - choices.begin()));
      }
      return;
    }
  }
}

void ParseController(YamlMap m, wire::ControllerParams* c) {
  for (const controller::ParamField& field : controller::ControllerParamFields()) ParseControllerField(m, field, c);
  if (c->step_min_m > c->step_max_m) {
    m.Fail(m.Has("step_min_mm") ? "step_min_mm" : m.Has("step_min_cm") ? "step_min_cm" : "step_min_m",
           "step_min (" + FormatNumber(c->step_min_m) + " m) exceeds step_max (" + FormatNumber(c->step_max_m) + " m)");
  }
  m.RejectUnknown();
}

void ParseRobot(YamlMap m, RobotSlot* slot) {
  if (!m.Has("id")) m.Fail("id", "missing required key");
  slot->id = *m.String("id");
  if (!ValidName(slot->id, false)) m.Fail("id", "robot id must be 1-64 characters of [A-Za-z0-9_-], got '" + slot->id + "'");
  if (!m.Has("mode")) m.Fail("mode", "missing required key");
  slot->mode = *m.Choice("mode", kSlotModeNames);
  slot->mocap_subject = m.String("mocap_subject").value_or(slot->id);
  if (slot->mocap_subject.empty()) m.Fail("mocap_subject", "must not be empty");
  if (m.Has("start")) {
    YamlMap s(m.Take("start"), m.KeyPath("start"), m.file());
    if (!s.Has("x_m") && !s.Has("x_mm") && !s.Has("x_cm")) s.Fail("x_m", "missing required key");
    if (!s.Has("y_m") && !s.Has("y_mm") && !s.Has("y_cm")) s.Fail("y_m", "missing required key");
    slot->start_pose_W.x_m = *s.Quantity("x", Dimension::kLength, -kMaxArena_m, kMaxArena_m);
    slot->start_pose_W.y_m = *s.Quantity("y", Dimension::kLength, -kMaxArena_m, kMaxArena_m);
    slot->start_pose_W.yaw_rad = s.Quantity("yaw", Dimension::kAngle, -2.0 * kPi, 2.0 * kPi).value_or(0.0);
    slot->has_start_pose = true;
    s.RejectUnknown();
  }
  m.RejectUnknown();
}

void ParseMocap(YamlMap m, MocapSource* mocap) {
  if (!m.Has("source")) m.Fail("source", "missing required key");
  const std::string source = *m.Choice("source", {"sim", "vicon"});
  mocap->kind = source == "sim" ? MocapKind::kSim : MocapKind::kVicon;
  mocap->rate_hz = m.Number("rate_hz", 1.0, 2000.0).value_or(mocap->rate_hz);
  if (mocap->kind == MocapKind::kSim) {
    if (std::abs(100.0 / mocap->rate_hz - std::round(100.0 / mocap->rate_hz)) > 1e-9) {
      m.Fail("rate_hz", "a simulated mocap rate must divide the 100 Hz world tick (100, 50, 25, 20, 10, ...)");
    }
    mocap->noise_xy_m = m.Quantity("noise_xy", Dimension::kLength, 0.0, 0.1).value_or(0.0);
    mocap->noise_yaw_rad = m.Quantity("noise_yaw", Dimension::kAngle, 0.0, 0.5).value_or(0.0);
    mocap->dropout_prob = m.Number("dropout_prob", 0.0, 0.99).value_or(0.0);
    mocap->occlusion_rate_hz = m.Number("occlusion_rate_hz", 0.0, 100.0).value_or(0.0);
    mocap->occlusion_mean_s = m.Quantity("occlusion_mean", Dimension::kTime, 0.0, 60.0).value_or(mocap->occlusion_mean_s);
  } else {
    if (!m.Has("vicon")) m.Fail("vicon", "missing required key (mocap source vicon needs vicon: {host, port})");
    YamlMap v(m.Take("vicon"), m.KeyPath("vicon"), m.file());
    mocap->vicon.host = v.String("host").value_or(mocap->vicon.host);
    if (mocap->vicon.host.empty()) v.Fail("host", "must not be empty");
    mocap->vicon.port = static_cast<int>(v.Integer("port", 1, 65535).value_or(mocap->vicon.port));
    mocap->vicon.command = v.String("command").value_or("");
    v.RejectUnknown();
  }
  m.RejectUnknown();
}

void ParseStop(YamlMap m, StopCondition* stop) {
  stop->coverage = m.Number("coverage", 0.0, 1.0).value_or(0.0);
  stop->duration_s = m.Quantity("duration", Dimension::kTime, 0.0, 7.0 * 86400.0).value_or(0.0);
  if (stop->coverage <= 0.0 && stop->duration_s <= 0.0) {
    m.Fail("duration_s", "missing required key: give duration_s and/or coverage (> 0)");
  }
  m.RejectUnknown();
}

// sim.speed, the old name of sim.time_factor, is still read, with a warning
// naming the file and line the first time a file (a sweep loads its spec once
// a trial) uses it in this process.
const char* TimeFactorKey(YamlMap& m) {
  if (!m.Has("speed")) return "time_factor";
  if (m.Has("time_factor")) m.Fail("speed", "sim.speed is the old name of sim.time_factor: give only time_factor");
  static std::mutex mutex;
  static std::set<std::string> warned_files;
  const std::lock_guard<std::mutex> lock(mutex);
  if (warned_files.insert(m.file()).second) {
    spdlog::warn("{}:{}: sim.speed is deprecated, call it sim.time_factor (same values)", m.file(),
                 std::max(0, m.node()["speed"].Mark().line) + 1);
  }
  return "speed";
}

void ParseSim(YamlMap m, SimSettings* sim) {
  const char* time_factor = TimeFactorKey(m);
  if (m.Has(time_factor)) {
    const YAML::Node v = m.node()[time_factor];
    if (v.IsScalar() && v.Scalar() == "max") {
      m.Take(time_factor);
      sim->time_factor = 0.0;  // as fast as possible
    } else {
      sim->time_factor = *m.Number(time_factor, 0.01, 10000.0);
    }
  }
  if (auto v = m.Integer("seed", 0, INT64_MAX)) sim->seed = static_cast<uint64_t>(*v);
  sim->error_model = m.Choice("errors", {"none", "default"}).value_or(sim->error_model);
  sim->lux = m.Number("lux", 1.0, 100000.0).value_or(sim->lux);
  sim->ir_profile = m.Choice("ir_profile", {"webots", "thesis"}).value_or(sim->ir_profile);
  sim->camera_latency_s =
      m.Quantity("camera_latency", Dimension::kTime, 0.0, 10.0).value_or(sim->camera_latency_s);
  sim->telemetry_rate_hz = m.Number("telemetry_rate_hz", 1.0, 100.0).value_or(sim->telemetry_rate_hz);
  if (auto v = m.Integer("robot_errors_seed", 0, INT64_MAX)) sim->robot_errors_seed = static_cast<uint64_t>(*v);
  if (auto v = m.Choice("remote_bodies", {"lockstep", "realtime"})) {
    sim->remote_bodies = *v;
    if (*v == "realtime" && sim->time_factor != 1.0) {
      m.Fail("remote_bodies", "realtime runs the world in real time: needs sim.time_factor 1 (is " +
                                  (sim->time_factor > 0 ? std::to_string(sim->time_factor) : std::string("max")) + ")");
    }
  }
  m.RejectUnknown();
}

// calibration: FILE, relative to the spec's folder. The file's own errors
// (FILE:LINE: robots.ID.MODE.KEY ...) are reported at the spec's key.
void ParseCalibration(YamlMap& m, const std::string& file, TrialSpec* spec) {
  const YAML::Node node = m.node()["calibration"];
  const std::string given = *m.String("calibration");
  std::filesystem::path path(given);
  if (path.is_relative() && file != "<string>") path = std::filesystem::path(file).parent_path() / path;
  try {
    spec->calibration_path = path.string();
    spec->calibrations = agent::LoadCalibrationFile(path.string()).ToWire();
  } catch (const std::invalid_argument& e) {
    m.FailAt(node, "calibration", e.what());
  }
}

void ParseDds(YamlMap m, const std::string& file, DdsSettings* dds) {
  dds->vendor = m.Choice("vendor", {"fastdds", "cyclonedds"}).value_or(dds->vendor);
  dds->domain = static_cast<int>(m.Integer("domain", 0, 232).value_or(dds->domain));
  dds->config_file = m.String("config").value_or("");
  if (const std::optional<std::string> keys = m.String("security"); keys && !keys->empty()) {
    std::filesystem::path path(*keys);
    if (path.is_relative() && file != "<string>") path = std::filesystem::path(file).parent_path() / path;
    dds->security_dir = path.string();
    // The secured domain ids are those of the lab's governance (keys.h).
    if (dds->domain > 230) m.Fail("domain", "a secured trial needs a domain id in 0..230");
  }
  m.RejectUnknown();
}

void ParseAnalysis(YamlMap m, const Arena& arena, AnalysisSettings* analysis) {
  analysis->wall_clearance_m =
      m.Quantity("wall_clearance", Dimension::kLength, 0.0, 0.2).value_or(analysis->wall_clearance_m);
  const double smaller_side_m = std::min(arena.x_max_m - arena.x_min_m, arena.y_max_m - arena.y_min_m);
  if (2.0 * analysis->wall_clearance_m >= smaller_side_m) {
    m.Fail("wall_clearance_mm", "must be less than half the arena's smaller side (" +
                                    std::to_string(smaller_side_m * 1000.0 / 2.0) + " mm): nothing would be left to cover");
  }
  m.RejectUnknown();
}

// An optional section given but empty ("controller:" alone) means all defaults.
bool HasSection(YamlMap& m, const char* key) {
  if (!m.Has(key)) return false;
  if (m.node()[key].IsNull()) {
    m.Take(key);
    return false;
  }
  return true;
}

// The YAML node a simulator field path ("robots[2].start", "arena.depth_m")
// points at, or the deepest existing node on the way.
YAML::Node NodeAtPath(const YAML::Node& root, const std::string& path) {
  // Tokens: names and [index]es.
  std::vector<std::string> tokens;
  std::string cur;
  for (char c : path) {
    if (c == '.' || c == '[' || c == ']') {
      if (!cur.empty()) tokens.push_back(cur);
      cur.clear();
      if (c == '[') cur = "[";
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) tokens.push_back(cur);
  YAML::Node node;
  node.reset(root);  // reset(): rebind; operator= would overwrite the tree
  for (const std::string& t : tokens) {
    YAML::Node next;
    if (t[0] == '[') {
      const size_t index = std::strtoul(t.c_str() + 1, nullptr, 10);
      if (!node.IsSequence() || index >= node.size()) return node;
      next.reset(static_cast<const YAML::Node&>(node)[index]);
    } else {
      if (!node.IsMap() || !static_cast<const YAML::Node&>(node)[t]) return node;
      next.reset(static_cast<const YAML::Node&>(node)[t]);
    }
    node.reset(next);
  }
  return node;
}

// Places the slots without a start pose (seeded, clear of walls and each
// other) and checks the whole world with the simulator's own validation, so
// a spec that loads is a spec the simulator accepts.
void PlaceAndValidate(const YAML::Node& root, const std::string& file, TrialSpec* spec) {
  try {
    PlaceRobots(spec);
    std::vector<std::string> all;
    for (const RobotSlot& slot : spec->robots) all.push_back(slot.id);
    sim::Validate(BuildSimSpec(*spec, all, "validate"));
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const size_t colon = what.find(": ");
    std::string field = colon == std::string::npos ? "" : what.substr(0, colon);
    // The simulator names its own sections; map the ones that differ.
    if (field.rfind("camera.lux", 0) == 0) field = "sim.lux";
    const YAML::Mark mark = NodeAtPath(root, field).Mark();
    throw SpecError(file, std::max(0, mark.line) + 1, std::max(0, mark.column) + 1, field,
                    colon == std::string::npos ? what : what.substr(colon + 2));
  }
}

TrialSpec Parse(const YAML::Node& root, const std::string& text, const std::string& file) {
  TrialSpec spec;
  spec.source_path = file;
  spec.text = text;
  if (!root.IsDefined() || root.IsNull()) throw SpecError(file, 1, 1, "", "the spec is empty");
  YamlMap m(root, "", file);
  if (!m.Has("trial")) m.Fail("trial", "missing required key");
  spec.name = *m.String("trial");
  if (!ValidName(spec.name, true)) m.Fail("trial", "trial name must be 1-64 characters of [A-Za-z0-9_.-], got '" + spec.name + "'");
  ParseArena(YamlMap(m.Require("arena"), "arena", file), &spec.arena);

  const YAML::Node robots = m.Require("robots");
  if (!robots.IsSequence() || robots.size() == 0) m.FailAt(robots, "robots", "expected a non-empty list of robot slots");
  for (size_t i = 0; i < robots.size(); ++i) {
    RobotSlot slot;
    const std::string path = "robots[" + std::to_string(i) + "]";
    ParseRobot(YamlMap(robots[i], path, file), &slot);
    for (const RobotSlot& other : spec.robots) {
      if (other.id == slot.id) m.FailAt(robots[i], path + ".id", "duplicate robot id '" + slot.id + "'");
      if (other.mocap_subject == slot.mocap_subject) {
        m.FailAt(robots[i], path + ".mocap_subject", "mocap subject '" + slot.mocap_subject + "' already used by " + other.id);
      }
    }
    spec.robots.push_back(slot);
  }
  if (HasSection(m, "mocap")) ParseMocap(YamlMap(m.Take("mocap"), "mocap", file), &spec.mocap);
  if (HasSection(m, "controller")) ParseController(YamlMap(m.Take("controller"), "controller", file), &spec.controller);
  ParseStop(YamlMap(m.Require("stop"), "stop", file), &spec.stop);
  if (HasSection(m, "sim")) ParseSim(YamlMap(m.Take("sim"), "sim", file), &spec.sim);
  if (HasSection(m, "dds")) ParseDds(YamlMap(m.Take("dds"), "dds", file), file, &spec.dds);
  if (HasSection(m, "analysis")) ParseAnalysis(YamlMap(m.Take("analysis"), "analysis", file), spec.arena, &spec.analysis);
  spec.log_path = m.String("log_path").value_or("");
  spec.discovery_timeout_s = m.Quantity("discovery_timeout", Dimension::kTime, 0.0, 3600.0).value_or(spec.discovery_timeout_s);
  spec.on_robot_lost = m.Choice("on_robot_lost", kLostRobotPolicyNames).value_or(spec.on_robot_lost);
  spec.coverage_cell_m = m.Quantity("coverage_cell", Dimension::kLength, 1e-3, 0.5).value_or(spec.coverage_cell_m);
  if (m.Has("calibration")) ParseCalibration(m, file, &spec);
  m.RejectUnknown();
  PlaceAndValidate(root, file, &spec);
  return spec;
}

}  // namespace

TrialSpec ParseTrialSpec(const std::string& text, const std::string& source_name) {
  const YAML::Node root = ParseSpecYaml(text, source_name);
  try {
    return Parse(root, text, source_name);
  } catch (const SpecError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw SpecError(source_name, e.mark.line + 1, e.mark.column + 1, "", e.msg);
  }
}

TrialSpec LoadTrialSpec(const std::string& path) { return ParseTrialSpec(ReadSpecFile(path), path); }

}  // namespace swarm::spec
