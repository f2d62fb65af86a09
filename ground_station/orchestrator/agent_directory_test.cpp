#include "ground_station/orchestrator/agent_directory.h"

#include <gtest/gtest.h>

#include "spec/spec_loader.h"

namespace swarm::orchestrator {
namespace {

wire::AgentStatus Status(const std::string& id, const std::string& host, wire::AgentKind kind = wire::AgentKind::kReal) {
  wire::AgentStatus s;
  s.robot_id = id;
  s.host = host;
  s.kind = kind;
  s.dds_vendor = "fastdds";
  return s;
}

// The status of one agent process (`instance_id`) claiming robot `id`.
wire::AgentStatus Instance(const std::string& id, uint64_t instance_id) {
  wire::AgentStatus s = Status(id, "h1");
  s.instance_id = instance_id;
  return s;
}

// `d` sees one agent per (robot id, host), at time 1.
void SeeAgents(AgentDirectory& d, std::initializer_list<std::pair<const char*, const char*>> id_host) {
  for (const auto& [id, host] : id_host) d.OnStatus(Status(id, host), 1);
}

spec::TrialSpec Spec() {
  return spec::ParseTrialSpec(
      "trial: t\n"
      "arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}\n"
      "robots:\n"
      "  - {id: real1, mode: real}\n"
      "  - {id: auto1, mode: auto}\n"
      "  - {id: auto2, mode: auto}\n"
      "  - {id: sim1, mode: sim}\n"
      "stop: {duration_s: 10}\n");
}

TEST(AgentDirectory, TracksLastStatusAndLiveliness) {
  AgentDirectory d;
  d.OnStatus(Status("a", "h1"), 100);
  wire::AgentStatus ready = Status("a", "h1");
  ready.state = wire::AgentState::kReady;
  d.OnStatus(ready, 200);
  auto a = d.Find("a");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->status.state, wire::AgentState::kReady);
  EXPECT_EQ(a->first_seen_ns, 100);
  EXPECT_EQ(a->last_seen_ns, 200);
  EXPECT_TRUE(a->alive);
  EXPECT_FALSE(a->conflict);
  d.OnLost("a", 300);
  EXPECT_FALSE(d.Find("a")->alive);
  // A new agent taking a lost id over is not a conflict.
  d.OnStatus(Status("a", "h2"), 400);
  EXPECT_TRUE(d.Find("a")->alive);
  EXPECT_FALSE(d.Find("a")->conflict);
}

// Two processes on hosts of one name (containers, network namespaces, or
// simply one machine): only the instance id tells them apart.
TEST(AgentDirectory, TwoInstancesOnOneHostNameConflict) {
  AgentDirectory d;
  const wire::AgentStatus first = Instance("auto1", 0x1111);
  const wire::AgentStatus second = Instance("auto1", 0x2222);
  d.OnStatus(first, 100);
  d.OnStatus(first, 120);  // the same process again: no conflict
  EXPECT_FALSE(d.Find("auto1")->conflict);
  d.OnStatus(second, 150);
  const auto a = d.Find("auto1");
  ASSERT_TRUE(a->conflict);
  EXPECT_NE(a->conflict_detail.find("two agents claim robot id 'auto1'"), std::string::npos) << a->conflict_detail;
  EXPECT_NE(a->conflict_detail.find("instance 0000000000001111"), std::string::npos) << a->conflict_detail;
  EXPECT_NE(a->conflict_detail.find("instance 0000000000002222"), std::string::npos) << a->conflict_detail;
  // The slot is refused, with that message.
  const SlotPlan plan = PlanSlots(Spec(), d.Snapshot());
  bool refused = false;
  for (const std::string& e : plan.errors) refused = refused || e.find(a->conflict_detail) != std::string::npos;
  EXPECT_TRUE(refused);
}

// An agent restarted after its old process was seen lost has a new
// instance id and is not refused.
TEST(AgentDirectory, RestartedAgentAfterItsLossIsNotAConflict) {
  AgentDirectory d;
  d.OnStatus(Instance("auto1", 0x1111), 100);
  d.OnLost("auto1", 200);
  d.OnStatus(Instance("auto1", 0x3333), 300);
  const auto a = d.Find("auto1");
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->alive);
  EXPECT_FALSE(a->conflict);
  EXPECT_EQ(a->status.instance_id, 0x3333u);
  // And a conflict seen before the loss is over once the id is claimed anew.
  const wire::AgentStatus intruder = Instance("auto1", 0x4444);
  d.OnStatus(intruder, 400);
  EXPECT_TRUE(d.Find("auto1")->conflict);
  d.OnLost("auto1", 500);
  d.OnStatus(intruder, 600);
  EXPECT_FALSE(d.Find("auto1")->conflict);
}

TEST(AgentDirectory, TwoLiveAgentsWithOneIdConflict) {
  AgentDirectory d;
  d.OnStatus(Status("a", "h1"), 100);
  d.OnStatus(Status("a", "h2"), 150);
  const auto a = d.Find("a");
  ASSERT_TRUE(a->conflict);
  EXPECT_NE(a->conflict_detail.find("h1"), std::string::npos);
  EXPECT_NE(a->conflict_detail.find("h2"), std::string::npos);
}

TEST(PlanSlots, FillsAutoSlotsWithAgentsOrSims) {
  AgentDirectory d;
  SeeAgents(d, {{"real1", "e1"}, {"auto1", "e2"}});
  const SlotPlan plan = PlanSlots(Spec(), d.Snapshot());
  EXPECT_TRUE(plan.errors.empty());
  EXPECT_EQ(plan.agent_ids, (std::vector<std::string>{"real1", "auto1"}));
  EXPECT_EQ(plan.sim_ids, (std::vector<std::string>{"auto2", "sim1"}));
  EXPECT_TRUE(plan.warnings.empty());
  EXPECT_FALSE(AllAgentSlotsClaimed(Spec(), d.Snapshot()));
  d.OnStatus(Status("auto2", "e3"), 1);
  EXPECT_TRUE(AllAgentSlotsClaimed(Spec(), d.Snapshot()));
}

TEST(PlanSlots, MissingRealSlotIsAnErrorNamingIt) {
  AgentDirectory d;
  const SlotPlan plan = PlanSlots(Spec(), d.Snapshot());
  ASSERT_EQ(plan.errors.size(), 1u);
  EXPECT_NE(plan.errors[0].find("'real1' is 'real'"), std::string::npos) << plan.errors[0];
  // A lost agent does not fill its slot.
  d.OnStatus(Status("real1", "e1"), 1);
  d.OnLost("real1", 2);
  EXPECT_EQ(PlanSlots(Spec(), d.Snapshot()).errors.size(), 1u);
}

TEST(PlanSlots, DuplicateIdFaultAndClaimedSimSlotAreErrors) {
  AgentDirectory d;
  d.OnStatus(Status("real1", "e1"), 1);
  d.OnStatus(Status("real1", "e9"), 2);
  wire::AgentStatus fault = Status("auto1", "e2");
  fault.state = wire::AgentState::kFault;
  fault.message = "camera not found";
  d.OnStatus(fault, 1);
  d.OnStatus(Status("sim1", "e3"), 1);
  const SlotPlan plan = PlanSlots(Spec(), d.Snapshot());
  ASSERT_EQ(plan.errors.size(), 3u);
  EXPECT_NE(plan.errors[0].find("two agents claim robot id 'real1'"), std::string::npos) << plan.errors[0];
  EXPECT_NE(plan.errors[1].find("camera not found"), std::string::npos) << plan.errors[1];
  EXPECT_NE(plan.errors[2].find("'sim1' is 'sim' but an agent already claims"), std::string::npos) << plan.errors[2];
}

TEST(PlanSlots, UnnamedAgentsAreWarnings) {
  AgentDirectory d;
  SeeAgents(d, {{"real1", "e1"}, {"stranger", "e7"}});
  const SlotPlan plan = PlanSlots(Spec(), d.Snapshot());
  EXPECT_TRUE(plan.errors.empty());
  ASSERT_EQ(plan.warnings.size(), 1u);
  EXPECT_NE(plan.warnings[0].find("'stranger'"), std::string::npos);
}

}  // namespace
}  // namespace swarm::orchestrator
