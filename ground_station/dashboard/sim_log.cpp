#include "ground_station/dashboard/sim_log.h"

#include <cmath>

#include "ground_station/dashboard/synthetic_log.h"
#include "ground_station/log/log_writer.h"
#include "sim_agents/batch.h"

namespace swarm::dashboard {
namespace {

constexpr double kWidthM = 1.5, kHeightM = 1.0;

sim::SimSpec MakeSpec(const SimLogOptions& o) {
  sim::SimSpec spec;
  spec.arena.width_m = kWidthM;
  spec.arena.height_m = kHeightM;
  spec.duration_s = o.duration_s;
  spec.seed = o.seed;
  spec.trial_id = o.trial_id;
  // A grid of start poses 0.2 m apart, clear of the walls.
  const int cols = 6;
  for (int k = 0; k < o.robots; ++k) {
    sim::RobotSpec r;
    r.id = "epuck" + std::to_string(k + 1);
    r.start_pose_W = {0.2 + 0.22 * (k % cols), 0.2 + 0.2 * (k / cols), 0.7 * k};
    spec.robots.push_back(r);
  }
  sim::Validate(spec);
  return spec;
}

}  // namespace

SimLog::SimLog(const SimLogOptions& options) : options_(options) {
  writer_ = std::make_unique<log::LogWriter>(log::LogWriterOptions{.path = options_.path});
  WriteTestTrialHeader(*writer_, options_.trial_id, kWidthM, kHeightM, options_.duration_s, options_.seed,
                       options_.start_ns);
}

SimLog::~SimLog() { Close(); }

void SimLog::Run(const std::function<bool(double t_s)>& after_tick) {
  const sim::SimSpec spec = MakeSpec(options_);
  first_robot_ = spec.robots.front().id;
  for (const auto& r : spec.robots) writer_->WriteSlot(r.id, spec::SlotMode::kSim, r.mocap_subject);
  const auto recv = [this](int64_t t_ns) { return log::RecvTimes{.recv_ns = options_.start_ns + t_ns, .src_ns = 0}; };
  sim::BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) {
    writer_->Append(m, recv(m.t_ns));
    ++rows_;
  };
  cb.on_telemetry = [&](const wire::Telemetry& t) {
    writer_->Append(t, recv(t.t_ns));
    ++rows_;
  };
  cb.on_event = [&](const wire::RobotEvent& e) {
    writer_->Append(e, recv(e.t_ns));
    ++rows_;
  };
  cb.on_status = [&](const wire::AgentStatus& s) {
    writer_->Append(s, recv(static_cast<int64_t>(std::llround(t_s_ * 1e9))));
    ++rows_;
  };
  cb.should_stop = [&](uint64_t ticks) {
    t_s_ = static_cast<double>(ticks) * 0.01;
    return after_tick && after_tick(t_s_);
  };
  sim::RunBatch(spec, cb);
  writer_->Flush();
}

void SimLog::Flush() { writer_->Flush(); }

void SimLog::AppendMarkerEvent(const std::string& marker) {
  const auto t_ns = static_cast<int64_t>(std::llround(t_s_ * 1e9));
  WriteMarkerEvent(*writer_, first_robot_, options_.trial_id, marker_seq_++, t_ns, options_.start_ns + t_ns, marker);
}

void SimLog::Stop() {
  writer_->MarkStop(options_.start_ns + static_cast<int64_t>(std::llround(t_s_ * 1e9)), "duration");
  writer_->Flush();
}

void SimLog::Close() {
  if (writer_) writer_->Close();
}

}  // namespace swarm::dashboard
