// `calibrate-camera`: learns the colour thresholds from labelled frames and
// prints (or writes) the robot YAML's `camera:` section. Usable as the
// standalone `epuck_calibrate_camera` executable or as a subcommand of
// robot_agent (AddCalibrateCameraCommand).
//
//   epuck_calibrate_camera --frames DIR [--config ROBOT.yaml] [--out FILE]
//       DIR holds robot/, boundary/ and neither/ sub-folders of images.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace swarm::camera {

struct CalibrateCameraOptions {
  std::string frames_dir;
  std::string config_file;  // optional: keeps its camera device/size/processing settings
  std::string out_file;     // empty: print to stdout
  std::string log_level = "info";
};

// Returns the process exit code (0 ok, 2 bad input). Never throws.
int RunCalibrateCamera(const CalibrateCameraOptions& options);

// Adds the "calibrate-camera" subcommand to `app` (options as above).
void AddCalibrateCameraCommand(CLI::App& app);

}  // namespace swarm::camera
