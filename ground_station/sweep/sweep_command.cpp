#include "ground_station/sweep/sweep_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "common/build_version.h"
#include "ground_station/sweep/shard.h"
#include "ground_station/sweep/single_trials.h"
#include "ground_station/sweep/sweep_merge.h"
#include "ground_station/sweep/sweep_outputs.h"
#include "ground_station/sweep/sweep_runner.h"
#include "ground_station/sweep/sweep_spec.h"
#include "ground_station/sweep/sweep_status.h"

namespace swarm::sweep {

namespace {

constexpr int kExitOk = 0, kExitError = 1, kExitUsage = 2, kExitBadSpec = 3;

// This binary, for the Slurm jobs to run.
std::string SelfExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : self.string();
}

// Writes table.md and the figure into `dir`, prints the table and the paths.
void WriteAndPrintOutputs(const SweepSpec& sweep, const std::filesystem::path& dir, bool figures, int jobs) {
  OutputOptions out;
  out.figures = figures;
  out.jobs = jobs;
  const std::vector<std::filesystem::path> files = WriteSweepOutputs(sweep, dir, out);
  std::ifstream table(dir / "table.md");
  std::cout << table.rdbuf();
  std::cout << "results: " << (dir / "results.csv").string() << "\n";
  for (const auto& f : files) std::cout << "wrote: " << f.string() << "\n";
}

// --out, or sweeps/<spec file stem>.
std::filesystem::path OutDir(const std::string& out, const std::string& spec_path) {
  return out.empty() ? std::filesystem::path("sweeps") / std::filesystem::path(spec_path).stem()
                     : std::filesystem::path(out);
}

// The spec, or nullopt after "<command>: invalid sweep spec: <file:line:key ...>" on stderr.
std::optional<SweepSpec> LoadOrSay(const std::string& path, const std::string& command) {
  try {
    return LoadSweepSpec(path);
  } catch (const spec::SpecError& e) {
    std::cerr << command << ": invalid sweep spec: " << e.what() << "\n";
    return std::nullopt;
  }
}

// Runs `body` (which returns the exit code) and turns what it throws into
// one, with "<command>: ..." on stderr: an invalid spec 3, anything else 1.
template <typename Body>
int ExitCodeOf(const char* command, Body&& body) {
  try {
    return body();
  } catch (const spec::SpecError& e) {
    std::cerr << command << ": invalid sweep spec: " << e.what() << "\n";
    return kExitBadSpec;
  } catch (const std::exception& e) {
    std::cerr << command << ": " << e.what() << "\n";
    return kExitError;
  }
}

double Load1() {
  std::ifstream in("/proc/loadavg");
  double l = -1.0;
  in >> l;
  return l;
}

unsigned DefaultJobs() { return std::max(1u, std::thread::hardware_concurrency()); }

void AddMergeOptions(CLI::App& merge, MergeArgs& a) {
  merge.add_option("OUT", a.out, "output directory")->required();
  merge.add_option("SHARD_DIR", a.shard_dirs, "the shards' --out directories")
      ->required()
      ->check(CLI::ExistingDirectory);
  a.jobs = DefaultJobs();
  merge.add_option("-j,--jobs", a.jobs, "threads for the coverage-map figure's re-runs")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  merge.add_flag("--partial", a.partial, "merge even with shards or trials missing");
  merge.add_flag("--no-figures", a.no_figures, "write results.csv and table.md only");
}

void AddSubmitOptions(CLI::App& submit, SlurmOptions& a) {
  submit.add_option("SPEC", a.spec_path, "sweep spec YAML")->required()->check(CLI::ExistingFile);
  // Required so that the scheduler is named; it stores nothing (Slurm is the only one).
  const std::string slurm_help = "submit to Slurm with sbatch (the only scheduler)";
  submit.add_flag("--slurm", slurm_help)->required();
  submit.add_option("--tasks", a.tasks, "shards (array tasks)")->required()->check(CLI::Range(1, 100000));
  submit.add_option("--partition", a.partition, "sbatch --partition");
  submit.add_option("--time", a.time, "sbatch --time per shard, e.g. 2:00:00");
  submit.add_option("--cpus-per-task", a.cpus_per_task, "CPUs per shard (its --jobs)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  submit.add_option("--reps", a.reps, "repetitions per grid point (default: the spec's)")->check(CLI::Range(1, 100000));
  submit.add_option("-o,--out", a.out_dir, "output directory (shared with the nodes)")->required();
  submit.add_option("--sbatch", a.sbatch, "the sbatch command")->capture_default_str();
  submit.add_flag("--dry-run", a.dry_run, "print the scripts, submit nothing");
}

int Submit(const SlurmOptions& parsed) {
  SlurmOptions options = parsed;
  options.executable = SelfExecutable();
  return RunSubmitCommand(options);
}

void AddStatusOptions(CLI::App& status, std::string& dir) {
  status.add_option("DIR", dir, "the sweep's --out directory")->required();
}

void AddSingleTrialsOptions(CLI::App& single, SingleTrialsArgs& a) {
  single.add_option("SPEC", a.spec_path, "the sweep spec YAML")->required()->check(CLI::ExistingFile);
  single.add_option("-o,--out", a.out, "the sweep's directory (default sweeps/<spec file stem>)");
  single.add_option("--column", a.column, "results.csv column, e.g. head_extent_product")->required();
  single.add_option("--scale", a.scale, "display scale, the thesis numbers' unit (100 for %)")->capture_default_str();
  single.add_option("--draws", a.draws, "draws")->capture_default_str()->check(CLI::Range(1, 100000000));
  single.add_option("--seed", a.seed, "the draws' seed")->capture_default_str();
}

// `sweep SPEC`'s options, and its subcommands: `sweep merge|submit|status|single-trials`.
struct SweepCommandArgs {
  SweepArgs sweep;
  cli::Subcommands children;
};

void AddSweepOptions(CLI::App& sub, SweepCommandArgs& a) {
  sub.require_subcommand(0, 1);
  sub.add_option("SPEC", a.sweep.spec_path, "sweep spec YAML: a trial spec + a sweep: section (experiments/README.md)")
      ->check(CLI::ExistingFile);
  sub.add_option("--reps", a.sweep.reps, "repetitions per grid point (default: the spec's sweep.reps)")
      ->check(CLI::Range(1, 100000));
  a.sweep.jobs = DefaultJobs();
  sub.add_option("-j,--jobs", a.sweep.jobs, "worker threads")->capture_default_str()->check(CLI::Range(1, 256));
  sub.add_option("-o,--out", a.sweep.out, "output directory (default sweeps/<spec file stem>); a rerun resumes it");
  sub.add_flag("--no-figures", a.sweep.no_figures, "write results.csv and table.md only");
  sub.add_flag("--no-progress", a.sweep.no_progress, "no progress bar on stderr");
  sub.add_option("--shard", a.sweep.shard,
                 "run only shard K of N of the trials (1 <= K <= N; merge them with `sweep merge`)");

  a.children.push_back(cli::MakeSubcommand<MergeArgs>(
      sub, "merge", "Merge shard directories into OUT: results.csv, table.md, figure as unsharded", AddMergeOptions,
      RunMergeCommand));
  a.children.push_back(cli::MakeSubcommand<SlurmOptions>(
      sub, "submit", "Submit the sweep to Slurm: a job array of shards + a merge job (afterok)", AddSubmitOptions,
      Submit));
  a.children.push_back(cli::MakeSubcommand<std::string>(
      sub, "status", "Progress of a (sharded) sweep directory: done/total and ETA", AddStatusOptions,
      RunStatusCommand));
  a.children.push_back(cli::MakeSubcommand<SingleTrialsArgs>(
      sub, "single-trials",
      "What one trial per value of the first swept key (as the thesis ran) could show: "
      "a resampling of the sweep's trials against the thesis's numbers",
      AddSingleTrialsOptions, RunSingleTrialsCommand));
}

// The chosen subcommand, else the sweep of SPEC.
int RunSweepOrChild(const SweepCommandArgs& a) {
  if (cli::Subcommand* child = cli::FindParsed(a.children)) return child->Run();
  if (a.sweep.spec_path.empty()) {
    std::cerr << "sweep: SPEC is required (or one of: merge, submit, status, single-trials)\n";
    return kExitUsage;
  }
  return RunSweepCommand(a.sweep);
}

}  // namespace

std::unique_ptr<cli::Subcommand> AddSweepCommand(CLI::App& app) {
  return cli::MakeSubcommand<SweepCommandArgs>(
      app, "sweep", "Run a parameter sweep in batch mode: results.csv, table.md, figure (experiments/)",
      AddSweepOptions, RunSweepOrChild);
}

int RunSweepCommand(const SweepArgs& args) {
  const std::optional<SweepSpec> loaded = LoadOrSay(args.spec_path, "sweep");
  if (!loaded) return kExitBadSpec;
  const SweepSpec& sweep = *loaded;
  return ExitCodeOf("sweep", [&] {
    SweepOptions options;
    options.reps = args.reps;
    options.jobs = args.jobs;
    options.out_dir = OutDir(args.out, args.spec_path);
    options.progress = !args.no_progress;
    try {
      if (!args.shard.empty()) options.shard = Shard::Parse(args.shard);
    } catch (const std::invalid_argument& e) {
      std::cerr << "sweep: " << e.what() << "\n";
      return kExitUsage;
    }
    const double load = Load1();
    const SweepStats s = RunSweep(sweep, options, std::cerr);
    WriteAndPrintOutputs(sweep, options.out_dir, !args.no_figures, args.jobs);
    std::printf("sweep_wall_s=%.2f trials=%zu trials_per_s=%.2f skipped=%zu failed=%zu jobs=%d load1=%.2f\n", s.wall_s,
                s.run, s.wall_s > 0 ? static_cast<double>(s.run) / s.wall_s : 0.0, s.skipped, s.failed, args.jobs, load);
    std::fflush(stdout);
    return s.failed > 0 ? kExitError : kExitOk;
  });
}

int RunMergeCommand(const MergeArgs& args) {
  return ExitCodeOf("sweep merge", [&] {
    std::vector<std::filesystem::path> dirs(args.shard_dirs.begin(), args.shard_dirs.end());
    MergeOptions options;
    options.partial = args.partial;
    const SweepSpec sweep = MergeShards(args.out, dirs, options);
    const std::optional<SweepManifest> m = ReadManifest(args.out);
    if (!args.no_figures && sweep.figure == FigureKind::kCoverageMaps && m &&
        m->code_version != common::BuildVersion()) {
      std::cerr << "sweep merge: warning: the coverage maps are re-run by this binary (" << common::BuildVersion()
                << "), the shards ran " << m->code_version << "\n";
    }
    WriteAndPrintOutputs(sweep, args.out, !args.no_figures, args.jobs);
    std::cout << "merged " << dirs.size() << " shard directories: " << (m ? m->trials : 0) << " trials\n";
    return kExitOk;
  });
}

int RunSubmitCommand(const SlurmOptions& options) {
  try {
    LoadSweepSpec(options.spec_path);  // fail here, not in N jobs
  } catch (const spec::SpecError& e) {
    std::cerr << "sweep submit: invalid sweep spec: " << e.what() << "\n";
    return kExitBadSpec;
  }
  try {
    SubmitToSlurm(options, std::cout);
    return kExitOk;
  } catch (const std::invalid_argument& e) {
    std::cerr << "sweep submit: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "sweep submit: " << e.what() << "\n";
    return kExitError;
  }
}

int RunStatusCommand(const std::string& dir) {
  try {
    std::cout << StatusText(ReadProgress(dir));
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "sweep status: " << e.what() << "\n";
    return kExitError;
  }
}

int RunSingleTrialsCommand(const SingleTrialsArgs& args) {
  const std::optional<SweepSpec> sweep = LoadOrSay(args.spec_path, "sweep single-trials");
  if (!sweep) return kExitBadSpec;
  try {
    SingleTrialsRequest request;
    request.column = args.column;
    request.scale = args.scale;
    request.draw.draws = args.draws;
    request.draw.seed = args.seed;
    const std::vector<std::filesystem::path> files = WriteSingleTrials(*sweep, OutDir(args.out, args.spec_path), request);
    std::ifstream md(files[0]);
    std::cout << md.rdbuf();
    for (const auto& f : files) std::cout << "wrote: " << f.string() << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "sweep single-trials: " << e.what() << "\n";
    // An unknown column is a usage error; an unreadable directory a runtime one.
    return dynamic_cast<const std::invalid_argument*>(&e) ? kExitUsage : kExitError;
  }
}

}  // namespace swarm::sweep
