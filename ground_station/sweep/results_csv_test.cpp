#include "ground_station/sweep/results_csv.h"
#include "common/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace swarm::sweep {
namespace {

std::filesystem::path TempDir(const std::string& name) { return common::testing::FreshTempDir("sweep_csv_" + name); }

ResultRow Row(const std::string& v, int rep, std::optional<double> t95) {
  ResultRow r;
  r.params = {v};
  r.rep = rep;
  r.seed = 1000 + static_cast<uint64_t>(rep);
  r.metrics = {t95, 0.5};
  r.trial_wall_s = 0.25;
  return r;
}

TEST(ResultsCsv, HeaderRowsAndEmptyCellsRoundTrip) {
  const auto dir = TempDir("rt");
  ResultsTable t;
  t.param_columns = {"controller.memory_time_s"};
  t.metric_columns = {"t95_s", "coverage_final"};
  EXPECT_EQ(t.Header(), (std::vector<std::string>{"controller.memory_time_s", "rep", "seed", "t95_s", "coverage_final",
                                                  "trial_wall_s"}));
  {
    ResultsWriter w(dir / "results.csv", t);
    w.Append(Row("60", 0, 412.5));
    w.Append(Row("60", 1, std::nullopt));
  }
  std::ifstream in(dir / "results.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "controller.memory_time_s,rep,seed,t95_s,coverage_final,trial_wall_s");
  std::getline(in, line);
  EXPECT_EQ(line, "60,0,1000,412.5,0.5,0.250");
  std::getline(in, line);
  EXPECT_EQ(line, "60,1,1001,,0.5,0.250");  // censored: empty t95_s
  const ResultsTable back = ReadResults(dir / "results.csv", t.param_columns, t.metric_columns);
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(*back.rows[0].metrics[0], 412.5);
  EXPECT_FALSE(back.rows[1].metrics[0].has_value());
  EXPECT_EQ(back.rows[1].seed, 1001u);
  EXPECT_EQ(TrialKey(back.rows[1].params, back.rows[1].rep), "60,rep=1");
}

TEST(ResultsCsv, RowsCutShortByAKillAreDroppedAndRewritten) {
  const auto dir = TempDir("cut");
  {
    std::ofstream out(dir / "results.csv");
    out << "k,rep,seed,t95_s,trial_wall_s\n1,0,5,100,0.1\n1,1,6,1";  // second row cut short
  }
  const ResultsTable t = ReadResults(dir / "results.csv", {"k"}, {"t95_s"});
  ASSERT_EQ(t.rows.size(), 1u);
  { ResultsWriter w(dir / "results.csv", t); }
  std::ifstream in(dir / "results.csv");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all, "k,rep,seed,t95_s,trial_wall_s\n1,0,5,100,0.100\n");
}

TEST(ResultsCsv, AnotherSweepsHeaderIsAnError) {
  const auto dir = TempDir("hdr");
  {
    std::ofstream out(dir / "results.csv");
    out << "sim.lux,rep,seed,t95_s,trial_wall_s\n";
  }
  EXPECT_THROW(ReadResults(dir / "results.csv", {"k"}, {"t95_s"}), std::runtime_error);
  EXPECT_TRUE(ReadResults(dir / "missing.csv", {"k"}, {"t95_s"}).rows.empty());
}

}  // namespace
}  // namespace swarm::sweep
