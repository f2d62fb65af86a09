// results.csv: one row per finished trial of a sweep, appended (and flushed)
// as each trial ends, so an interrupted sweep keeps everything it finished
// and a rerun skips those trials (resume, keyed by the swept values + rep).
//
// Columns: the swept keys (their trial-spec key paths, values as written in
// the spec), `rep`, `seed`, then MetricColumns(metric) (sweep_trial.h), then
// `trial_wall_s` (the trial's own wall time, for profiling). An empty cell is
// a value that does not exist (t95_s of a trial that never reached 95 %: censored).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace swarm::sweep {

struct ResultRow {
  std::vector<std::string> params;  // one per swept key, as in the spec
  int rep = 0;
  uint64_t seed = 0;
  std::vector<std::optional<double>> metrics;  // one per metric column
  double trial_wall_s = 0.0;
};

// The key of a trial for resume: its swept values and rep.
std::string TrialKey(const std::vector<std::string>& params, int rep);

struct ResultsTable {
  std::vector<std::string> param_columns;
  std::vector<std::string> metric_columns;
  std::vector<ResultRow> rows;

  std::vector<std::string> Header() const;
  // Column index of a metric, or -1.
  int MetricIndex(const std::string& name) const;
};

// Reads results.csv. A missing file is an empty table. A header that differs
// from `param_columns` / `metric_columns` throws std::runtime_error (a
// different sweep wrote it). Lines with the wrong number of cells (a row cut
// short by a kill) are dropped.
ResultsTable ReadResults(const std::filesystem::path& path, const std::vector<std::string>& param_columns,
                         const std::vector<std::string>& metric_columns);

// Appends rows to results.csv, thread-safe. Opening rewrites the file with
// the rows of `existing` (dropping cut-short lines) and the header.
class ResultsWriter {
 public:
  ResultsWriter(const std::filesystem::path& path, const ResultsTable& existing);
  void Append(const ResultRow& row);

 private:
  std::mutex mutex_;
  std::ofstream out_;
};

// Text of one row (no newline), and a double as the CSV shows it.
std::string FormatRow(const ResultRow& row);
std::string FormatValue(const std::optional<double>& v);

}  // namespace swarm::sweep
