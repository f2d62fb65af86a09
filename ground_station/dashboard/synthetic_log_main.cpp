// dashboard_testlog: writes a synthetic trial log with the recorder library,
// for the browser test and for trying the dashboard by hand.
//
//   dashboard_testlog --out LOG [--robots 5] [--duration-s 60] [--upto-s T] [--stop]
//   dashboard_testlog --out LOG ... --interactive
// --interactive then reads commands on stdin, one per line, and answers each
// on stdout once its rows are committed:
//   advance S   write S more seconds of trial   -> "ok advance <t_written_s>"
//   event MARK  one event with detail MARK      -> "ok event MARK"
//   stop        mark the trial stopped          -> "ok stop"
//   quit        close the log and exit          -> "ok quit"
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "ground_station/dashboard/synthetic_log.h"

int main(int argc, char** argv) {
  swarm::dashboard::SyntheticLogOptions options;
  double upto_s = -1.0;
  bool stop = false, interactive = false;
  CLI::App app("dashboard_testlog: write a synthetic swarm trial log (recorder library)");
  app.add_option("--out", options.path, "log file to create")->required();
  app.add_option("--trial-id", options.trial_id, "trial id");
  app.add_option("--robots", options.trial.robots, "number of robots")->check(CLI::Range(1, 500));
  app.add_option("--duration-s", options.trial.duration_s, "trial length, s")->check(CLI::Range(1.0, 36000.0));
  app.add_option("--mocap-hz", options.trial.mocap_hz, "truth rate, Hz")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--telemetry-hz", options.trial.telemetry_hz, "telemetry rate, Hz")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--seed", options.trial.seed, "random seed");
  app.add_option("--upto-s", upto_s, "write the trial only up to this time (default: all of it)");
  app.add_flag("--stop", stop, "mark the trial stopped after writing");
  app.add_flag("--interactive", interactive, "then take commands on stdin (see the source)");
  CLI11_PARSE(app, argc, argv);

  try {
    swarm::dashboard::SyntheticLog log(options);
    log.AdvanceTo(upto_s >= 0.0 ? upto_s : options.trial.duration_s);
    if (stop) log.Stop();
    std::printf("ready %s t_written_s=%.3f rows=%lld\n", options.path.c_str(), log.t_written_s(),
                static_cast<long long>(log.rows_written()));
    std::fflush(stdout);
    std::string line;
    while (interactive && std::getline(std::cin, line)) {
      std::istringstream in(line);
      std::string command;
      in >> command;
      if (command == "advance") {
        double s = 0.0;
        in >> s;
        log.AdvanceTo(log.t_written_s() + s);
        std::printf("ok advance %.3f\n", log.t_written_s());
      } else if (command == "event") {
        std::string marker;
        in >> marker;
        log.AppendMarkerEvent(marker);
        std::printf("ok event %s\n", marker.c_str());
      } else if (command == "stop") {
        log.Stop();
        std::printf("ok stop\n");
      } else if (command == "quit") {
        std::printf("ok quit\n");
        std::fflush(stdout);
        break;
      } else {
        std::printf("error unknown command '%s'\n", command.c_str());
      }
      std::fflush(stdout);
    }
    log.Close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dashboard_testlog: %s\n", e.what());
    return 1;
  }
  return 0;
}
