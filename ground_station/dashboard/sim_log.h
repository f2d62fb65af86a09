// SimLog: records a short batch-mode simulator trial (sim_agents RunBatch:
// the real world model and the real controller, in-process, no DDS) into a
// trial log with the recorder library, as the ground station would record
// it: every MocapPose, Telemetry, RobotEvent and AgentStatus the simulator
// publishes. The recorder clock is START + sim time (a 1x sim).
//
// `after_tick` is called after every 10 ms tick with the sim time; it may
// commit (Flush), append marker events or pause, so a test can watch the log
// grow like a live trial. Returning true ends the run.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace swarm::log {
class LogWriter;
}

namespace swarm::dashboard {

struct SimLogOptions {
  std::string path;
  std::string trial_id = "sim";
  int robots = 5;          // start poses on a grid in the 1.5 m x 1 m arena
  double duration_s = 60.0;
  uint64_t seed = 1;
  int64_t start_ns = 1'700'000'000'000'000'000;  // recorder clock of START
};

class SimLog {
 public:
  explicit SimLog(const SimLogOptions& options);  // writes the trial row and START
  ~SimLog();

  void Run(const std::function<bool(double t_s)>& after_tick);
  void Flush();
  void AppendMarkerEvent(const std::string& marker);
  void Stop();
  void Close();
  double t_s() const { return t_s_; }
  int64_t rows_written() const { return rows_; }

 private:
  SimLogOptions options_;
  std::unique_ptr<log::LogWriter> writer_;
  double t_s_ = 0.0;
  int64_t rows_ = 0;
  uint32_t marker_seq_ = 100000;
  std::string first_robot_;
};

}  // namespace swarm::dashboard
