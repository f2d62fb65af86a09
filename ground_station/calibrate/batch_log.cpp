#include "ground_station/calibrate/batch_log.h"

#include "ground_station/log/log_writer.h"
#include "spec/sim_spec_builder.h"
#include "sim_agents/batch.h"

namespace swarm::calibrate {

double RecordBatchTrial(const spec::TrialSpec& spec, const std::string& trial_id, const std::string& log_path,
                        const std::function<void(sim::SimSpec&)>& adjust, int64_t start_ns) {
  std::vector<std::string> ids;
  for (const spec::RobotSlot& slot : spec.robots) ids.push_back(slot.id);
  sim::SimSpec sim_spec = spec::BuildSimSpec(spec, ids, trial_id);
  if (adjust) adjust(sim_spec);
  log::LogWriter writer(log::LogWriterOptions{.path = log_path});
  writer.WriteTrial(spec::TrialInfoFromSpec(spec, trial_id), start_ns - 1'000'000'000);
  for (const spec::RobotSlot& slot : spec.robots) writer.WriteSlot(slot.id, spec::SlotMode::kSim, slot.mocap_subject);
  writer.MarkStart(start_ns);
  const auto at = [start_ns](int64_t t_ns) { return log::RecvTimes{.recv_ns = start_ns + t_ns, .src_ns = 0}; };
  int64_t now_ns = 0;  // sim time of the last tick, for status rows (which carry no sim stamp)
  sim::BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) { writer.Append(m, at(m.t_ns)); };
  cb.on_telemetry = [&](const wire::Telemetry& t) { writer.Append(t, at(t.t_ns)); };
  cb.on_event = [&](const wire::RobotEvent& e) { writer.Append(e, at(e.t_ns)); };
  cb.on_status = [&](const wire::AgentStatus& s) { writer.Append(s, at(now_ns)); };
  cb.should_stop = [&](uint64_t ticks) {
    now_ns = static_cast<int64_t>(ticks) * 10'000'000;
    return false;
  };
  const sim::BatchResult result = sim::RunBatch(sim_spec, cb);
  writer.MarkStop(start_ns + now_ns, "duration");
  writer.Close();
  return result.sim_time_s;
}

}  // namespace swarm::calibrate
