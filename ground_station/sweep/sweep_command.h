// The `sweep` subcommand of swarm-gs (and of the stand-alone swarm-sweep):
//
//   sweep SPEC [--reps N] [--jobs J] [--out DIR] [--shard K/N] [--no-figures] [--no-progress]
//   sweep merge OUT SHARD_DIR... [--jobs J] [--partial] [--no-figures]
//   sweep submit SPEC --slurm --tasks N [--partition P] [--time T] [--cpus-per-task C]
//                [--reps N] --out DIR [--dry-run]
//   sweep status DIR
//   sweep single-trials SPEC --column C [--out DIR] [--scale S] [--draws N] [--seed S]
//
// `sweep SPEC` runs the sweep (or its shard K of N: shard.h), then writes
// table.md and the figure beside DIR/results.csv (sweep_outputs.h), prints the
// table, and prints one line
//   sweep_wall_s=X trials=N trials_per_s=R skipped=S jobs=J load1=L
// `merge` merges shard directories (sweep_merge.h) and writes the same
// outputs; `submit` hands the shards and the merge to Slurm (sweep_slurm.h);
// `status` prints progress across shards (sweep_status.h); `single-trials`
// writes what one trial per value of the first key could show (single_trials.h).
// Exit codes (as swarm-gs): 0 ok, 1 runtime error or failed trials, 2 usage,
// 3 invalid sweep spec (the message names file:line:key).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ground_station/subcommand/subcommand.h"
#include "ground_station/sweep/sweep_slurm.h"

namespace swarm::sweep {

struct SweepArgs {
  std::string spec_path;
  int reps = 0;  // 0: the spec's sweep.reps
  int jobs = 2;
  std::string out;    // default: sweeps/<spec file stem>
  std::string shard;  // "K/N"; empty: the whole sweep
  bool no_figures = false;
  bool no_progress = false;
};

struct SingleTrialsArgs {
  std::string spec_path;
  std::string out;  // default: sweeps/<spec file stem>
  std::string column;
  double scale = 1.0;
  size_t draws = 100000;
  uint64_t seed = 1;
};

struct MergeArgs {
  std::string out;
  std::vector<std::string> shard_dirs;
  int jobs = 2;
  bool partial = false;
  bool no_figures = false;
};

// Registers the "sweep" subcommand (and its merge/submit/status/single-trials)
// on `app`; after parsing, `if (cmd->parsed()) return cmd->Run();`.
std::unique_ptr<cli::Subcommand> AddSweepCommand(CLI::App& app);

// The commands' work on parsed arguments (for tests and swarm-sweep).
int RunSweepCommand(const SweepArgs& args);
int RunMergeCommand(const MergeArgs& args);
int RunSubmitCommand(const SlurmOptions& options);
int RunStatusCommand(const std::string& dir);
int RunSingleTrialsCommand(const SingleTrialsArgs& args);

}  // namespace swarm::sweep
