#include "ground_station/calibrate/calibrate.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "analysis/trial_analysis.h"
#include "ground_station/log/log_reader.h"
#include "idl/wire_names.h"
#include "spec/controller_params_io.h"

namespace swarm::calibrate {
namespace {

using analysis::MotionSegment;

struct LogParams {
  wire::OdometryMode mode = wire::OdometryMode::kTime;
  double wheel_radius_m = 0.0205;
  double axle_m = 0.053;
};

LogParams ReadParams(log::LogReader& reader, const std::string& path) {
  if (!reader.Trial()) throw std::invalid_argument(path + ": the log has no trial row (not a trial log?)");
  LogParams p;
  bool have_mode = false;
  for (const auto& [name, value] : reader.TrialParams()) {
    std::string v = value;
    v.erase(std::remove(v.begin(), v.end(), '"'), v.end());
    if (name == "odometry") {
      have_mode = true;
      if (v == wire::EnumName(wire::OdometryMode::kEncoder)) {
        p.mode = wire::OdometryMode::kEncoder;
      } else if (v != wire::EnumName(wire::OdometryMode::kTime)) {
        throw std::invalid_argument(path + ": trial_params.odometry = '" + value + "': expected time or encoder");
      }
    } else if (name == "wheel_radius_m") {
      p.wheel_radius_m = std::stod(v);
    } else if (name == "axle_m") {
      p.axle_m = std::stod(v);
    }
  }
  if (!have_mode) throw std::invalid_argument(path + ": trial_params has no odometry parameter");
  return p;
}

struct Pool {
  std::vector<MotionSegment> segments;
  size_t dropped_no_truth = 0;
  std::vector<std::string> logs;
  LogParams params;
};

bool Wanted(const CalibrateOptions& o, const std::string& id) {
  return o.robots.empty() || std::find(o.robots.begin(), o.robots.end(), id) != o.robots.end();
}

}  // namespace

void EncoderGeometry(const analysis::RobotOdometryFit& fit, double wheel_radius_m, double axle_m,
                     agent::CalibrationEntry* entry) {
  const double r = fit.distance_scale.value * wheel_radius_m;
  const double b = axle_m * fit.distance_scale.value / fit.turn_scale.value;
  const double dr = fit.curvature_rad_per_m.value * r * b;  // r_R - r_L
  entry->wheel_diameter_left_mm = 2000.0 * (r - dr / 2.0);
  entry->wheel_diameter_right_mm = 2000.0 * (r + dr / 2.0);
  entry->wheelbase_mm = 1000.0 * b;
}

CalibrateResult Calibrate(const CalibrateOptions& options) {
  if (options.logs.empty()) throw std::invalid_argument("calibrate: no log given");
  options.fit.Validate();
  std::map<std::pair<std::string, wire::OdometryMode>, Pool> pools;
  for (const std::string& path : options.logs) {
    log::LogReader reader(path);
    const LogParams params = ReadParams(reader, path);
    const analysis::TrialData data = reader.ReadTrialData();
    if (data.arena.vertices.empty()) throw std::invalid_argument(path + ": the log has no arena");
    const analysis::TrialAnalysis analysis = analysis::AnalyzeTrial(data, analysis::AnalysisOptions{});
    for (const analysis::RobotResult& robot : analysis.robots) {
      const std::string& id = robot.agent.robot_id;
      if (!Wanted(options, id)) continue;
      Pool& pool = pools[{id, params.mode}];
      size_t no_truth = 0;
      const std::vector<MotionSegment> s = analysis::ExtractMotionSegments(data, analysis, id, options.fit, &no_truth);
      pool.segments.insert(pool.segments.end(), s.begin(), s.end());
      pool.dropped_no_truth += no_truth;
      pool.logs.push_back(path);
      pool.params = params;
    }
  }
  CalibrateResult result;
  for (const std::string& id : options.robots) {
    const bool seen = std::any_of(pools.begin(), pools.end(), [&](const auto& kv) { return kv.first.first == id; });
    if (!seen) result.refused.push_back("robot " + id + ": not in any of the logs");
  }
  for (const auto& [key, pool] : pools) {
    const auto& [id, mode] = key;
    try {
      analysis::RobotOdometryFit fit = analysis::FitOdometry(id, mode, pool.segments, options.fit);
      fit.dropped_no_truth = pool.dropped_no_truth;
      agent::CalibrationEntry e;
      e.calibration = {fit.distance_scale.value, fit.turn_scale.value, fit.curvature_rad_per_m.value};
      e.distance_scale_sd = fit.distance_scale.sd;
      e.turn_scale_sd = fit.turn_scale.sd;
      e.curvature_rad_per_m_sd = fit.curvature_rad_per_m.sd;
      e.straight_segments = static_cast<int>(fit.distance_scale.segments);
      e.turn_segments = static_cast<int>(fit.turn_scale.segments);
      e.dropped_segments = static_cast<int>(fit.straight_dropped + fit.turns_dropped + fit.dropped_no_truth);
      e.fitted_from = pool.logs;
      if (mode == wire::OdometryMode::kEncoder) EncoderGeometry(fit, pool.params.wheel_radius_m, pool.params.axle_m, &e);
      result.file.robots[id][mode] = e;
      result.fits.push_back(fit);
    } catch (const analysis::CalibrationRefused& e) {
      result.refused.push_back(std::string(e.what()) + " [" + agent::OdometryModeKey(mode) + " odometry]");
    }
  }
  return result;
}

}  // namespace swarm::calibrate
