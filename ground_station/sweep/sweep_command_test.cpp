#include "ground_station/sweep/sweep_command.h"
#include "common/test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>

namespace swarm::sweep {
namespace {

std::filesystem::path TempDir(const std::string& name) { return common::testing::FreshTempDir("sweep_cmd_" + name); }

const char* kSpec =
    "trial: cmd\n"
    "arena: {shape: rectangle, width_m: 0.5, height_m: 0.4}\n"
    "robots:\n  - {id: a, mode: sim}\n"
    "mocap: {source: sim, rate_hz: 20}\n"
    "stop: {duration_s: 5}\n"
    "sweep:\n  metric: coverage\n  reps: 2\n  grid:\n    controller.repel: [turn_back, heading]\n";

// kSpec written to DIR/s.yaml, run into DIR/out without a progress bar.
SweepArgs TinySweepIn(const std::filesystem::path& dir) {
  std::ofstream(dir / "s.yaml") << kSpec;
  SweepArgs a;
  a.spec_path = (dir / "s.yaml").string();
  a.out = (dir / "out").string();
  a.no_progress = true;
  return a;
}

TEST(SweepCommand, SingleTrialsOfASweepDirectoryAndItsExitCodes) {
  const auto dir = TempDir("single");
  SweepArgs a = TinySweepIn(dir);
  a.no_figures = true;
  ASSERT_EQ(RunSweepCommand(a), 0);
  SingleTrialsArgs s;
  s.spec_path = a.spec_path;
  s.out = a.out;
  s.column = "coverage_final";
  s.draws = 100;
  EXPECT_EQ(RunSingleTrialsCommand(s), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "single_trials_coverage_final.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "single_trials_coverage_final.png"));
  s.column = "no_such_column";
  EXPECT_EQ(RunSingleTrialsCommand(s), 2);
  s.spec_path = (dir / "missing.yaml").string();
  EXPECT_EQ(RunSingleTrialsCommand(s), 3);  // an unreadable spec is a bad spec
}

TEST(SweepCommand, RunsATinySweepAndWritesItsFiles) {
  const auto dir = TempDir("ok");
  SweepArgs a = TinySweepIn(dir);
  a.jobs = 2;
  EXPECT_EQ(RunSweepCommand(a), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "results.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "table.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "figure.png"));
  // A results.csv of another sweep in the same place: runtime error, untouched.
  {
    std::ofstream(dir / "out" / "results.csv") << "x,rep,seed,t95_s,trial_wall_s\n";
  }
  EXPECT_EQ(RunSweepCommand(a), 1);
}

TEST(SweepCommand, BadSpecIsExitCode3) {
  const auto dir = TempDir("bad");
  {
    std::ofstream(dir / "s.yaml") << std::string(kSpec) + "  figure: pie\n";
  }
  SweepArgs a;
  a.spec_path = (dir / "s.yaml").string();
  a.out = (dir / "out").string();
  a.no_progress = true;
  EXPECT_EQ(RunSweepCommand(a), 3);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.csv"));
}

TEST(SweepCommand, RegistersTheSubcommandWithItsOptions) {
  const auto dir = TempDir("cli");
  {
    std::ofstream(dir / "s.yaml") << kSpec;
  }
  CLI::App app;
  auto cmd = AddSweepCommand(app);
  std::vector<std::string> args = {"sweep", (dir / "s.yaml").string(), "--reps", "3", "--jobs", "1", "--out", "d"};
  std::reverse(args.begin(), args.end());
  app.parse(args);
  EXPECT_TRUE(cmd->parsed());
  CLI::App other;
  auto unused = AddSweepCommand(other);
  other.add_subcommand("run");
  std::vector<std::string> run = {"run"};
  other.parse(run);
  EXPECT_FALSE(unused->parsed());
}

TEST(SweepCommand, ParsesMergeSubmitAndStatusAsSubcommands) {
  const auto dir = TempDir("subs");
  {
    std::ofstream(dir / "s.yaml") << kSpec;
  }
  std::filesystem::create_directories(dir / "a");
  for (std::vector<std::string> args :
       {std::vector<std::string>{"sweep", "merge", (dir / "m").string(), (dir / "a").string()},
        std::vector<std::string>{"sweep", "submit", (dir / "s.yaml").string(), "--slurm", "--tasks", "3", "--out", "o",
                                 "--dry-run"},
        std::vector<std::string>{"sweep", "status", (dir / "a").string()}}) {
    CLI::App app;
    auto cmd = AddSweepCommand(app);
    std::reverse(args.begin(), args.end());
    EXPECT_NO_THROW(app.parse(args));
    EXPECT_TRUE(cmd->parsed());
  }
  // submit without --slurm or --tasks is a usage error.
  CLI::App app;
  auto cmd = AddSweepCommand(app);
  std::vector<std::string> args = {"sweep", "submit", (dir / "s.yaml").string(), "--out", "o"};
  std::reverse(args.begin(), args.end());
  EXPECT_THROW(app.parse(args), CLI::ParseError);
}

TEST(SweepCommand, SlurmScriptsRunOneShardPerArrayTaskThenTheMerge) {
  SlurmOptions o;
  o.spec_path = "/specs/big sweep.yaml";
  o.out_dir = "/scratch/run";
  o.tasks = 4;
  o.cpus_per_task = 8;
  o.reps = 100;
  o.partition = "short";
  o.time = "2:00:00";
  o.executable = "/opt/swarm/swarm-gs";
  const SlurmScripts s = MakeSlurmScripts(o);
  for (const char* want :
       {"#SBATCH --array=1-4\n", "#SBATCH --cpus-per-task=8\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=2:00:00\n", "#SBATCH --output=/scratch/run/slurm/shard-%a.log\n",
        "exec '/opt/swarm/swarm-gs' sweep '/scratch/run/slurm/big sweep.yaml' --shard \"${SLURM_ARRAY_TASK_ID}/4\" "
        "--jobs \"${SLURM_CPUS_PER_TASK:-1}\" --reps 100 --out '/scratch/run'/shard-\"${SLURM_ARRAY_TASK_ID}\""}) {
    EXPECT_NE(s.shards.find(want), std::string::npos) << want << "\n" << s.shards;
  }
  EXPECT_NE(s.merge.find("#SBATCH --kill-on-invalid-dep=yes\n"), std::string::npos) << s.merge;
  EXPECT_NE(s.merge.find("sweep merge '/scratch/run' '/scratch/run/shard-1' '/scratch/run/shard-2' "
                         "'/scratch/run/shard-3' '/scratch/run/shard-4' --jobs"),
            std::string::npos)
      << s.merge;
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  // A dry run prints both scripts and how they would be submitted, and writes nothing.
  o.dry_run = true;
  o.out_dir = TempDir("dry") / "never";
  std::ostringstream out;
  SubmitToSlurm(o, out);
  EXPECT_NE(out.str().find("--dependency=afterok:<array job id>"), std::string::npos) << out.str();
  EXPECT_FALSE(std::filesystem::exists(o.out_dir));
  o.tasks = 0;
  EXPECT_THROW(MakeSlurmScripts(o), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::sweep
