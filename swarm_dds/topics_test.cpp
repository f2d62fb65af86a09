#include "swarm_dds/topics.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace swarm::dds {
namespace {

constexpr TopicId kAll[] = {TopicId::kTrial,     TopicId::kStatus,      TopicId::kTelemetry,
                            TopicId::kEvents,    TopicId::kMocap,       TopicId::kVirtualIr,
                            TopicId::kBodySensors, TopicId::kBodyCommand};

TEST(Topics, NamesAndTypesAreTheContract) {
  EXPECT_EQ(Topic(TopicId::kTrial).name, "swarm/trial");
  EXPECT_EQ(Topic(TopicId::kStatus).name, "swarm/status");
  EXPECT_EQ(Topic(TopicId::kTelemetry).name, "swarm/telemetry");
  EXPECT_EQ(Topic(TopicId::kEvents).name, "swarm/events");
  EXPECT_EQ(Topic(TopicId::kMocap).name, "mocap/pose");
  EXPECT_EQ(Topic(TopicId::kVirtualIr).name, "sim/virtual_ir");
  EXPECT_EQ(Topic(TopicId::kBodySensors).name, "sim/body_sensors");
  EXPECT_EQ(Topic(TopicId::kBodyCommand).name, "sim/body_command");
  EXPECT_EQ(Topic(TopicId::kTelemetry).type_name, "swarm::msg::Telemetry");
  std::set<std::string_view> names;
  for (TopicId id : kAll) {
    EXPECT_EQ(Topic(id).id, id);
    EXPECT_EQ(Topic(id).type_name.substr(0, 12), "swarm::msg::");
    names.insert(Topic(id).name);
  }
  EXPECT_EQ(names.size(), std::size(kAll));
}

TEST(Topics, QosFollowsDesign) {
  const QosSpec& trial = Topic(TopicId::kTrial).qos;
  EXPECT_EQ(trial.reliability, Reliability::kReliable);
  EXPECT_EQ(trial.durability, Durability::kTransientLocal);
  EXPECT_EQ(trial.history, History::kKeepLast);
  EXPECT_EQ(trial.depth, 1);

  const QosSpec& status = Topic(TopicId::kStatus).qos;
  EXPECT_EQ(status.reliability, Reliability::kReliable);
  EXPECT_EQ(status.durability, Durability::kTransientLocal);
  EXPECT_EQ(status.depth, 1);
  EXPECT_GT(status.liveliness_lease_ns, 0);
  EXPECT_LE(status.liveliness_lease_ns, 1'000'000'000);  // loss seen within ~1 s

  // Telemetry never blocks the control loop.
  EXPECT_EQ(Topic(TopicId::kTelemetry).qos.reliability, Reliability::kBestEffort);
  EXPECT_EQ(Topic(TopicId::kTelemetry).qos.history, History::kKeepLast);

  const QosSpec& events = Topic(TopicId::kEvents).qos;
  EXPECT_EQ(events.reliability, Reliability::kReliable);
  EXPECT_EQ(events.history, History::kKeepAll);
  // A late or restarted recorder still gets a trial's first events.
  EXPECT_EQ(events.durability, Durability::kTransientLocal);
  EXPECT_EQ(events.durable_depth, 10'000);

  EXPECT_EQ(Topic(TopicId::kMocap).qos.reliability, Reliability::kBestEffort);
  EXPECT_EQ(Topic(TopicId::kBodySensors).qos.reliability, Reliability::kReliable);
  EXPECT_EQ(Topic(TopicId::kBodyCommand).qos.reliability, Reliability::kReliable);
  for (TopicId id : kAll) {
    if (id != TopicId::kStatus) {
      EXPECT_EQ(Topic(id).qos.liveliness_lease_ns, 0) << Topic(id).name;
    }
  }
}

TEST(Topics, ReaderOptionsChangeOnlyTheirField) {
  const QosSpec body = Topic(TopicId::kBodyCommand).qos;
  const QosSpec best_effort = ReaderQos(TopicId::kBodyCommand, {.best_effort = true});
  EXPECT_EQ(body.reliability, Reliability::kReliable);
  EXPECT_EQ(best_effort.reliability, Reliability::kBestEffort);
  EXPECT_EQ(best_effort.history, body.history);
  EXPECT_EQ(best_effort.depth, body.depth);
  EXPECT_EQ(ReaderQos(TopicId::kBodyCommand, {.keep_all = true}).history, History::kKeepAll);
  EXPECT_EQ(ReaderQos(TopicId::kBodyCommand, {.keep_all = true}).reliability, Reliability::kReliable);
}

TEST(Topics, UnknownIdThrows) { EXPECT_THROW(Topic(static_cast<TopicId>(99)), std::invalid_argument); }

}  // namespace
}  // namespace swarm::dds
