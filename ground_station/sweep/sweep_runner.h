// Runs a sweep (or one shard of it, shard.h): every (grid point, rep) not yet
// in DIR/results.csv, on J
// worker threads (each trial is single-threaded and deterministic from its
// seed, so the results do not depend on J or on the order), appending each
// finished trial to results.csv, with a progress bar and ETA on a stream.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>

#include "ground_station/sweep/results_csv.h"
#include "ground_station/sweep/shard.h"
#include "ground_station/sweep/sweep_spec.h"

namespace swarm::sweep {

struct SweepOptions {
  int reps = 0;  // 0: the spec's sweep.reps
  int jobs = 2;  // worker threads, >= 1
  std::filesystem::path out_dir;
  bool progress = true;  // progress bar on the progress stream
  Shard shard;           // run only this share of the trials (shard.h); 1/1: all
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

struct SweepStats {
  size_t trials = 0;    // grid points x reps (this shard's share of them)
  size_t skipped = 0;   // already in results.csv
  size_t run = 0;       // run now
  size_t failed = 0;    // threw (message on the progress stream; not written, rerun retries)
  double wall_s = 0.0;  // wall time of the trials run now
};

// The metric and param columns of this sweep's results.csv.
ResultsTable EmptyTable(const SweepSpec& sweep);
// DIR/results.csv of this sweep (ReadResults with its columns).
ResultsTable ReadSweepResults(const SweepSpec& sweep, const std::filesystem::path& dir);

// The manifest a run of `sweep` with `options` writes into its directory.
SweepManifest MakeManifest(const SweepSpec& sweep, const SweepOptions& options);

// Runs the trials not yet in out_dir/results.csv. First writes out_dir's
// manifest and a copy of the spec's text (shard.h); for a shard, throws
// std::runtime_error when out_dir already holds another spec's, code
// version's or shard's results (a whole sweep gets a warning on `progress`).
SweepStats RunSweep(const SweepSpec& sweep, const SweepOptions& options, std::ostream& progress);

// A one-line progress bar: "[#####.....] 45/180 25% 12.0 s elapsed, ETA 36 s".
std::string ProgressLine(size_t done, size_t total, double elapsed_s);

}  // namespace swarm::sweep
