#include "ground_station/sweep/sweep_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <CLI/CLI.hpp>

namespace swarm::sweep {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("sweep_cmd_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

const char* kSpec =
    "trial: cmd\n"
    "arena: {shape: rectangle, width_m: 0.5, height_m: 0.4}\n"
    "robots:\n  - {id: a, mode: sim}\n"
    "mocap: {source: sim, rate_hz: 20}\n"
    "stop: {duration_s: 5}\n"
    "sweep:\n  metric: coverage\n  reps: 2\n  grid:\n    controller.repel: [turn_back, heading]\n";

TEST(SweepCommand, RunsATinySweepAndWritesItsFiles) {
  const auto dir = TempDir("ok");
  {
    std::ofstream(dir / "s.yaml") << kSpec;
  }
  SweepArgs a;
  a.spec_path = (dir / "s.yaml").string();
  a.out = (dir / "out").string();
  a.jobs = 2;
  a.no_progress = true;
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

}  // namespace
}  // namespace swarm::sweep
