#include "ground_station/sweep/sweep_runner.h"

#include <atomic>
#include <chrono>
#include <fstream>
#include <cstdio>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/build_version.h"
#include "common/signals.h"
#include "ground_station/sweep/sweep_trial.h"

namespace swarm::sweep {

void SweepOptions::Validate() const {
  if (reps < 0) throw std::invalid_argument("reps = " + std::to_string(reps) + ": must be >= 1 (0: the spec's)");
  if (jobs < 1) throw std::invalid_argument("jobs = " + std::to_string(jobs) + ": must be >= 1");
  if (out_dir.empty()) throw std::invalid_argument("out: an output directory is required");
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw std::invalid_argument("shard = " + shard.Text() + ": must be K/N with 1 <= K <= N");
  }
}

SweepManifest MakeManifest(const SweepSpec& sweep, const SweepOptions& options) {
  SweepManifest m;
  m.spec_name = std::filesystem::path(sweep.source_path).filename().string();
  m.spec_hash = TextHash(sweep.text);
  m.code_version = common::BuildVersion();
  m.shard = options.shard;
  m.reps = options.reps > 0 ? options.reps : sweep.reps;
  m.jobs = options.jobs;
  const size_t total = ExpandGrid(sweep).size() * static_cast<size_t>(m.reps);
  for (size_t i = 0; i < total; ++i) m.trials += options.shard.Owns(i) ? 1 : 0;
  return m;
}

namespace {

// Refuses a shard directory that holds another spec's, code's or shard's
// results (they could never be merged); a whole sweep's directory only gets a
// warning (resuming after an edit of the spec's comments or a rebuild stays
// possible, as before manifests). Then (re)writes the manifest and spec copy.
void ClaimDirectory(const SweepSpec& sweep, const SweepOptions& options, std::ostream& progress) {
  const SweepManifest now = MakeManifest(sweep, options);
  if (const std::optional<SweepManifest> before = ReadManifest(options.out_dir)) {
    std::string why = Incompatibility(*before, now);
    if (why.empty() && before->shard.Text() != now.shard.Text()) {
      why = "shard " + now.shard.Text() + " is not " + before->shard.Text();
    } else if (!why.empty() && now.shard.whole() && before->shard.whole()) {
      progress << "warning: " << (options.out_dir / kManifestFile).string() << ": resuming results of another run ("
               << why << "); the manifest now names this one\n";
      why.clear();
    }
    if (!why.empty()) {
      throw std::runtime_error((options.out_dir / kManifestFile).string() + ": this directory holds results of another run: " +
                               why + "; use another --out (or delete the directory)");
    }
  }
  WriteManifest(options.out_dir, now);
  std::ofstream copy(options.out_dir / kSpecCopyFile, std::ios::trunc | std::ios::binary);
  copy << sweep.text;
  if (!copy.flush()) throw std::runtime_error((options.out_dir / kSpecCopyFile).string() + ": cannot write");
}

}  // namespace

ResultsTable EmptyTable(const SweepSpec& sweep) {
  ResultsTable t;
  for (const SweepParam& p : sweep.params) t.param_columns.push_back(p.key);
  t.metric_columns = MetricColumns(sweep.metric);
  return t;
}

ResultsTable ReadSweepResults(const SweepSpec& sweep, const std::filesystem::path& dir) {
  const ResultsTable empty = EmptyTable(sweep);
  return ReadResults(dir / "results.csv", empty.param_columns, empty.metric_columns);
}

std::string ProgressLine(size_t done, size_t total, double elapsed_s) {
  constexpr int kWidth = 30;
  const double f = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  std::string bar(kWidth, '.');
  for (int i = 0; i < static_cast<int>(f * kWidth + 1e-9); ++i) bar[static_cast<size_t>(i)] = '#';
  char buf[160];
  if (done == 0) {
    std::snprintf(buf, sizeof buf, "[%s] %zu/%zu %3.0f%% %.1f s elapsed, ETA --", bar.c_str(), done, total, 100 * f,
                  elapsed_s);
  } else {
    const double eta = elapsed_s / static_cast<double>(done) * static_cast<double>(total - done);
    std::snprintf(buf, sizeof buf, "[%s] %zu/%zu %3.0f%% %.1f s elapsed, ETA %.0f s", bar.c_str(), done, total,
                  100 * f, elapsed_s, eta);
  }
  return buf;
}

namespace {

// One trial to run: its grid point, repetition, seed and spec.
struct Job {
  GridPoint point;
  int rep;
  uint64_t seed;
  spec::TrialSpec spec;
};

// The trials this run owns (its shard) and has not finished (not in
// `existing`), counting them into stats.trials and stats.skipped. Trial specs
// are built here, on one thread: yaml-cpp nodes are not safe to read from
// several threads at once.
std::vector<Job> PlanJobs(const SweepSpec& sweep, const SweepOptions& options, int reps, const ResultsTable& existing,
                          SweepStats& stats) {
  std::set<std::string> done_keys;
  for (const ResultRow& r : existing.rows) done_keys.insert(TrialKey(r.params, r.rep));
  std::vector<Job> jobs;
  const std::vector<GridPoint> grid = ExpandGrid(sweep);
  // Rep-major order: a sweep cut short has every grid point at similar reps.
  for (int rep = 0; rep < reps; ++rep) {
    for (size_t g = 0; g < grid.size(); ++g) {
      const GridPoint& p = grid[g];
      if (!options.shard.Owns(static_cast<size_t>(rep) * grid.size() + g)) continue;
      ++stats.trials;
      if (done_keys.count(TrialKey(p.Values(sweep.params), rep))) {
        ++stats.skipped;
        continue;
      }
      const uint64_t seed = TrialSeed(sweep.base.sim.seed, rep);
      jobs.push_back({p, rep, seed, BuildTrialSpec(sweep, p, seed)});
    }
  }
  return jobs;
}

// Runs one trial: its results.csv row.
ResultRow RunJob(const SweepSpec& sweep, const Job& job, const TrialSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const TrialMetrics m = RunSweepTrial(job.spec, settings);
  ResultRow row;
  row.params = job.point.Values(sweep.params);
  row.rep = job.rep;
  row.seed = job.seed;
  for (const auto& [name, value] : m) row.metrics.push_back(value);
  row.trial_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace

SweepStats RunSweep(const SweepSpec& sweep, const SweepOptions& options, std::ostream& progress) {
  options.Validate();
  const int reps = options.reps > 0 ? options.reps : sweep.reps;
  const std::filesystem::path csv = options.out_dir / "results.csv";
  const ResultsTable empty = EmptyTable(sweep);
  const ResultsTable existing = ReadResults(csv, empty.param_columns, empty.metric_columns);
  ClaimDirectory(sweep, options, progress);
  SweepStats stats;
  const std::vector<Job> jobs = PlanJobs(sweep, options, reps, existing, stats);
  ResultsWriter writer(csv, existing);
  const TrialSettings settings{sweep.metric, sweep.escape_distance_m};

  std::atomic<size_t> next{0};
  std::mutex progress_mutex;
  size_t finished = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto report = [&](const std::string& error) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++finished;
    if (!error.empty()) {
      ++stats.failed;
      progress << "\n" << error << "\n";
    }
    if (options.progress) progress << "\r" << ProgressLine(finished, jobs.size(), elapsed()) << std::flush;
  };
  auto worker = [&] {
    while (true) {
      // SIGINT/SIGTERM: no new trials; results.csv holds every finished one,
      // so the same command resumes the sweep.
      if (common::StopRequested()) {
        common::SetShutdownStage("finishing the sweep trials in progress");
        return;
      }
      const size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      const Job& job = jobs[i];
      std::string error;
      try {
        writer.Append(RunJob(sweep, job, settings));
      } catch (const std::exception& e) {
        error = "trial " + job.point.Label(sweep.params) + " rep " + std::to_string(job.rep) + " failed: " + e.what();
      }
      report(error);
    }
  };
  if (options.progress) progress << ProgressLine(0, jobs.size(), 0.0) << std::flush;
  std::vector<std::thread> threads;
  const int n = std::max(1, std::min<int>(options.jobs, static_cast<int>(jobs.size())));
  for (int t = 0; t < n; ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (options.progress) progress << "\n";
  stats.run = jobs.size() - stats.failed;
  stats.wall_s = elapsed();
  return stats;
}

}  // namespace swarm::sweep
