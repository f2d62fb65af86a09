// sim bench: robot-ticks per second of the simulated world with the real
// controller, one thread, headless (no sink), at constant density (about 5
// robots per 1.5 m^2), and heap bytes per robot. One line per case:
//   robots=N robot_ticks_per_s=X bytes_per_robot=Y wall_robot_ticks_per_s=W
//   world_only_robot_ticks_per_s=V
// X is per second of this thread's CPU time, W per second of wall time, V
// the world alone (sensing + drive + contacts) with a scripted drive.
#include <malloc.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "sim_agents/rng.h"
#include "sim_agents/simulation.h"

namespace {

swarm::sim::SimSpec SceneFor(int n) {
  swarm::sim::SimSpec spec;
  if (n <= 5) {
    spec.arena.width_m = 1.5;  // the Table 4-1 scene
    spec.arena.height_m = 1.0;
  } else {
    const double side = std::sqrt(n * 1.5 / 5.0);
    spec.arena.width_m = side;
    spec.arena.height_m = side;
  }
  // Jittered grid: one robot per cell of equal area, clear of walls and neighbours.
  const int cols = static_cast<int>(std::ceil(std::sqrt(n * spec.arena.width_m / spec.arena.height_m)));
  const int rows = (n + cols - 1) / cols;
  const double cw = spec.arena.width_m / cols;
  const double ch = spec.arena.height_m / rows;
  swarm::sim::Rng rng(42);
  for (int i = 0; i < n; ++i) {
    swarm::sim::RobotSpec r;
    r.id = "r";
    r.id += std::to_string(i);
    const double jx = (cw - 0.08) * (rng.Uniform() - 0.5);
    const double jy = (ch - 0.08) * (rng.Uniform() - 0.5);
    r.start_pose_W = {cw * (0.5 + i % cols) + jx, ch * (0.5 + i / cols) + jy, rng.Uniform(-3.14, 3.14)};
    spec.robots.push_back(r);
  }
  return spec;
}

size_t HeapBytes() { return mallinfo2().uordblks; }

// This thread's CPU time: the machine is shared, so wall time would charge
// other processes' work to the simulator.
double ThreadCpuS() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  const double robot_ticks = argc > 1 ? std::atof(argv[1]) : 2e7;  // per case
  std::vector<int> cases = {5, 50, 500, 5000};
  if (argc > 2) cases = {std::atoi(argv[2])};  // one case (profiling)
  for (int n : cases) {
    const swarm::sim::SimSpec spec = SceneFor(n);
    // Trials of at most 10 simulated minutes (a sweep's trials; the
    // controller's boundary memory grows over a trial), repeated until the
    // case has run `robot_ticks`.
    const uint64_t trial_ticks = static_cast<uint64_t>(std::clamp(robot_ticks / n, 1000.0, 60000.0));
    const uint64_t trials = std::max<uint64_t>(1, static_cast<uint64_t>(robot_ticks / (n * trial_ticks)));
    double cpu_s = 0.0, wall_s = 0.0;
    size_t bytes = 0;
    for (uint64_t k = 0; k < trials; ++k) {
      const size_t heap0 = HeapBytes();
      const auto t0 = std::chrono::steady_clock::now();
      const double cpu0 = ThreadCpuS();
      auto sim = std::make_unique<swarm::sim::Simulation>(spec, swarm::sim::SimIdentity{}, nullptr, nullptr);
      swarm::sim::SimSpec seeded = spec;
      seeded.seed = 1 + k;
      sim->HandleCommand(swarm::sim::BatchCommand(seeded, swarm::wire::TrialAction::kStart));
      for (uint64_t t = 0; t < trial_ticks; ++t) sim->Tick();
      cpu_s += ThreadCpuS() - cpu0;
      wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      bytes = std::max(bytes, (HeapBytes() - heap0) / n);
    }
    const double done = static_cast<double>(n) * static_cast<double>(trial_ticks * trials);
    // The world's own share: the same scene with a scripted drive (forward,
    // then a 90 deg turn, per robot) instead of the controller.
    double world_cpu_s = 0.0;
    {
      swarm::sim::World world(spec);
      std::vector<swarm::controller::WheelCommand> cmd(n);
      swarm::controller::SensorFrame frame;
      const uint64_t ticks = trial_ticks * trials;
      const double cpu0 = ThreadCpuS();
      for (uint64_t t = 0; t < ticks; ++t) {
        const bool turning = t % 290 >= 200;
        for (int i = 0; i < n; ++i) {
          world.Sense(i, frame);
          const bool blocked = frame.ir[0] > 200 || frame.ir[7] > 200;
          cmd[i].left_m_s = turning || blocked ? -0.046 : 0.1;
          cmd[i].right_m_s = turning || blocked ? 0.046 : 0.1;
        }
        world.Step(cmd);
      }
      world_cpu_s = ThreadCpuS() - cpu0;
    }
    std::printf("robots=%d robot_ticks_per_s=%.0f bytes_per_robot=%zu wall_robot_ticks_per_s=%.0f "
                "world_only_robot_ticks_per_s=%.0f\n",
                n, done / cpu_s, bytes, done / wall_s, done / world_cpu_s);
    std::fflush(stdout);
  }
  return 0;
}
