#include "ground_station/sweep/sweep_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "ground_station/sweep/sweep_outputs.h"
#include "ground_station/sweep/sweep_runner.h"
#include "ground_station/sweep/sweep_spec.h"

namespace swarm::sweep {

namespace {

constexpr int kExitOk = 0, kExitError = 1, kExitBadSpec = 3;

double Load1() {
  std::ifstream in("/proc/loadavg");
  double l = -1.0;
  in >> l;
  return l;
}

}  // namespace

SweepCommand::SweepCommand(CLI::App& app) {
  sub_ = app.add_subcommand("sweep", "Run a parameter sweep in batch mode: results.csv, table.md, figure (experiments/)");
  sub_->add_option("SPEC", args_.spec_path, "sweep spec YAML: a trial spec + a sweep: section (experiments/README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sub_->add_option("--reps", args_.reps, "repetitions per grid point (default: the spec's sweep.reps)")
      ->check(CLI::Range(1, 100000));
  args_.jobs = std::max(1u, std::thread::hardware_concurrency());
  sub_->add_option("-j,--jobs", args_.jobs, "worker threads")->capture_default_str()->check(CLI::Range(1, 256));
  sub_->add_option("-o,--out", args_.out, "output directory (default sweeps/<spec file stem>); a rerun resumes it");
  sub_->add_flag("--no-figures", args_.no_figures, "write results.csv and table.md only");
  sub_->add_flag("--no-progress", args_.no_progress, "no progress bar on stderr");
}

bool SweepCommand::parsed() const { return sub_->parsed(); }

int SweepCommand::Run() { return RunSweepCommand(args_); }

std::unique_ptr<SweepCommand> AddSweepCommand(CLI::App& app) { return std::make_unique<SweepCommand>(app); }

int RunSweepCommand(const SweepArgs& args) {
  SweepSpec sweep;
  try {
    sweep = LoadSweepSpec(args.spec_path);
  } catch (const spec::SpecError& e) {
    std::cerr << "sweep: invalid sweep spec: " << e.what() << "\n";
    return kExitBadSpec;
  }
  try {
    SweepOptions options;
    options.reps = args.reps;
    options.jobs = args.jobs;
    options.out_dir = args.out.empty() ? std::filesystem::path("sweeps") / std::filesystem::path(args.spec_path).stem()
                                       : std::filesystem::path(args.out);
    options.progress = !args.no_progress;
    const double load = Load1();
    const SweepStats s = RunSweep(sweep, options, std::cerr);
    OutputOptions out;
    out.figures = !args.no_figures;
    out.jobs = args.jobs;
    const std::vector<std::filesystem::path> files = WriteSweepOutputs(sweep, options.out_dir, out);
    std::ifstream table(options.out_dir / "table.md");
    std::cout << table.rdbuf();
    std::cout << "results: " << (options.out_dir / "results.csv").string() << "\n";
    for (const auto& f : files) std::cout << "wrote: " << f.string() << "\n";
    std::printf("sweep_wall_s=%.2f trials=%zu trials_per_s=%.2f skipped=%zu failed=%zu jobs=%d load1=%.2f\n", s.wall_s,
                s.run, s.wall_s > 0 ? static_cast<double>(s.run) / s.wall_s : 0.0, s.skipped, s.failed, args.jobs, load);
    std::fflush(stdout);
    return s.failed > 0 ? kExitError : kExitOk;
  } catch (const spec::SpecError& e) {
    std::cerr << "sweep: invalid sweep spec: " << e.what() << "\n";
    return kExitBadSpec;
  } catch (const std::exception& e) {
    std::cerr << "sweep: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace swarm::sweep
