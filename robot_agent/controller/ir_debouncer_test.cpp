#include "robot_agent/controller/ir_debouncer.h"

#include <gtest/gtest.h>

namespace swarm::controller {
namespace {

std::array<uint16_t, 8> Ir(int sensor, uint16_t value) {
  std::array<uint16_t, 8> ir{};
  ir[sensor] = value;
  return ir;
}

TEST(WinningSensor, MaxSensorAtOrAboveThresholdWins) {
  std::array<uint16_t, 8> ir{100, 250, 300, 0, 0, 260, 199, 0};
  EXPECT_EQ(WinningSensor(ir, 200), 2);
  ir[6] = 301;
  EXPECT_EQ(WinningSensor(ir, 200), 6);
}

TEST(WinningSensor, ThresholdIsInclusive) {
  EXPECT_EQ(WinningSensor(Ir(0, 200), 200), 0);
  EXPECT_EQ(WinningSensor(Ir(0, 199), 200), std::nullopt);
}

TEST(WinningSensor, BackSensors3And4AreIgnored) {
  EXPECT_EQ(WinningSensor(Ir(3, 4095), 200), std::nullopt);
  EXPECT_EQ(WinningSensor(Ir(4, 4095), 200), std::nullopt);
  std::array<uint16_t, 8> ir{};
  ir[3] = 4000;
  ir[4] = 4000;
  ir[7] = 250;
  EXPECT_EQ(WinningSensor(ir, 200), 7);  // a weaker front sensor still wins
}

TEST(WinningSensor, TieGoesToLowerNumber) {
  std::array<uint16_t, 8> ir{};
  ir[1] = 500;
  ir[6] = 500;
  EXPECT_EQ(WinningSensor(ir, 200), 1);
}

TEST(IrDebouncer, ThreeTickSpikeIsIgnored) {
  IrDebouncer debouncer(200, 4);
  for (int t = 0; t < 3; ++t) EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(0, 0)), std::nullopt);
  for (int t = 0; t < 3; ++t) EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt) << t;
}

TEST(IrDebouncer, FourTickDetectionIsConfirmedOnTheFourthTick) {
  IrDebouncer debouncer(200, 4);
  EXPECT_EQ(debouncer.Update(Ir(5, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(5, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(5, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(5, 900)), 5);
  EXPECT_EQ(debouncer.count(), 0);  // restarted
}

TEST(IrDebouncer, ChangedWinnerRestartsTheCount) {
  IrDebouncer debouncer(200, 4);
  EXPECT_EQ(debouncer.Update(Ir(1, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(1, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(1, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(2, 900)), std::nullopt);  // new winner: count 1
  EXPECT_EQ(debouncer.candidate(), 2);
  EXPECT_EQ(debouncer.Update(Ir(2, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(2, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(2, 900)), 2);
}

TEST(IrDebouncer, BackSensorNeverConfirms) {
  IrDebouncer debouncer(200, 4);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(debouncer.Update(Ir(4, 4095)), std::nullopt);
}

TEST(IrDebouncer, DebounceOfOneConfirmsImmediately) {
  IrDebouncer debouncer(200, 1);
  EXPECT_EQ(debouncer.Update(Ir(7, 300)), 7);
}

}  // namespace
}  // namespace swarm::controller
