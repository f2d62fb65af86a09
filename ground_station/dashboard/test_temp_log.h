// Test-only: fresh log paths in a temporary directory of this process (ctest
// runs each gtest case as its own process, in parallel), removed when the
// test program ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "ground_station/dashboard/synthetic_log.h"

namespace swarm::dashboard::testing {

inline std::filesystem::path TempLogDirectory() {
  return std::filesystem::path(::testing::TempDir()) / ("swarm_dashboard_test." + std::to_string(getpid()));
}

class RemoveTempLogDirectory : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(TempLogDirectory()); }
};

// `name`.db in the directory, with no leftover -wal / -shm files.
inline std::string TempLog(const std::string& name) {
  static const ::testing::Environment* const cleanup = ::testing::AddGlobalTestEnvironment(new RemoveTempLogDirectory);
  (void)cleanup;
  const auto dir = TempLogDirectory();
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  return path.string();
}

// A synthetic log of `robots` robots over `duration_s`, at TempLog(name).
inline SyntheticLogOptions TempSyntheticLog(const std::string& name, int robots, double duration_s) {
  SyntheticLogOptions o{.path = TempLog(name)};
  o.trial.robots = robots;
  o.trial.duration_s = duration_s;
  return o;
}

}  // namespace swarm::dashboard::testing
