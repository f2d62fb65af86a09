#include "ground_station/export/export_inputs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ground_station/dashboard/sim_log.h"
#include "ground_station/log/sqlite_db.h"
#include "common/test_util.h"

namespace swarm::exporter {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return common::testing::FreshTempDir("export_inputs_" + name); }

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ExportInputs, CopiesTheLogAndWritesTheAnalysisAndGridSnapshots) {
  const fs::path dir = TempDir("ok");
  {
    dashboard::SimLogOptions o;
    o.path = (dir / "log.db").string();
    o.robots = 2;
    o.duration_s = 5.0;
    dashboard::SimLog log(o);
    log.Run([](double) { return false; });
    log.Stop();
  }
  ExportInputOptions options;
  options.grid_period_s = 1.0;
  const ExportInputs in = PrepareExport((dir / "log.db").string(), dir / "work", options);
  EXPECT_TRUE(fs::exists(in.log_copy));
  EXPECT_FALSE(fs::exists(in.log_copy.string() + "-wal"));  // one self-contained file
  // Snapshots at 0, 1, ..., 4 s and the end (5 s).
  EXPECT_EQ(in.grid_snapshots, 6u);
  const std::string json = Read(in.analysis_json);
  for (const char* key : {"\"clock\":{\"shared\":true", "\"end_tau_ns\":\"", "\"robots\":[{\"id\":",
                          "\"alignment\":", "\"snapshot_t_s\":[0,1,2,3,4,", "\"series\":[[0,"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json.substr(0, 400);
  }
  // 1.5 m x 1 m at 1 cm cells, one byte each: 0 outside, 1 free, 2 covered, 3 band.
  const std::string cells = Read(in.coverage_grid);
  ASSERT_EQ(cells.size() % 6, 0u);
  const std::string first = cells.substr(0, cells.size() / 6), last = cells.substr(cells.size() * 5 / 6);
  const auto covered = [](const std::string& s) { return std::count(s.begin(), s.end(), '\2'); };
  EXPECT_LT(covered(first), covered(last));
  // The 30 mm wall-clearance band: 150 x 100 cells less the coverable 144 x 94.
  EXPECT_EQ(std::count(last.begin(), last.end(), '\3'), 150 * 100 - 144 * 94);
}

TEST(ExportInputs, AForeignOrTruncatedFileIsALogErrorNamingIt) {
  const fs::path dir = TempDir("bad");
  std::ofstream(dir / "foreign.db") << "not a database at all";
  try {
    PrepareExport((dir / "foreign.db").string(), dir / "work");
    ADD_FAILURE();
  } catch (const log::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("foreign.db"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PrepareExport((dir / "missing.db").string(), dir / "work"), log::LogError);
  ExportInputOptions bad;
  bad.grid_period_s = 0.0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::exporter
