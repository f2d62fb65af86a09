// The `calibrate` subcommand of swarm-gs:
//
//   calibrate LOG... --out robots.yaml [--robot ID]...
//
// Fits every robot's odometry (calibrate.h), prints one line per robot and
// mode with each parameter and its standard deviation, prints why any robot
// was refused, and writes the calibration file. Exit codes: 0 written (some
// robots may be refused: see the messages), 1 nothing could be fitted or a log
// could not be read, 2 usage.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ground_station/subcommand/subcommand.h"

namespace swarm::calibrate {

struct CalibrateArgs {
  std::vector<std::string> logs;
  std::string out = "robots.yaml";
  std::vector<std::string> robots;
};

// Registers "calibrate" on `app`; its Run() is RunCalibrateCommand.
std::unique_ptr<cli::Subcommand> AddCalibrateCommand(CLI::App& app);

int RunCalibrateCommand(const CalibrateArgs& args);

}  // namespace swarm::calibrate
