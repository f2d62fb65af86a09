#include "sim_agents/batch.h"

#include <cmath>
#include <stdexcept>

#include "sim_agents/simulation.h"

namespace swarm::sim {

namespace {
class CallbackSink : public Sink {
 public:
  explicit CallbackSink(const BatchCallbacks& cb) : cb_(cb) {}
  void OnTelemetry(const wire::Telemetry& t) override {
    if (cb_.on_telemetry) cb_.on_telemetry(t);
  }
  void OnEvent(const wire::RobotEvent& e) override {
    if (cb_.on_event) cb_.on_event(e);
  }
  void OnMocap(const wire::MocapPose& m) override {
    if (cb_.on_truth) cb_.on_truth(m);
  }
  void OnStatus(const wire::AgentStatus& s) override {
    if (cb_.on_status) cb_.on_status(s);
  }

 private:
  const BatchCallbacks& cb_;
};
}  // namespace

BatchResult RunBatch(const SimSpec& spec, const BatchCallbacks& callbacks) {
  for (size_t i = 0; i < spec.robots.size(); ++i) {
    if (spec.robots[i].body != BodyKind::kSim) {
      throw std::invalid_argument("robots[" + std::to_string(i) + "].body: batch mode simulates every robot (kSim only)");
    }
  }
  CallbackSink sink(callbacks);
  const bool any = callbacks.on_telemetry || callbacks.on_event || callbacks.on_truth || callbacks.on_status;
  SimIdentity identity;
  identity.dds_vendor = "batch";
  Simulation sim(spec, identity, any ? &sink : nullptr, nullptr);
  sim.Announce();
  sim.HandleCommand(BatchCommand(spec, wire::TrialAction::kStart));
  const uint64_t ticks = static_cast<uint64_t>(std::llround(spec.duration_s / kTickS));
  BatchResult result;
  while (sim.tick() < ticks) {
    sim.Tick();
    if (callbacks.should_stop && callbacks.should_stop(sim.tick())) break;
  }
  sim.HandleCommand(BatchCommand(spec, wire::TrialAction::kStop));
  result.ticks = sim.tick();
  result.sim_time_s = static_cast<double>(result.ticks) * kTickS;
  for (size_t i = 0; i < spec.robots.size(); ++i) {
    result.truth.push_back(sim.world().pose(i));
    result.odom.push_back(sim.controller(i)->pose_odom());
    result.true_distance_m.push_back(sim.world().true_distance_m(i));
    result.odom_distance_m.push_back(sim.controller(i)->odom_distance_m());
  }
  return result;
}

}  // namespace swarm::sim
