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

#include <algorithm>
#include <cstdint>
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

// What the command line asks for.
struct TestLogArgs {
  std::string path, source = "sim", trial_id;
  int robots = 5;
  double duration_s = 60.0, upto_s = -1.0, mocap_hz = 100.0, telemetry_hz = 20.0;
  uint64_t seed = 1;
  bool stop = false, interactive = false;
};

void SayReady(const std::string& path, double t_s, int64_t rows) {
  char ready[256];
  std::snprintf(ready, sizeof(ready), "ready %s t_s=%.3f rows=%lld", path.c_str(), t_s, static_cast<long long>(rows));
  Say(ready);
}

void SayAdvanced(double t_s) {
  char line[64];
  std::snprintf(line, sizeof(line), "ok advance %.3f", t_s);
  Say(line);
}

// The synthetic walks: written up to `first_s`, then as the commands say.
void WriteSynthetic(const TestLogArgs& a, double first_s) {
  swarm::dashboard::SyntheticLogOptions o{.path = a.path, .trial_id = a.trial_id};
  o.trial.robots = a.robots;
  o.trial.duration_s = a.duration_s;
  o.trial.mocap_hz = a.mocap_hz;
  o.trial.telemetry_hz = a.telemetry_hz;
  o.trial.seed = a.seed;
  swarm::dashboard::SyntheticLog log(o);
  log.AdvanceTo(first_s);
  if (a.stop) log.Stop();
  SayReady(a.path, log.t_written_s(), log.rows_written());
  while (a.interactive) {
    const double s = ReadCommands([&](const std::string& m) { log.AppendMarkerEvent(m); }, [&] { log.Stop(); });
    if (s < 0.0) break;
    log.AdvanceTo(log.t_written_s() + s);
    SayAdvanced(log.t_written_s());
  }
  log.Close();
}

// The batch simulator: paused at `first_s`, then as the commands say.
void WriteSim(const TestLogArgs& a, double first_s) {
  swarm::dashboard::SimLog log({.path = a.path, .trial_id = a.trial_id, .robots = a.robots,
                                .duration_s = a.duration_s, .seed = a.seed});
  double pause_at_s = first_s;
  bool announced = false;
  log.Run([&](double t_s) {
    if (t_s + 1e-9 < pause_at_s) return false;
    log.Flush();
    if (!announced) {
      announced = true;
      if (a.stop && !a.interactive) log.Stop();
      SayReady(a.path, t_s, log.rows_written());
    } else {
      SayAdvanced(t_s);
    }
    if (!a.interactive) return true;
    const double s = ReadCommands([&](const std::string& m) { log.AppendMarkerEvent(m); }, [&] { log.Stop(); });
    if (s < 0.0) return true;
    pause_at_s = t_s + s;
    return false;
  });
  if (!announced) {  // the whole duration ran before the pause time
    if (a.stop) log.Stop();
    SayReady(a.path, log.t_s(), log.rows_written());
  }
  log.Close();
}

}  // namespace

int main(int argc, char** argv) {
  TestLogArgs a;
  CLI::App app("dashboard_testlog: write a swarm trial log (recorder library) from the simulator or synthetic walks");
  app.add_option("--out", a.path, "log file to create")->required();
  app.add_option("--source", a.source, "sim | synthetic")->check(CLI::IsMember({"sim", "synthetic"}));
  app.add_option("--trial-id", a.trial_id, "trial id (default: the source's name)");
  app.add_option("--robots", a.robots, "number of robots")->check(CLI::Range(1, 500));
  app.add_option("--duration-s", a.duration_s, "trial length, s")->check(CLI::Range(1.0, 36000.0));
  app.add_option("--mocap-hz", a.mocap_hz, "synthetic: truth rate, Hz")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--telemetry-hz", a.telemetry_hz, "synthetic: telemetry rate, Hz")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--seed", a.seed, "random seed");
  app.add_option("--upto-s", a.upto_s, "write the trial only up to this time first (default: all of it)");
  app.add_flag("--stop", a.stop, "mark the trial stopped once written");
  app.add_flag("--interactive", a.interactive, "then take commands on stdin (see the source)");
  CLI11_PARSE(app, argc, argv);
  if (a.trial_id.empty()) a.trial_id = a.source;
  const double first_s = a.upto_s >= 0.0 ? std::min(a.upto_s, a.duration_s) : a.duration_s;
  try {
    if (a.source == "synthetic") {
      WriteSynthetic(a, first_s);
    } else {
      WriteSim(a, first_s);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dashboard_testlog: %s\n", e.what());
    return 1;
  }
  return 0;
}
