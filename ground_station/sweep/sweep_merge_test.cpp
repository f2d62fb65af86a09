// Shards of a tiny real sweep merged == the unsharded sweep, row for row; the
// merge's refusals (another spec, code version, split, a missing shard or
// trial); resume per shard; status across shards.
#include "ground_station/sweep/sweep_merge.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ground_station/sweep/shard.h"
#include "ground_station/sweep/sweep_outputs.h"
#include "ground_station/sweep/sweep_runner.h"
#include "ground_station/sweep/sweep_status.h"
#include "common/test_util.h"

namespace swarm::sweep {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return common::testing::FreshTempDir("sweep_merge_" + name, false); }

const char* kSpec =
    "trial: shards\n"
    "arena: {shape: rectangle, width_m: 0.5, height_m: 0.4}\n"
    "robots:\n  - {id: a, mode: sim}\n  - {id: b, mode: sim}\n"
    "mocap: {source: sim, rate_hz: 20}\n"
    "stop: {duration_s: 4}\n"
    "sim: {seed: 11}\n"
    "sweep:\n  metric: coverage\n  reps: 3\n  grid:\n    controller.impact_range_mm: [100, 200]\n";

SweepOptions Options(const fs::path& dir, Shard shard = {}) {
  SweepOptions o;
  o.jobs = 1;
  o.progress = false;
  o.out_dir = dir;
  o.shard = shard;
  return o;
}

// results.csv's lines without the last cell (trial_wall_s, a wall time).
std::vector<std::string> RowsWithoutWallTime(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l.substr(0, l.rfind(',')));
  return out;
}

std::vector<fs::path> RunShards(const SweepSpec& sweep, const fs::path& root, int n) {
  std::vector<fs::path> dirs;
  std::ostringstream p;
  for (int k = 1; k <= n; ++k) {
    dirs.push_back(root / ("shard-" + std::to_string(k)));
    const SweepStats s = RunSweep(sweep, Options(dirs.back(), Shard{k, n}), p);
    EXPECT_EQ(s.failed, 0u) << p.str();
  }
  return dirs;
}

TEST(SweepMerge, ThreeShardsMergedEqualTheUnshardedSweepRowForRow) {
  const SweepSpec sweep = ParseSweepSpec(kSpec, "shards.yaml");
  const fs::path root = TempDir("equal");
  std::ostringstream p;
  const SweepStats whole = RunSweep(sweep, Options(root / "whole"), p);
  ASSERT_EQ(whole.run, 6u);
  const std::vector<fs::path> dirs = RunShards(sweep, root, 3);
  size_t shard_rows = 0;
  for (const fs::path& d : dirs) shard_rows += RowsWithoutWallTime(d / "results.csv").size() - 1;
  EXPECT_EQ(shard_rows, 6u);  // 2 trials each, none twice
  const SweepSpec merged = MergeShards(root / "merged", dirs);
  EXPECT_EQ(merged.text, sweep.text);
  // One thread: the unsharded file is in the runner's order, which merge keeps.
  EXPECT_EQ(RowsWithoutWallTime(root / "merged" / "results.csv"), RowsWithoutWallTime(root / "whole" / "results.csv"));
  // The same table from both.
  WriteSweepOutputs(merged, root / "merged", {false, 1});
  WriteSweepOutputs(sweep, root / "whole", {false, 1});
  std::ifstream a(root / "merged" / "table.md"), b(root / "whole" / "table.md");
  std::stringstream ta, tb;
  ta << a.rdbuf();
  tb << b.rdbuf();
  EXPECT_EQ(ta.str(), tb.str());
  // The merged directory reads as a whole sweep: a rerun there has nothing to do.
  const SweepStats again = RunSweep(sweep, Options(root / "merged"), p);
  EXPECT_EQ(again.skipped, 6u);
  EXPECT_EQ(again.run, 0u);
}

TEST(SweepMerge, RefusesOtherSpecsCodeVersionsSplitsAndMissingShards) {
  const SweepSpec sweep = ParseSweepSpec(kSpec, "shards.yaml");
  const fs::path root = TempDir("refuse");
  const std::vector<fs::path> dirs = RunShards(sweep, root, 2);
  auto error_of = [&](const std::vector<fs::path>& d, MergeOptions o = {}) {
    try {
      MergeShards(root / "out", d, o);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of({dirs[0]}).find("shard 2/2 is missing"), std::string::npos);
  EXPECT_NE(error_of({dirs[0], dirs[0]}).find("shard 1/2 is also"), std::string::npos);
  EXPECT_EQ(error_of({dirs[0]}, {true}), "");  // --partial: what there is
  // Another code version wrote shard 2.
  SweepManifest m = *ReadManifest(dirs[1]);
  const SweepManifest original = m;
  m.code_version = "0.0.1+gother";
  WriteManifest(dirs[1], m);
  EXPECT_NE(error_of(dirs).find("code version 0.0.1+gother is not"), std::string::npos) << error_of(dirs);
  // Shard 2 of another spec.
  m = original;
  m.spec_hash = TextHash("another spec");
  WriteManifest(dirs[1], m);
  EXPECT_NE(error_of(dirs).find("shards of different runs"), std::string::npos);
  // A shard of a 3-way split.
  m = original;
  m.shard = Shard{2, 3};
  WriteManifest(dirs[1], m);
  EXPECT_NE(error_of(dirs).find("another split"), std::string::npos);
  WriteManifest(dirs[1], original);
  // A trial lost from shard 2 (its last row cut by a kill): named, with its shard.
  std::vector<std::string> lines;
  {
    std::ifstream in(dirs[1] / "results.csv");
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  {
    std::ofstream out(dirs[1] / "results.csv", std::ios::trunc);
    for (size_t i = 0; i + 1 < lines.size(); ++i) out << lines[i] << "\n";
    out << lines.back().substr(0, 10);
  }
  const std::string missing = error_of(dirs);
  EXPECT_NE(missing.find("1 of 6 trials are missing"), std::string::npos) << missing;
  EXPECT_NE(missing.find("of shard 2/2"), std::string::npos) << missing;
  // Resuming shard 2 runs just that trial; then the merge succeeds.
  std::ostringstream p;
  const SweepStats s = RunSweep(sweep, Options(dirs[1], Shard{2, 2}), p);
  EXPECT_EQ(s.run, 1u);
  EXPECT_EQ(s.skipped, 2u);
  EXPECT_EQ(error_of(dirs), "");
}

TEST(SweepMerge, AShardDirectoryRefusesAnotherShardOrSpec) {
  const SweepSpec sweep = ParseSweepSpec(kSpec, "shards.yaml");
  const fs::path dir = TempDir("claim");
  std::ostringstream p;
  SweepOptions o = Options(dir, Shard{1, 3});
  o.reps = 1;
  RunSweep(sweep, o, p);
  o.shard = Shard{2, 3};
  EXPECT_TRUE(common::testing::ThrowsWith<std::runtime_error>([&] { RunSweep(sweep, o, p); }, "shard 2/3 is not 1/3"));
  const SweepSpec other = ParseSweepSpec(std::string(kSpec) + "# edited\n", "shards.yaml");
  o.shard = Shard{1, 3};
  EXPECT_TRUE(common::testing::ThrowsWith<std::runtime_error>([&] { RunSweep(other, o, p); }, "use another --out"));
  // A whole sweep's directory resumes after a spec edit, with a warning.
  const fs::path whole = TempDir("claim_whole");
  o = Options(whole);
  o.reps = 1;
  RunSweep(sweep, o, p);
  std::ostringstream warned;
  o.reps = 2;
  const SweepStats s = RunSweep(other, o, warned);
  EXPECT_EQ(s.skipped, 2u);
  EXPECT_EQ(s.run, 2u);
  EXPECT_NE(warned.str().find("warning: "), std::string::npos) << warned.str();
  EXPECT_EQ(ReadManifest(whole)->spec_hash, TextHash(other.text));
}

TEST(SweepStatus, CountsDoneTrialsPerShardWithAnEta) {
  const SweepSpec sweep = ParseSweepSpec(kSpec, "shards.yaml");
  const fs::path root = TempDir("status");
  std::ostringstream p;
  SweepOptions o = Options(root / "shard-1", Shard{1, 2});
  RunSweep(sweep, o, p);
  // Shard 2 has started: its manifest is there, one trial of its 3 done.
  o = Options(root / "shard-2", Shard{2, 2});
  o.reps = 1;
  RunSweep(sweep, o, p);
  SweepManifest m = *ReadManifest(root / "shard-2");
  m.reps = 3;
  m.trials = 3;
  WriteManifest(root / "shard-2", m);
  const std::vector<ShardProgress> progress = ReadProgress(root);
  ASSERT_EQ(progress.size(), 2u);
  EXPECT_EQ(progress[0].done, 3u);
  EXPECT_EQ(progress[1].done, 1u);
  EXPECT_GE(progress[1].EtaS(), 0.0);  // trials of a few ms: their mean may print as 0.000 s
  ShardProgress p2 = progress[1];
  p2.mean_trial_wall_s = 2.0;
  p2.manifest.jobs = 2;
  EXPECT_DOUBLE_EQ(p2.EtaS(), 2.0);  // 2 trials left x 2 s / 2 jobs
  const std::string text = StatusText(progress);
  EXPECT_NE(text.find("shard 1/2"), std::string::npos) << text;
  EXPECT_NE(text.find("3/3 trials  done"), std::string::npos) << text;
  EXPECT_NE(text.find("1/3 trials  ETA"), std::string::npos) << text;
  EXPECT_NE(text.find("total      4/6 trials (67 %)"), std::string::npos) << text;
  EXPECT_NE(text.find("not merged yet"), std::string::npos) << text;
  EXPECT_EQ(FormatDuration(75), "1 min 15 s");
  EXPECT_EQ(FormatDuration(7300), "2 h 1 min");
  EXPECT_THROW(ReadProgress(root / "shard-1" / "nothing"), std::runtime_error);
}

}  // namespace
}  // namespace swarm::sweep
