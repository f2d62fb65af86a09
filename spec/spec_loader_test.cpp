#include "spec/spec_loader.h"

#include "spec/analysis_options.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

namespace swarm::spec {
namespace {

// A complete, valid spec; tests replace one line at a time.
const char* const kBase =
    "trial: t1\n"                       // 1
    "arena:\n"                          // 2
    "  shape: rectangle\n"              // 3
    "  width_m: 1.5\n"                  // 4
    "  height_m: 1.0\n"                 // 5
    "robots:\n"                         // 6
    "  - id: r1\n"                      // 7
    "    mode: auto\n"                  // 8
    "  - id: r2\n"                      // 9
    "    mode: sim\n"                   // 10
    "    start: {x_m: 0.5, y_m: 0.5, yaw_deg: 90}\n"  // 11
    "controller:\n"                     // 12
    "  impact_range_mm: 150\n"          // 13
    "  memory_time_s: 120\n"            // 14
    "stop: {coverage: 0.95, duration_s: 900}\n";  // 15

std::string ReplaceLine(const std::string& text, int line, const std::string& replacement) {
  std::string out;
  int n = 1;
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    const std::string l = text.substr(pos, end - pos);
    out += (n == line ? replacement : l) + "\n";
    pos = end + 1;
    ++n;
  }
  return out;
}

SpecError ErrorOf(const std::string& text) {
  try {
    ParseTrialSpec(text, "spec.yaml");
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return SpecError("", 0, 0, "", "");
}

TEST(SpecLoader, ParsesTheBaseSpecIntoSiUnits) {
  const TrialSpec spec = ParseTrialSpec(kBase, "spec.yaml");
  EXPECT_EQ(spec.name, "t1");
  EXPECT_EQ(spec.arena.kind, ArenaShape::Kind::kRectangle);
  ASSERT_EQ(spec.arena.outer.size(), 4u);
  EXPECT_DOUBLE_EQ(spec.arena.x_max_m, 1.5);
  EXPECT_DOUBLE_EQ(spec.arena.y_max_m, 1.0);
  ASSERT_EQ(spec.robots.size(), 2u);
  EXPECT_EQ(spec.robots[0].mode, SlotMode::kAuto);
  EXPECT_EQ(spec.robots[0].mocap_subject, "r1");
  EXPECT_FALSE(spec.robots[0].has_start_pose);
  EXPECT_TRUE(spec.robots[1].has_start_pose);
  EXPECT_NEAR(spec.robots[1].start_pose_W.yaw_rad, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(spec.controller.impact_range_m, 0.15);
  EXPECT_DOUBLE_EQ(spec.controller.memory_time_s, 120.0);
  EXPECT_DOUBLE_EQ(spec.stop.coverage, 0.95);
  EXPECT_DOUBLE_EQ(spec.stop.duration_s, 900.0);
  EXPECT_EQ(spec.dds.vendor, "fastdds");
  EXPECT_EQ(spec.text, kBase);
}

TEST(SpecLoader, UnitSuffixesConvertToSi) {
  std::string text = ReplaceLine(kBase, 14, "  memory_time_min: 2");
  text = ReplaceLine(text, 13, "  impact_range_cm: 20\n  speed_mm_s: 50\n  turn_rate_deg_s: 90\n  dead_band_rad: 0.1");
  const TrialSpec spec = ParseTrialSpec(text);
  EXPECT_DOUBLE_EQ(spec.controller.impact_range_m, 0.2);
  EXPECT_DOUBLE_EQ(spec.controller.speed_m_s, 0.05);
  EXPECT_NEAR(spec.controller.turn_rate_rad_s, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(spec.controller.dead_band_rad, 0.1);
  EXPECT_DOUBLE_EQ(spec.controller.memory_time_s, 120.0);
}

TEST(SpecLoader, ControllerDefaultsAreTheThesisValues) {
  const TrialSpec spec = ParseTrialSpec(ReplaceLine(ReplaceLine(kBase, 13, ""), 14, ""));
  EXPECT_EQ(spec.controller, wire::ControllerParams{});
}

TEST(SpecLoader, EnumsAndBooleans) {
  const TrialSpec spec = ParseTrialSpec(ReplaceLine(
      kBase, 14, "  repel: sensor_table\n  odometry: encoder\n  banned_repel_boundary: yes\n  collision_offset: appendix"));
  EXPECT_EQ(spec.controller.repel_method, wire::RepelMethod::kSensorTable);
  EXPECT_EQ(spec.controller.odometry, wire::OdometryMode::kEncoder);
  EXPECT_TRUE(spec.controller.banned_repel_boundary);
  EXPECT_EQ(spec.controller.collision_offset, wire::CollisionOffset::kAppendix);
}

TEST(SpecLoader, UnknownKeyNamesFileLineAndKey) {
  const SpecError e = ErrorOf(ReplaceLine(kBase, 14, "  memory_tme_s: 120"));
  EXPECT_EQ(e.file(), "spec.yaml");
  EXPECT_EQ(e.line(), 14);
  EXPECT_EQ(e.key(), "controller.memory_tme_s");
  EXPECT_NE(std::string(e.what()).find("spec.yaml:14:"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
}

// Errors from one change to kBase: the line, the key and a part of the
// message each names.
struct BaseSpecError {
  const char* name;
  int line;                 // the line of kBase replaced; 0: `text` is appended
  const char* text;
  const char* key;          // SpecError::key()
  int error_line;           // SpecError::line()
  const char* message_part;  // in SpecError::message(); "" for any
};

const BaseSpecError kBaseSpecErrors[] = {
    // unknown keys, unit suffixes, keys given twice
    {"UnknownUnitSuffixListsTheAcceptedOnes", 13, "  impact_range_ft: 1", "controller.impact_range_ft", 13, "_mm"},
    {"UnitlessKeyIsUnknown", 13, "  impact_range: 150", "controller.impact_range", 13, ""},
    {"UnknownTopLevelKey", 0, "durration_s: 5\n", "durration_s", 16, ""},
    {"TwoSpellingsOfOneQuantity", 13, "  impact_range_mm: 150\n  impact_range_m: 0.15", "controller.impact_range_m", 14,
     ""},
    {"DuplicateKey", 14, "  impact_range_mm: 100", "controller.impact_range_mm", 14, "twice"},
    // types
    {"WrongTypeNamesTheKey", 4, "  width_m: wide", "arena.width_m", 4, "expected a number"},
    {"QuotedNumberIsAString", 14, "  memory_time_s: \"120\"", "controller.memory_time_s", 14, ""},
    {"ListWhereMapExpected", 15, "stop: [1, 2]", "stop", 15, ""},
    // ranges and choices
    {"OutOfRangeValueShowsTheRangeInTheKeysUnit", 13, "  impact_range_mm: 9000", "controller.impact_range_mm", 13,
     "[0, 5000]"},
    {"RhoMustBeBelowOne", 14, "  rho: 1.5", "controller.rho", 14, ""},
    {"BadEnumListsChoices", 14, "  repel: bounce", "controller.repel", 14, "turn_back | heading"},
    {"StepMinAboveStepMax", 14, "  step_min_mm: 600\n  step_max_mm: 500", "controller.step_min_mm", 14, ""},
    // required keys and sections (a missing key is reported at the line where its map starts)
    {"MissingRequiredKeyNamesItsMap", 8, "", "robots[0].mode", 7, "missing required key"},
    {"MissingTopLevelSection", 15, "", "stop", 1, ""},
    {"StopNeedsDurationOrCoverage", 15, "stop: {}", "stop.duration_s", 15, ""},
    // robots
    {"DuplicateRobotId", 9, "  - id: r1", "robots[1].id", 9, ""},
    {"BadRobotMode", 10, "    mode: virtual", "robots[1].mode", 10, ""},
    {"StartOutsideTheArena", 11, "    start: {x_m: 2.5, y_m: 0.5}", "robots[1].start", 11, "outside"},
    {"OverlappingStartsAreRefused", 8, "    mode: sim\n    start: {x_m: 0.52, y_m: 0.5}", "robots[1].start", 12,
     "overlaps"},
};

// Its name, for test listings: gtest would print the struct's bytes, which
// differ from run to run and end up in ctest's test names.
void PrintTo(const BaseSpecError& c, std::ostream* os) { *os << c.name; }

class SpecLoaderError : public ::testing::TestWithParam<BaseSpecError> {};

TEST_P(SpecLoaderError, NamesTheLineAndTheKey) {
  const BaseSpecError& c = GetParam();
  const SpecError e = ErrorOf(c.line == 0 ? std::string(kBase) + c.text : ReplaceLine(kBase, c.line, c.text));
  EXPECT_EQ(e.line(), c.error_line);
  EXPECT_EQ(e.key(), c.key);
  EXPECT_NE(e.message().find(c.message_part), std::string::npos) << e.what();
}

INSTANTIATE_TEST_SUITE_P(SpecLoader, SpecLoaderError, ::testing::ValuesIn(kBaseSpecErrors),
                         [](const ::testing::TestParamInfo<BaseSpecError>& info) { return info.param.name; });

TEST(SpecLoader, YamlSyntaxErrorHasALine) {
  const SpecError e = ErrorOf(ReplaceLine(kBase, 5, "  height_m: [1.0"));
  EXPECT_GE(e.line(), 5);
  EXPECT_NE(e.message().find("YAML syntax"), std::string::npos) << e.what();
}

TEST(SpecLoader, MissingFile) {
  try {
    LoadTrialSpec("/nonexistent/spec.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/spec.yaml");
    EXPECT_NE(e.message().find("cannot read"), std::string::npos);
  }
}

TEST(SpecLoader, SimTimeFactorMaxAndDds) {
  const TrialSpec spec = ParseTrialSpec(std::string(kBase) +
                                        "sim: {time_factor: max, seed: 7, errors: none, lux: 147}\n"
                                        "dds: {vendor: cyclonedds, domain: 42}\n");
  EXPECT_EQ(spec.sim.time_factor, 0.0);
  EXPECT_EQ(spec.sim.seed, 7u);
  EXPECT_EQ(spec.sim.error_model, "none");
  EXPECT_EQ(spec.sim.lux, 147.0);
  EXPECT_EQ(spec.dds.vendor, "cyclonedds");
  EXPECT_EQ(spec.dds.domain, 42);
  const SpecError e = ErrorOf(std::string(kBase) + "dds: {domain: 300}\n");
  EXPECT_EQ(e.key(), "dds.domain");
  EXPECT_EQ(e.line(), 16);
}

TEST(SpecLoader, DdsSecurityIsTheKeysFolderFromTheSpecsFolder) {
  EXPECT_EQ(ParseTrialSpec(kBase).dds.security_dir, "");
  const std::string text = std::string(kBase) + "dds: {domain: 42, security: lab-keys}\n";
  EXPECT_EQ(ParseTrialSpec(text, "/labs/a/spec.yaml").dds.security_dir, "/labs/a/lab-keys");
  const std::string absolute = std::string(kBase) + "dds: {security: /etc/swarm/keys}\n";
  EXPECT_EQ(ParseTrialSpec(absolute, "/labs/a/spec.yaml").dds.security_dir, "/etc/swarm/keys");
  // Secured domain ids are the lab governance's: 0..230.
  const SpecError e = ErrorOf(std::string(kBase) + "dds: {domain: 231, security: lab-keys}\n");
  EXPECT_EQ(e.key(), "dds.domain");
  EXPECT_NE(e.message().find("0..230"), std::string::npos) << e.message();
}

TEST(SpecLoader, DeadEndArenaIsTheSimulatorsPolygon) {
  const std::string text = ReplaceLine(
      ReplaceLine(ReplaceLine(ReplaceLine(kBase, 11, ""), 5, "  depth_m: 0.3"), 4, "  mouth_width_mm: 250"), 3,
      "  shape: dead_end\n  theta_deg: 20\n  variant: wedge");
  const TrialSpec spec = ParseTrialSpec(text);
  EXPECT_EQ(spec.arena.kind, ArenaShape::Kind::kDeadEnd);
  EXPECT_TRUE(spec.arena.dead_end_wedge);
  EXPECT_NEAR(spec.arena.theta_rad, 20 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(spec.arena.mouth_width_m, 0.25);
  // Entry corridor from x = -0.5 (default) to the end wall at depth 0.3.
  EXPECT_NEAR(spec.arena.x_min_m, -0.5, 1e-12);
  EXPECT_NEAR(spec.arena.x_max_m, 0.3, 1e-12);
  EXPECT_NEAR(spec.arena.y_max_m, 0.125, 1e-12);
  EXPECT_GE(spec.arena.outer.size(), 5u);
  // Robots were placed inside it.
  for (const RobotSlot& slot : spec.robots) {
    EXPECT_FALSE(slot.has_start_pose);
    EXPECT_GT(slot.start_pose_W.x_m, -0.5);
    EXPECT_LT(std::abs(slot.start_pose_W.y_m), 0.125);
  }
  const SpecError e = ErrorOf(ReplaceLine(text, 4, "  theta_deg: 200"));
  EXPECT_EQ(e.key(), "arena.theta_deg");
  EXPECT_EQ(e.line(), 4);
}

// The thesis's dead end (Figure 4-3): a corner whose walls are each tilted
// theta from a flat end wall, the default variant.
TEST(SpecLoader, DeadEndCornerIsTheDefault) {
  const std::string text = ReplaceLine(ReplaceLine(ReplaceLine(ReplaceLine(kBase, 11, ""), 5, ""), 4, ""), 3,
                                       "  shape: dead_end\n  theta_deg: 60\n  wall_length_m: 0.8");
  const TrialSpec spec = ParseTrialSpec(text);
  EXPECT_FALSE(spec.arena.dead_end_wedge);
  EXPECT_NEAR(spec.arena.x_max_m, 0.0, 1e-12);  // the corner's vertex
  EXPECT_NEAR(spec.arena.y_max_m, 0.8 * std::cos(60 * M_PI / 180), 1e-12);
  EXPECT_NEAR(spec.arena.x_min_m, -0.8 * std::sin(60 * M_PI / 180) - 0.5, 1e-12);
  const SpecError e = ErrorOf(ReplaceLine(text, 4, "  theta_deg: 90"));
  EXPECT_EQ(e.key(), "arena.theta_deg");
}

TEST(SpecLoader, UnplacedRobotsArePlacedDeterministicallyAndApart) {
  const TrialSpec a = ParseTrialSpec(kBase);
  const TrialSpec b = ParseTrialSpec(kBase);
  EXPECT_EQ(a.robots[0].start_pose_W, b.robots[0].start_pose_W);
  EXPECT_FALSE(a.robots[0].has_start_pose);
  const double d = std::hypot(a.robots[0].start_pose_W.x_m - 0.5, a.robots[0].start_pose_W.y_m - 0.5);
  EXPECT_GE(d, 0.07);
  const TrialSpec c = ParseTrialSpec(std::string(kBase) + "sim: {seed: 99}\n");
  EXPECT_NE(a.robots[0].start_pose_W, c.robots[0].start_pose_W);
}

TEST(SpecLoader, PolygonArenaWithObstacle) {
  const std::string text = ReplaceLine(
      ReplaceLine(ReplaceLine(kBase, 5, ""), 4, "  obstacles: [[[0.9, 0.4], [1.1, 0.4], [1.1, 0.6]]]"), 3,
      "  shape: polygon\n  outer: [[0, 0], [0, 1], [2, 1], [2, 0]]");
  const TrialSpec spec = ParseTrialSpec(text);
  EXPECT_EQ(spec.arena.kind, ArenaShape::Kind::kPolygon);
  ASSERT_EQ(spec.arena.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(spec.arena.x_max_m, 2.0);
  const SpecError e = ErrorOf(ReplaceLine(text, 5, "  obstacles: [[[0.9, 0.4], [3.1, 0.4], [1.1, 0.6]]]"));
  EXPECT_EQ(e.key().rfind("arena", 0), 0u) << e.what();
  EXPECT_GE(e.line(), 2);
  EXPECT_LE(e.line(), 5);
  // Three points on a line: refused at the obstacle's own line.
  const SpecError flat = ErrorOf(ReplaceLine(text, 5, "  obstacles: [[[0.9, 0.4], [1.0, 0.5], [1.1, 0.6]]]"));
  EXPECT_EQ(flat.key(), "arena.obstacles[0]");
  EXPECT_EQ(flat.line(), 5);
  EXPECT_NE(flat.message().find("polygon has zero area"), std::string::npos) << flat.what();
}

TEST(SpecLoader, WallClearanceDefaultsTo30MmAndIsChecked) {
  EXPECT_DOUBLE_EQ(ParseTrialSpec(kBase, "spec.yaml").analysis.wall_clearance_m, 0.03);
  const TrialSpec spec = ParseTrialSpec(std::string(kBase) + "analysis: {wall_clearance_cm: 4}\n", "spec.yaml");
  EXPECT_DOUBLE_EQ(spec.analysis.wall_clearance_m, 0.04);
  const analysis::AnalysisOptions o = AnalysisOptionsFor(spec);
  EXPECT_DOUBLE_EQ(o.coverage.wall_clearance_m, 0.04);
  EXPECT_DOUBLE_EQ(o.coverage.robot_radius_m, spec.controller.robot_radius_m);
  EXPECT_DOUBLE_EQ(o.coverage.cell_m, spec.coverage_cell_m);

  SpecError e = ErrorOf(std::string(kBase) + "analysis:\n  wall_clearance_mm: -1\n");
  EXPECT_EQ(e.line(), 17);
  EXPECT_EQ(e.key(), "analysis.wall_clearance_mm");
  // Half the arena's smaller side (0.3 m / 2) or more leaves nothing to cover.
  const std::string small = ReplaceLine(ReplaceLine(kBase, 5, "  height_m: 0.3"), 11, "    start: {x_m: 0.5, y_m: 0.15, yaw_deg: 90}");
  e = ErrorOf(small + "analysis: {wall_clearance_mm: 150}\n");
  EXPECT_EQ(e.key(), "analysis.wall_clearance_mm");
  EXPECT_NE(e.message().find("half the arena"), std::string::npos) << e.what();
  e = ErrorOf(std::string(kBase) + "analysis: {clearance_mm: 30}\n");
  EXPECT_EQ(e.key(), "analysis.clearance_mm");
}

TEST(SpecLoader, OnRobotLostDefaultsToReplaceAndIsChecked) {
  EXPECT_EQ(ParseTrialSpec(kBase, "spec.yaml").on_robot_lost, LostRobotPolicy::kReplace);
  EXPECT_EQ(ParseTrialSpec(std::string(kBase) + "on_robot_lost: continue\n", "spec.yaml").on_robot_lost,
            LostRobotPolicy::kContinue);
  EXPECT_EQ(ParseTrialSpec(std::string(kBase) + "on_robot_lost: abort\n", "spec.yaml").on_robot_lost,
            LostRobotPolicy::kAbort);
  EXPECT_STREQ(kLostRobotPolicyNames.Name(LostRobotPolicy::kContinue), "continue");
  const SpecError e = ErrorOf(std::string(kBase) + "on_robot_lost: ignore\n");
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.key(), "on_robot_lost");
  EXPECT_NE(e.message().find("replace | continue | abort"), std::string::npos) << e.what();
}

// The spdlog lines logged while `f` runs.
template <typename F>
std::string LoggedBy(F f) {
  std::ostringstream lines;
  const std::shared_ptr<spdlog::logger> before = spdlog::default_logger();
  spdlog::set_default_logger(
      std::make_shared<spdlog::logger>("capture", std::make_shared<spdlog::sinks::ostream_sink_mt>(lines)));
  f();
  spdlog::set_default_logger(before);
  return lines.str();
}

TEST(SpecLoader, SimSpeedIsTheOldNameOfTimeFactorAndWarnsOncePerFile) {
  EXPECT_EQ(ParseTrialSpec(std::string(kBase) + "sim: {time_factor: 20}\n").sim.time_factor, 20.0);
  std::string logged = LoggedBy([] {
    EXPECT_EQ(ParseTrialSpec(std::string(kBase) + "sim: {time_factor: 7}\n", "new_key.yaml").sim.time_factor, 7.0);
  });
  EXPECT_EQ(logged, "");
  const std::string old_key = std::string(kBase) + "sim:\n  seed: 3\n  speed: 20\n";
  logged = LoggedBy([&] { EXPECT_EQ(ParseTrialSpec(old_key, "old_key.yaml").sim.time_factor, 20.0); });
  EXPECT_NE(logged.find("old_key.yaml:18: sim.speed is deprecated, call it sim.time_factor"), std::string::npos)
      << logged;
  logged = LoggedBy([&] { EXPECT_EQ(ParseTrialSpec(old_key, "old_key.yaml").sim.time_factor, 20.0); });
  EXPECT_EQ(logged, "");  // once per file
  EXPECT_EQ(ParseTrialSpec(std::string(kBase) + "sim: {speed: max}\n", "old_max.yaml").sim.time_factor, 0.0);
  const SpecError both = ErrorOf(std::string(kBase) + "sim: {speed: 2, time_factor: 2}\n");
  EXPECT_EQ(both.key(), "sim.speed");
  EXPECT_NE(both.message().find("old name of sim.time_factor"), std::string::npos) << both.message();
  EXPECT_EQ(ErrorOf(std::string(kBase) + "sim: {time_factor: 0}\n").key(), "sim.time_factor");
}

TEST(SpecLoader, DemoSpecLoads) {
  const TrialSpec spec = LoadTrialSpec(std::string(SWARM_SOURCE_DIR) + "/experiments/demo.yaml");
  EXPECT_EQ(spec.robots.size(), 5u);
  for (const RobotSlot& slot : spec.robots) EXPECT_EQ(slot.mode, SlotMode::kAuto);
  EXPECT_DOUBLE_EQ(spec.arena.width_m, 1.5);
  EXPECT_DOUBLE_EQ(spec.arena.height_m, 1.0);
  EXPECT_DOUBLE_EQ(spec.stop.coverage, 0.95);
  EXPECT_DOUBLE_EQ(spec.stop.duration_s, 900.0);
  EXPECT_DOUBLE_EQ(spec.sim.time_factor, 20.0);
  EXPECT_EQ(spec.controller, wire::ControllerParams{});  // thesis defaults
}

// calibration: FILE is read relative to the spec's folder; its entries reach
// the spec, and the file's own errors are reported at the spec's key.
TEST(SpecLoader, CalibrationFileRelativeToTheSpecAndItsErrorsAtTheKey) {
  const std::string dir = ::testing::TempDir() + "spec_calibration/";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "robots.yaml") << "version: 1\nrobots:\n  r1:\n    time:\n      distance_scale: 0.8\n"
                                        "      turn_scale: 1.01\n      curvature_rad_per_m: 0.02\n";
  std::ofstream(dir + "trial.yaml") << kBase << "calibration: robots.yaml\n"
                                    << "sim: {robot_errors_seed: 7}\n";
  const TrialSpec spec = LoadTrialSpec(dir + "trial.yaml");
  ASSERT_EQ(spec.calibrations.size(), 1u);
  EXPECT_EQ(spec.calibrations[0].robot_id, "r1");
  EXPECT_EQ(spec.calibrations[0].calibration.distance_scale, 0.8);
  EXPECT_EQ(spec.sim.robot_errors_seed, 7u);

  std::ofstream(dir + "bad.yaml") << "version: 1\nrobots:\n  r1:\n    time:\n      distance_scale: -2\n"
                                     "      turn_scale: 1\n      curvature_rad_per_m: 0\n";
  std::ofstream(dir + "trial_bad.yaml") << kBase << "calibration: bad.yaml\n";
  try {
    LoadTrialSpec(dir + "trial_bad.yaml");
    FAIL() << "expected a SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.line(), 16);
    EXPECT_EQ(e.key(), "calibration");
    EXPECT_NE(e.message().find("bad.yaml:5: robots.r1.time.distance_scale = -2: must be in (0, 10)"),
              std::string::npos)
        << e.message();
  }
}

}  // namespace
}  // namespace swarm::spec
