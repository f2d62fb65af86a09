// dashboard_testlog: writes a trial log with the recorder library, for the
// browser test and for trying the dashboard by hand. Two sources:
//   --source sim        a batch-mode simulator trial (sim_agents RunBatch)
//   --source synthetic  the analysis library's synthetic random walks (any
//                       robot count and rates, fast to generate)
//
//   dashboard_testlog --out LOG [--source sim] [--robots 5] [--duration-s 60] [--upto-s T] [--stop]
//   dashboard_testlog --out LOG ... --upto-s 5 --interactive
// Prints "ready ..." once the first part is committed. --interactive then
// reads commands on stdin, one per line, and answers each on stdout once its
// rows are committed:
//   advance S   write S more seconds of trial   -> "ok advance <t_s>"
//   event MARK  one event with detail MARK      -> "ok event MARK"
//   stop        mark the trial stopped          -> "ok stop"
//   quit        close the log and exit          -> "ok quit"
#include <CLI/CLI.hpp>

#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

#include "ground_station/dashboard/sim_log.h"
#include "ground_station/dashboard/synthetic_log.h"

namespace {

void Say(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

// Handles commands until one lets the trial go on. Returns the seconds to
// advance, or a negative number to quit (end of input too).
double ReadCommands(const std::function<void(const std::string&)>& marker, const std::function<void()>& stop) {
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string command;
    in >> command;
    if (command == "advance") {
      double s = 0.0;
      in >> s;
      if (s > 0.0) return s;
      Say("error advance needs seconds > 0");
    } else if (command == "event") {
      std::string m;
      in >> m;
      marker(m);
      Say("ok event " + m);
    } else if (command == "stop") {
      stop();
      Say("ok stop");
    } else if (command == "quit") {
      Say("ok quit");
      return -1.0;
    } else if (!command.empty()) {
      Say("error unknown command '" + command + "'");
    }
  }
  return -1.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path, source = "sim", trial_id;
  int robots = 5;
  double duration_s = 60.0, upto_s = -1.0, mocap_hz = 100.0, telemetry_hz = 20.0;
  uint64_t seed = 1;
  bool stop = false, interactive = false;
  CLI::App app("dashboard_testlog: write a swarm trial log (recorder library) from the simulator or synthetic walks");
  app.add_option("--out", path, "log file to create")->required();
  app.add_option("--source", source, "sim | synthetic")->check(CLI::IsMember({"sim", "synthetic"}));
  app.add_option("--trial-id", trial_id, "trial id (default: the source's name)");
  app.add_option("--robots", robots, "number of robots")->check(CLI::Range(1, 500));
  app.add_option("--duration-s", duration_s, "trial length, s")->check(CLI::Range(1.0, 36000.0));
  app.add_option("--mocap-hz", mocap_hz, "synthetic: truth rate, Hz")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--telemetry-hz", telemetry_hz, "synthetic: telemetry rate, Hz")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--seed", seed, "random seed");
  app.add_option("--upto-s", upto_s, "write the trial only up to this time first (default: all of it)");
  app.add_flag("--stop", stop, "mark the trial stopped once written");
  app.add_flag("--interactive", interactive, "then take commands on stdin (see the source)");
  CLI11_PARSE(app, argc, argv);
  if (trial_id.empty()) trial_id = source;
  const double first_s = upto_s >= 0.0 ? std::min(upto_s, duration_s) : duration_s;
  char ready[256];
  try {
    if (source == "synthetic") {
      swarm::dashboard::SyntheticLogOptions o{.path = path, .trial_id = trial_id};
      o.trial.robots = robots;
      o.trial.duration_s = duration_s;
      o.trial.mocap_hz = mocap_hz;
      o.trial.telemetry_hz = telemetry_hz;
      o.trial.seed = seed;
      swarm::dashboard::SyntheticLog log(o);
      log.AdvanceTo(first_s);
      if (stop) log.Stop();
      std::snprintf(ready, sizeof(ready), "ready %s t_s=%.3f rows=%lld", path.c_str(), log.t_written_s(),
                    static_cast<long long>(log.rows_written()));
      Say(ready);
      while (interactive) {
        const double s = ReadCommands([&](const std::string& m) { log.AppendMarkerEvent(m); }, [&] { log.Stop(); });
        if (s < 0.0) break;
        log.AdvanceTo(log.t_written_s() + s);
        std::snprintf(ready, sizeof(ready), "ok advance %.3f", log.t_written_s());
        Say(ready);
      }
      log.Close();
    } else {
      swarm::dashboard::SimLog log({.path = path, .trial_id = trial_id, .robots = robots, .duration_s = duration_s,
                                    .seed = seed});
      double pause_at_s = first_s;
      bool announced = false;
      log.Run([&](double t_s) {
        if (t_s + 1e-9 < pause_at_s) return false;
        log.Flush();
        if (!announced) {
          announced = true;
          if (stop && !interactive) log.Stop();
          std::snprintf(ready, sizeof(ready), "ready %s t_s=%.3f rows=%lld", path.c_str(), t_s,
                        static_cast<long long>(log.rows_written()));
          Say(ready);
        } else {
          std::snprintf(ready, sizeof(ready), "ok advance %.3f", t_s);
          Say(ready);
        }
        if (!interactive) return true;
        const double s = ReadCommands([&](const std::string& m) { log.AppendMarkerEvent(m); }, [&] { log.Stop(); });
        if (s < 0.0) return true;
        pause_at_s = t_s + s;
        return false;
      });
      if (!announced) {  // the whole duration ran before the pause time
        if (stop) log.Stop();
        std::snprintf(ready, sizeof(ready), "ready %s t_s=%.3f rows=%lld", path.c_str(), log.t_s(),
                      static_cast<long long>(log.rows_written()));
        Say(ready);
      }
      log.Close();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dashboard_testlog: %s\n", e.what());
    return 1;
  }
  return 0;
}
