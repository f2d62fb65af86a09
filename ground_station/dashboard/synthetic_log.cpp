#include "ground_station/dashboard/synthetic_log.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/wire_samples.h"
#include "ground_station/log/log_writer.h"

namespace swarm::dashboard {
namespace {

// Samples are written in the order the recorder would have received them.
template <typename T>
void SortByReceiveTime(std::vector<T>& v) {
  std::stable_sort(v.begin(), v.end(), [](const T& a, const T& b) { return a.recv_ns < b.recv_ns; });
}

wire::FsmState StateAt(const std::vector<int64_t>& contacts_ns, int64_t t_ns, int robot) {
  // After a contact: face the obstacle, wait for the camera, repel.
  auto it = std::upper_bound(contacts_ns.begin(), contacts_ns.end(), t_ns);
  if (it != contacts_ns.begin()) {
    const int64_t since_ns = t_ns - *std::prev(it);
    if (since_ns < 300'000'000) return wire::FsmState::kFaceObstacle;
    if (since_ns < 500'000'000) return wire::FsmState::kCameraWait;
    if (since_ns < 1'200'000'000) return wire::FsmState::kRepelTurn;
  }
  // Otherwise a 3 s walk cycle: choose and turn 0.8 s, then move.
  const int64_t phase_ns = (t_ns + robot * 700'000'000LL) % 3'000'000'000LL;
  if (phase_ns < 50'000'000) return wire::FsmState::kChooseAngle;
  if (phase_ns < 800'000'000) return wire::FsmState::kTurning;
  if (phase_ns < 850'000'000) return wire::FsmState::kChooseStep;
  return wire::FsmState::kMoving;
}

}  // namespace

void WriteTestTrialHeader(log::LogWriter& writer, const std::string& trial_id, double width_m, double height_m,
                          double duration_s, uint64_t seed, int64_t start_ns) {
  spec::TrialInfo info;
  info.trial_id = trial_id;
  info.dds_vendor = "fastdds";
  info.sim_speed = 1.0;
  info.duration_s = duration_s;
  info.stop_coverage = 0.95;
  info.seed = seed;
  info.arena.width_m = width_m;
  info.arena.height_m = height_m;
  info.arena.outer = PolygonWithHoles::Rectangle(0.0, 0.0, width_m, height_m).vertices;
  info.arena.x_max_m = width_m;
  info.arena.y_max_m = height_m;
  writer.WriteTrial(info, start_ns - 1'000'000'000);
  writer.MarkStart(start_ns);
  writer.Flush();
}

void WriteMarkerEvent(log::LogWriter& writer, const std::string& robot_id, const std::string& trial_id,
                      uint32_t seq, int64_t t_ns, int64_t recv_ns, const std::string& marker) {
  wire::RobotEvent e;
  e.robot_id = robot_id;
  e.trial_id = trial_id;
  e.seq = seq;
  e.t_ns = t_ns;
  e.kind = wire::EventKind::kFault;
  e.detail = marker;
  writer.Append(e, {.recv_ns = recv_ns, .src_ns = 0});
  writer.Flush();
}

SyntheticLog::SyntheticLog(const SyntheticLogOptions& options) : options_(options) {
  data_ = analysis::MakeSyntheticTrial(options_.trial);
  SortByReceiveTime(data_.truth);
  SortByReceiveTime(data_.odom);
  SortByReceiveTime(data_.events);
  // FSM states from the contacts.
  std::map<std::string, std::vector<int64_t>> contacts;
  for (const auto& e : data_.events) {
    if (e.kind == wire::EventKind::kObstacleConfirmed) contacts[e.robot_id].push_back(e.t_ns);
  }
  for (auto& [robot, times] : contacts) std::sort(times.begin(), times.end());
  for (auto& s : data_.odom) {
    const int robot = std::atoi(s.robot_id.c_str() + std::min<size_t>(5, s.robot_id.size()));
    s.fsm_state = StateAt(contacts[s.robot_id], s.t_ns, robot);
  }

  writer_ = std::make_unique<log::LogWriter>(log::LogWriterOptions{.path = options_.path});
  const int64_t start_ns = options_.trial.recorder_start_ns;
  WriteTestTrialHeader(*writer_, options_.trial_id, options_.trial.arena_x_m, options_.trial.arena_y_m,
                       options_.trial.duration_s, options_.trial.seed, start_ns);
  for (const auto& a : data_.agents) {
    writer_->WriteSlot(a.robot_id, spec::SlotMode::kAuto, a.mocap_subject);
    wire::AgentStatus status;
    status.robot_id = a.robot_id;
    status.kind = a.kind;
    status.state = wire::AgentState::kRunning;
    status.trial_id = options_.trial_id;
    status.dds_vendor = a.dds_vendor;
    status.mocap_subject = a.mocap_subject;
    writer_->Append(status, {.recv_ns = start_ns, .src_ns = 0});
  }
  writer_->Flush();
}

SyntheticLog::~SyntheticLog() { Close(); }

int64_t SyntheticLog::RecvAt(int64_t tau_ns) const {
  return options_.trial.recorder_start_ns +
         static_cast<int64_t>(static_cast<double>(tau_ns) / options_.trial.speed_factor);
}

void SyntheticLog::AdvanceTo(double t_s) {
  const auto until_ns = static_cast<int64_t>(std::llround(t_s * 1e9));
  // Trial time tau is the sample's receive time less START and the latency
  // (at most 3x latency_ns in the synthetic trial), scaled by the speed factor.
  const int64_t until_recv_ns = RecvAt(until_ns) + 3 * options_.trial.latency_ns;
  for (; next_truth_ < data_.truth.size() && data_.truth[next_truth_].recv_ns <= until_recv_ns; ++next_truth_) {
    const analysis::TruthSample& s = data_.truth[next_truth_];
    writer_->Append(analysis::ToMocapPose(s), {.recv_ns = s.recv_ns, .src_ns = 0});
    ++rows_written_;
  }
  for (; next_odom_ < data_.odom.size() && data_.odom[next_odom_].recv_ns <= until_recv_ns; ++next_odom_) {
    const analysis::OdomSample& s = data_.odom[next_odom_];
    wire::Telemetry t = analysis::ToTelemetry(s, options_.trial_id);
    t.memory_size = static_cast<uint16_t>(std::min<int64_t>(s.t_ns / 10'000'000'000LL, 20));  // a slow rise, for the UI
    writer_->Append(t, {.recv_ns = s.recv_ns, .src_ns = 0});
    ++rows_written_;
  }
  for (; next_event_ < data_.events.size() && data_.events[next_event_].recv_ns <= until_recv_ns; ++next_event_) {
    const analysis::EventSample& s = data_.events[next_event_];
    writer_->Append(analysis::ToRobotEvent(s, options_.trial_id), {.recv_ns = s.recv_ns, .src_ns = 0});
    ++rows_written_;
  }
  t_written_ns_ = std::max(t_written_ns_, until_ns);
  writer_->Flush();
}

void SyntheticLog::AppendMarkerEvent(const std::string& marker) {
  WriteMarkerEvent(*writer_, data_.agents.front().robot_id, options_.trial_id, marker_seq_++, t_written_ns_,
                   RecvAt(t_written_ns_), marker);
}

void SyntheticLog::Stop() {
  writer_->MarkStop(RecvAt(t_written_ns_), "duration");
  writer_->Flush();
}

void SyntheticLog::Close() {
  if (writer_) writer_->Close();
}

}  // namespace swarm::dashboard
