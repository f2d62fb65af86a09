#include "ground_station/calibrate/calibrate_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "ground_station/calibrate/calibrate.h"

namespace swarm::calibrate {

namespace {

void AddOptions(CLI::App& sub, CalibrateArgs& args) {
  sub.add_option("LOG", args.logs, "trial logs (log.db) with motion-capture truth")
      ->required()
      ->check(CLI::ExistingFile);
  sub.add_option("-o,--out", args.out, "calibration file to write")->capture_default_str();
  sub.add_option("--robot", args.robots, "fit only this robot id (repeatable)");
}

}  // namespace

std::unique_ptr<cli::Subcommand> AddCalibrateCommand(CLI::App& app) {
  return cli::MakeSubcommand<CalibrateArgs>(
      app, "calibrate", "Fit each robot's odometry from recorded trials (truth vs dead reckoning)", AddOptions,
      RunCalibrateCommand);
}

int RunCalibrateCommand(const CalibrateArgs& args) {
  CalibrateResult result;
  try {
    CalibrateOptions options;
    options.logs = args.logs;
    options.robots = args.robots;
    result = Calibrate(options);
  } catch (const std::exception& e) {
    std::cerr << "calibrate: " << e.what() << "\n";
    return 1;
  }
  std::printf("%-12s %-8s %-20s %-20s %-24s %s\n", "robot", "odometry", "distance_scale", "turn_scale",
              "curvature_rad_per_m", "segments (straight/turn/dropped)");
  for (const analysis::RobotOdometryFit& f : result.fits) {
    char d[32], t[32], c[32];
    std::snprintf(d, sizeof d, "%.4f +/- %.4f", f.distance_scale.value, f.distance_scale.sd);
    std::snprintf(t, sizeof t, "%.4f +/- %.4f", f.turn_scale.value, f.turn_scale.sd);
    std::snprintf(c, sizeof c, "%.4f +/- %.4f", f.curvature_rad_per_m.value, f.curvature_rad_per_m.sd);
    std::printf("%-12s %-8s %-20s %-20s %-24s %zu/%zu/%zu\n", f.robot_id.c_str(), agent::OdometryModeKey(f.mode), d,
                t, c, f.distance_scale.segments, f.turn_scale.segments,
                f.straight_dropped + f.turns_dropped + f.dropped_no_truth);
  }
  for (const std::string& why : result.refused) std::cerr << "calibrate: refused: " << why << "\n";
  if (result.file.robots.empty()) {
    std::cerr << "calibrate: nothing fitted; " << args.out << " not written\n";
    return 1;
  }
  std::ofstream out(args.out);
  out << agent::CalibrationFileText(result.file);
  out.close();
  if (!out) {
    std::cerr << "calibrate: cannot write " << args.out << "\n";
    return 1;
  }
  std::printf("wrote: %s\n", args.out.c_str());
  return 0;
}

}  // namespace swarm::calibrate
