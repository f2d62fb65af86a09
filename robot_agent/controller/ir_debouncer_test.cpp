#include "robot_agent/controller/ir_debouncer.h"

#include <vector>

#include <gtest/gtest.h>

namespace swarm::controller {
namespace {

std::array<uint16_t, 8> Ir(int sensor, uint16_t value) {
  std::array<uint16_t, 8> ir{};
  ir[sensor] = value;
  return ir;
}

constexpr int kNo = -1;  // Update() confirmed no sensor

// Update() once for each of `sensors` (one sensor at 900 per tick): what each
// tick confirmed.
std::vector<int> Feed(IrDebouncer& debouncer, const std::vector<int>& sensors) {
  std::vector<int> confirmed;
  for (int sensor : sensors) {
    const auto r = debouncer.Update(Ir(sensor, 900));
    confirmed.push_back(r ? *r : kNo);
  }
  return confirmed;
}
using Confirmed = std::vector<int>;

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

// Thesis §3.2 state 3.a: "This problem is eliminated by letting robots take
// another four loops, meaning to move another 40ms and compare the grabbed
// data of every loop. If the ID of the sensor with largest value over 200 has
// changed or does not exist after 40ms, the program will return the new ID or
// force e-puck back to state 2.b."
TEST(IrDebouncerText, ConfirmedAfterTheFirstReadingAndFourMoreTicks) {
  IrDebouncer debouncer(200, 4);  // kText is the default
  EXPECT_EQ(debouncer.Update(Ir(5, 900)), std::nullopt);  // the first reading
  EXPECT_TRUE(debouncer.confirming());
  for (int t = 1; t <= 3; ++t) EXPECT_EQ(debouncer.Update(Ir(5, 900)), std::nullopt) << t;
  EXPECT_EQ(debouncer.Update(Ir(5, 900)), 5);  // the fourth more: 40 ms later
  EXPECT_FALSE(debouncer.confirming());
}

TEST(IrDebouncerText, ChangedIdAfter40msReturnsTheNewIdWithoutRestarting) {
  // "... has changed ... the program will return the new ID"
  IrDebouncer debouncer(200, 4);
  EXPECT_EQ(Feed(debouncer, {1, 1, 2, 2, 2}), (Confirmed{kNo, kNo, kNo, kNo, 2}));  // still the 5th tick, not restarted
}

TEST(IrDebouncerText, NoSensorOverThresholdAfter40msGoesBackToMoving) {
  // "... or does not exist after 40ms, ... force e-puck back to state 2.b"
  IrDebouncer debouncer(200, 4);
  EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt);
  for (int t = 1; t <= 3; ++t) EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(0, 150)), std::nullopt);
  EXPECT_FALSE(debouncer.confirming());
}

TEST(IrDebouncerText, OnlyTheReadingAfter40msDecides) {
  // A one-tick spike is not confirmed; a reading that dips in between is.
  IrDebouncer spike(200, 4);
  EXPECT_EQ(spike.Update(Ir(7, 4000)), std::nullopt);
  for (int t = 1; t <= 4; ++t) EXPECT_EQ(spike.Update(Ir(7, 0)), std::nullopt) << t;
  IrDebouncer dip(200, 4);
  EXPECT_EQ(dip.Update(Ir(6, 600)), std::nullopt);
  EXPECT_EQ(dip.Update(Ir(6, 0)), std::nullopt);
  EXPECT_TRUE(dip.confirming());
  EXPECT_EQ(dip.Update(Ir(6, 600)), std::nullopt);
  EXPECT_EQ(dip.Update(Ir(6, 600)), std::nullopt);
  EXPECT_EQ(dip.Update(Ir(6, 600)), 6);
}

// Appendix 8.1 BoundryAvoidance: "if(sensorID != -1 && sensorcount < 4)
// { sensorID = -1; sensorcount++; } else sensorcount = 0;"
TEST(IrDebouncerAppendix, FourSuppressedTicksThenTheFifthConfirmsAnyId) {
  IrDebouncer debouncer(200, 4, wire::DebounceMode::kAppendix);
  EXPECT_EQ(Feed(debouncer, {0, 1, 2, 5, 6}), (Confirmed{kNo, kNo, kNo, kNo, 6}));
}

TEST(IrDebouncerAppendix, ATickWithNothingResetsTheCount) {
  IrDebouncer debouncer(200, 4, wire::DebounceMode::kAppendix);
  for (int t = 0; t < 4; ++t) EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(0, 0)), std::nullopt);
  for (int t = 0; t < 4; ++t) EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt) << t;
  EXPECT_EQ(debouncer.Update(Ir(0, 900)), 0);
}

TEST(IrDebouncerConsecutive, ThreeTickSpikeIsIgnored) {
  IrDebouncer debouncer(200, 4, wire::DebounceMode::kConsecutive);
  for (int t = 0; t < 3; ++t) EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt);
  EXPECT_EQ(debouncer.Update(Ir(0, 0)), std::nullopt);
  for (int t = 0; t < 3; ++t) EXPECT_EQ(debouncer.Update(Ir(0, 900)), std::nullopt) << t;
}

TEST(IrDebouncerConsecutive, FourTickDetectionIsConfirmedOnTheFourthTick) {
  IrDebouncer debouncer(200, 4, wire::DebounceMode::kConsecutive);
  EXPECT_EQ(Feed(debouncer, {5, 5, 5, 5}), (Confirmed{kNo, kNo, kNo, 5}));
  EXPECT_EQ(debouncer.count(), 0);  // restarted
}

TEST(IrDebouncerConsecutive, ChangedWinnerRestartsTheCount) {
  IrDebouncer debouncer(200, 4, wire::DebounceMode::kConsecutive);
  EXPECT_EQ(Feed(debouncer, {1, 1, 1, 2}), (Confirmed{kNo, kNo, kNo, kNo}));  // new winner: count 1
  EXPECT_EQ(debouncer.candidate(), 2);
  EXPECT_EQ(Feed(debouncer, {2, 2, 2}), (Confirmed{kNo, kNo, 2}));
}

TEST(IrDebouncerConsecutive, BackSensorNeverConfirms) {
  IrDebouncer debouncer(200, 4, wire::DebounceMode::kConsecutive);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(debouncer.Update(Ir(4, 4095)), std::nullopt);
}

TEST(IrDebouncerConsecutive, DebounceOfOneConfirmsImmediately) {
  IrDebouncer debouncer(200, 1, wire::DebounceMode::kConsecutive);
  EXPECT_EQ(debouncer.Update(Ir(7, 300)), 7);
}

}  // namespace
}  // namespace swarm::controller
