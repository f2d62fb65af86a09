// The `sweep` subcommand of swarm-gs (and of the stand-alone swarm-sweep):
//
//   sweep SPEC [--reps N] [--jobs J] [--out DIR] [--no-figures] [--no-progress]
//
// Runs the sweep (sweep_runner.h), then writes table.md and the figure beside
// DIR/results.csv (sweep_outputs.h), prints the table, and prints one line
//   sweep_wall_s=X trials=N trials_per_s=R skipped=S jobs=J load1=L
// Exit codes (as swarm-gs): 0 ok, 1 runtime error or failed trials, 2 usage,
// 3 invalid sweep spec (the message names file:line:key).
#pragma once

#include <memory>
#include <string>

namespace CLI {
class App;
}

namespace swarm::sweep {

struct SweepArgs {
  std::string spec_path;
  int reps = 0;  // 0: the spec's sweep.reps
  int jobs = 2;
  std::string out;  // default: sweeps/<spec file stem>
  bool no_figures = false;
  bool no_progress = false;
};

class SweepCommand {
 public:
  // Registers the "sweep" subcommand on `app`.
  explicit SweepCommand(CLI::App& app);
  // True when the command line chose this subcommand.
  bool parsed() const;
  // Runs it; returns the exit code.
  int Run();

 private:
  CLI::App* sub_ = nullptr;
  SweepArgs args_;
};

// The registration call for swarm-gs's main: keep the result and, after
// parsing, `if (cmd->parsed()) return cmd->Run();`.
std::unique_ptr<SweepCommand> AddSweepCommand(CLI::App& app);

// The command's work on parsed arguments (for tests and swarm-sweep).
int RunSweepCommand(const SweepArgs& args);

}  // namespace swarm::sweep
