#include "ground_station/orchestrator/sim_process.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

namespace swarm::orchestrator {
namespace {

TEST(SimProcess, MissingExecutableFailsAtStart) {
  EXPECT_THROW(SimProcess({"/nonexistent/sim_agents", {}, ""}), std::runtime_error);
}

TEST(SimProcess, StopsWithSigintAndWritesItsOutputFile) {
  const std::string out = (std::filesystem::temp_directory_path() / "swarm_sim_process_test.log").string();
  SimProcess p({"/bin/sh", {"-c", "echo started; trap 'echo bye; exit 0' INT; while true; do sleep 0.05; done"}, out});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_TRUE(p.Running());
  EXPECT_EQ(p.Stop(5.0), "exited with code 0");
  EXPECT_FALSE(p.Running());
  std::ifstream in(out);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("started"), std::string::npos);
  std::filesystem::remove(out);
}

TEST(SimProcess, IgnoredSigintEndsInSigkill) {
  SimProcess p({"/bin/sh", {"-c", "trap '' INT; while true; do sleep 0.05; done"}, ""});
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string how = p.Stop(0.3);
  EXPECT_NE(how.find("killed by signal 9"), std::string::npos) << how;
}

TEST(SimProcess, ReportsAnEarlyExit) {
  SimProcess p({"/bin/sh", {"-c", "exit 7"}, ""});
  for (int i = 0; i < 200 && p.Running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(p.Running());
  EXPECT_EQ(p.exit_description(), "exited with code 7");
}

}  // namespace
}  // namespace swarm::orchestrator
