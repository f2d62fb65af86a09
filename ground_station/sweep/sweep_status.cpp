#include "ground_station/sweep/sweep_status.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ground_station/sweep/results_csv.h"
#include "ground_station/sweep/sweep_runner.h"
#include "ground_station/sweep/sweep_spec.h"

namespace swarm::sweep {

namespace fs = std::filesystem;

double ShardProgress::EtaS() const {
  if (done >= manifest.trials) return 0.0;
  if (done == 0) return -1.0;
  return static_cast<double>(manifest.trials - done) * mean_trial_wall_s / std::max(1, manifest.jobs);
}

std::string FormatDuration(double s) {
  if (s < 0) return "--";
  char buf[64];
  const long r = std::lround(s);
  if (r < 60) {
    std::snprintf(buf, sizeof buf, "%ld s", r);
  } else if (r < 3600) {
    std::snprintf(buf, sizeof buf, "%ld min %ld s", r / 60, r % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld h %ld min", r / 3600, (r % 3600) / 60);
  }
  return buf;
}

namespace {

ShardProgress ReadOne(const fs::path& dir, const SweepManifest& m) {
  std::ifstream in(dir / kSpecCopyFile, std::ios::binary);
  if (!in) throw std::runtime_error(dir.string() + ": no " + kSpecCopyFile + " beside the manifest");
  std::ostringstream text;
  text << in.rdbuf();
  const ResultsTable t = ReadSweepResults(ParseSweepSpec(text.str(), m.spec_name), dir);
  ShardProgress p;
  p.dir = dir;
  p.manifest = m;
  p.done = t.rows.size();
  double sum = 0;
  for (const ResultRow& r : t.rows) sum += r.trial_wall_s;
  p.mean_trial_wall_s = p.done ? sum / static_cast<double>(p.done) : 0.0;
  return p;
}

}  // namespace

std::vector<ShardProgress> ReadProgress(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a directory");
  std::vector<ShardProgress> out;
  std::vector<ShardProgress> shards;
  if (const auto m = ReadManifest(dir)) out.push_back(ReadOne(dir, *m));
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (!e.is_directory()) continue;
    if (const auto m = ReadManifest(e.path())) shards.push_back(ReadOne(e.path(), *m));
  }
  std::sort(shards.begin(), shards.end(), [](const ShardProgress& a, const ShardProgress& b) {
    return a.manifest.shard.index < b.manifest.shard.index;
  });
  out.insert(out.end(), shards.begin(), shards.end());
  if (out.empty()) {
    throw std::runtime_error(dir.string() + ": no " + kManifestFile + " here or one level down: not a sweep directory");
  }
  return out;
}

std::string StatusText(const std::vector<ShardProgress>& progress) {
  std::ostringstream o;
  size_t done = 0, total = 0;
  double eta = 0.0;
  bool merged = false;
  char buf[512];
  for (const ShardProgress& p : progress) {
    const bool whole = p.manifest.shard.whole();
    std::snprintf(buf, sizeof buf, "%-10s %s  %zu/%zu trials  %s\n",
                  whole ? "sweep" : ("shard " + p.manifest.shard.Text()).c_str(), p.dir.string().c_str(), p.done,
                  p.manifest.trials, p.done >= p.manifest.trials ? "done" : ("ETA " + FormatDuration(p.EtaS())).c_str());
    o << buf;
    if (whole && progress.size() > 1) {
      merged = p.done >= p.manifest.trials;  // the merged result beside its shards
      continue;
    }
    done += p.done;
    total += p.manifest.trials;
    eta = (eta < 0 || p.EtaS() < 0) ? -1.0 : std::max(eta, p.EtaS());
  }
  const double pct = total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  std::snprintf(buf, sizeof buf, "total      %zu/%zu trials (%.0f %%)  %s%s\n", done, total, pct,
                done >= total ? "done" : ("ETA " + FormatDuration(eta)).c_str(),
                progress.size() > 1 ? (merged ? ", merged" : ", not merged yet") : "");
  o << buf;
  return o.str();
}

}  // namespace swarm::sweep
