#include "ground_station/orchestrator/agent_directory.h"

#include <algorithm>
#include <cstdio>

#include "idl/wire_names.h"
#include "spec/controller_params_io.h"

namespace swarm::orchestrator {

namespace {

// One process, by its instance id (random per process start), so that two
// processes on one host, or on hosts with one name (containers, network
// namespaces), are told apart. Statuses without one (0: a tool that does
// not set it) are compared by what they say about themselves.
bool SameAgent(const wire::AgentStatus& a, const wire::AgentStatus& b) {
  if (a.instance_id != 0 && b.instance_id != 0) return a.instance_id == b.instance_id;
  return a.host == b.host && a.kind == b.kind && a.dds_vendor == b.dds_vendor;
}

// "REAL fastdds on host epuck-3, instance 1f3a09c2d4e5b607".
std::string DescribeInstance(const wire::AgentStatus& s) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(s.instance_id));
  return Describe(s) + ", instance " + (s.instance_id != 0 ? std::string(hex) : std::string("not set"));
}

const AgentRecord* FindIn(const std::vector<AgentRecord>& agents, const std::string& id) {
  for (const AgentRecord& a : agents) {
    if (a.status.robot_id == id) return &a;
  }
  return nullptr;
}

}  // namespace

std::string Describe(const wire::AgentStatus& s) {
  std::string out = wire::EnumName(s.kind);
  out += ' ';
  out += s.dds_vendor.empty() ? "unknown-vendor" : s.dds_vendor;
  out += " on host ";
  out += s.host.empty() ? "?" : s.host;
  return out;
}

void AgentDirectory::OnStatus(const wire::AgentStatus& status, int64_t recv_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = agents_.find(status.robot_id);
  if (it == agents_.end()) {
    AgentRecord r;
    r.status = status;
    r.first_seen_ns = r.last_seen_ns = recv_ns;
    agents_.emplace(status.robot_id, std::move(r));
    return;
  }
  AgentRecord& r = it->second;
  if (r.alive && !SameAgent(r.status, status) && !r.conflict) {
    r.conflict = true;
    r.conflict_detail = "two agents claim robot id '" + status.robot_id + "': " + DescribeInstance(r.status) +
                        " and " + DescribeInstance(status);
  }
  if (!r.alive) {  // a new agent (or the same one, restarted) took the id over
    r.first_seen_ns = recv_ns;
    r.conflict = false;
    r.conflict_detail.clear();
  }
  r.status = status;
  r.last_seen_ns = recv_ns;
  r.alive = true;
}

void AgentDirectory::OnLost(const std::string& robot_id, int64_t recv_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = agents_.find(robot_id);
  if (it == agents_.end()) return;
  it->second.alive = false;
  it->second.last_seen_ns = recv_ns;
}

std::vector<AgentRecord> AgentDirectory::Snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<AgentRecord> out;
  for (const auto& [id, r] : agents_) out.push_back(r);
  return out;
}

std::optional<AgentRecord> AgentDirectory::Find(const std::string& robot_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = agents_.find(robot_id);
  if (it == agents_.end()) return std::nullopt;
  return it->second;
}

SlotPlan PlanSlots(const spec::TrialSpec& spec, const std::vector<AgentRecord>& agents) {
  SlotPlan plan;
  for (const spec::RobotSlot& slot : spec.robots) {
    const AgentRecord* a = FindIn(agents, slot.id);
    const bool live = a && a->alive;
    if (slot.mode == spec::SlotMode::kSim) {
      if (live) {
        plan.errors.push_back("slot '" + slot.id + "' is 'sim' but an agent already claims that id (" +
                              Describe(a->status) + "): rename one of them or make the slot 'auto'");
      } else {
        plan.sim_ids.push_back(slot.id);
      }
      continue;
    }
    if (live && a->conflict) {
      plan.errors.push_back(a->conflict_detail + ": stop one of them");
      continue;
    }
    if (live && a->status.state == wire::AgentState::kFault) {
      plan.errors.push_back("agent '" + slot.id + "' (" + Describe(a->status) + ") is in FAULT: " +
                            (a->status.message.empty() ? "no message" : a->status.message));
      continue;
    }
    if (live) {
      plan.agent_ids.push_back(slot.id);
    } else if (slot.mode == spec::SlotMode::kReal) {
      plan.errors.push_back("slot '" + slot.id + "' is 'real' but no agent claimed it within the discovery timeout (" +
                            spec::JsonNumber(spec.discovery_timeout_s) + " s): is its robot_agent running on domain " +
                            std::to_string(spec.dds.domain) + " with --id " + slot.id + "?");
    } else {
      plan.sim_ids.push_back(slot.id);
    }
  }
  for (const AgentRecord& a : agents) {
    if (!a.alive) continue;
    const bool named = std::any_of(spec.robots.begin(), spec.robots.end(),
                                   [&](const spec::RobotSlot& s) { return s.id == a.status.robot_id; });
    if (!named) {
      plan.warnings.push_back("agent '" + a.status.robot_id + "' (" + Describe(a.status) +
                              ") is on the wire but not in the spec: it will ignore this trial");
    }
  }
  return plan;
}

bool AllAgentSlotsClaimed(const spec::TrialSpec& spec, const std::vector<AgentRecord>& agents) {
  for (const spec::RobotSlot& slot : spec.robots) {
    if (slot.mode == spec::SlotMode::kSim) continue;
    const AgentRecord* a = FindIn(agents, slot.id);
    if (!a || !a->alive) return false;
  }
  return true;
}

}  // namespace swarm::orchestrator
