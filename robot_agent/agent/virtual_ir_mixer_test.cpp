#include "robot_agent/agent/virtual_ir_mixer.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarm::agent {
namespace {

TEST(CombineIr, AddsReflectedLightPerSensor) {
  const IrReadings hw{100, 0, 50, 4000, 0, 0, 0, 7};
  const IrReadings virt{150, 235, 0, 200, 0, 0, 0, 0};
  const IrReadings out = CombineIr(hw, virt);
  EXPECT_EQ(out, (IrReadings{250, 235, 50, 4095, 0, 0, 0, 7}));
}

TEST(CombineIr, TwoWeakReflectorsCanCrossTheThresholdTogether) {
  // A real wall at about 4 cm (158) and a virtual robot at about 4 cm (158):
  // neither alone reaches the controller's 200, both together do, as the
  // sensor would with both in its cone. A per-sensor max would miss it.
  const IrReadings out = CombineIr({158, 0, 0, 0, 0, 0, 0, 0}, {158, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_GE(out[0], 200);
}

TEST(CombineIr, SaturatesAtTheAdcMaximum) {
  EXPECT_EQ(CombineIr({4095, 4000, 0, 0, 0, 0, 0, 0}, {4095, 4095, 0, 0, 0, 0, 0, 0})[0], 4095);
  EXPECT_EQ(CombineIr({4095, 4000, 0, 0, 0, 0, 0, 0}, {4095, 4095, 0, 0, 0, 0, 0, 0})[1], 4095);
}

TEST(CombineIr, SubtractsTheSimsNoReflectorFloor) {
  const IrReadings out = CombineIr({60, 60, 0, 0, 0, 0, 0, 0}, {40, 300, 0, 0, 0, 0, 0, 0}, /*virtual_floor=*/50);
  EXPECT_EQ(out[0], 60);        // 40 < floor: nothing reflected
  EXPECT_EQ(out[1], 60 + 250);
}

TEST(VirtualIrMixer, AppliesFreshReadingsAndDropsStaleOnes) {
  VirtualIrMixer mixer("epuck-1", {.max_age_ns = 200'000'000, .virtual_floor = 0});
  const IrReadings hw{10, 10, 10, 10, 10, 10, 10, 10};
  EXPECT_EQ(mixer.Apply(hw, 0), hw);  // nothing received yet
  wire::VirtualProximity sample;
  sample.robot_id = "epuck-1";
  sample.ir = {500, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(mixer.Update(sample, 1'000'000'000));
  EXPECT_EQ(mixer.Apply(hw, 1'100'000'000)[0], 510);
  EXPECT_EQ(mixer.Apply(hw, 1'200'000'000)[0], 510);  // exactly max_age: still used
  EXPECT_EQ(mixer.Apply(hw, 1'200'000'001), hw);       // stale: the virtual robot vanishes
}

TEST(VirtualIrMixer, IgnoresOtherRobotsSamples) {
  VirtualIrMixer mixer("epuck-11");
  const IrReadings hw{10, 10, 10, 10, 10, 10, 10, 10};
  wire::VirtualProximity other;
  other.robot_id = "epuck-1";
  other.ir = {3000, 3000, 3000, 3000, 3000, 3000, 3000, 3000};
  EXPECT_FALSE(mixer.Update(other, 0));
  EXPECT_EQ(mixer.Apply(hw, 0), hw);
  wire::VirtualProximity own = other;
  own.robot_id = "epuck-11";
  own.ir = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_TRUE(mixer.Update(own, 0));
  other.robot_id = "epuck-110";
  EXPECT_FALSE(mixer.Update(other, 1));  // does not replace the own reading
  EXPECT_EQ(mixer.Apply(hw, 1), (IrReadings{11, 12, 13, 14, 15, 16, 17, 18}));
}

TEST(VirtualIrMixer, RejectsANonPositiveMaxAge) {
  EXPECT_THROW(VirtualIrMixer("epuck-1", {.max_age_ns = 0, .virtual_floor = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::agent
