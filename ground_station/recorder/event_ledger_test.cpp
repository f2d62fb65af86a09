#include "ground_station/recorder/event_ledger.h"

#include <thread>

#include <gtest/gtest.h>

namespace swarm::recorder {
namespace {

wire::RobotEvent Event(const std::string& robot, const std::string& trial, uint32_t seq,
                       wire::EventKind kind = wire::EventKind::kPointStored) {
  return {.robot_id = robot, .trial_id = trial, .seq = seq, .kind = kind};
}

TEST(EventLedger, AdmitsEachRobotTrialSeqOnce) {
  EventLedger ledger;
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 0)));
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 1)));
  EXPECT_FALSE(ledger.Admit(Event("r1", "t", 0)));  // history sent again
  EXPECT_TRUE(ledger.Admit(Event("r2", "t", 0)));   // another robot
  EXPECT_TRUE(ledger.Admit(Event("r1", "u", 0)));   // another trial
  // Out of order (seqs above a hole), then the hole filled.
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 5)));
  EXPECT_FALSE(ledger.Admit(Event("r1", "t", 5)));
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 2)));
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 3)));
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 4)));
  EXPECT_FALSE(ledger.Admit(Event("r1", "t", 4)));
  EXPECT_FALSE(ledger.Admit(Event("r1", "t", 5)));
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 6)));
  EXPECT_EQ(ledger.admitted(), 9);
  EXPECT_EQ(ledger.repeats(), 4);
}

TEST(EventLedger, SeededEventsOfAContinuedLogAreRepeats) {
  EventLedger ledger;
  ledger.Seed({{"r1", "t", 0, false}, {"r1", "t", 1, false}, {"r1", "t", 2, true}});
  EXPECT_FALSE(ledger.Admit(Event("r1", "t", 1)));
  EXPECT_TRUE(ledger.Admit(Event("r1", "t", 3)));
  EXPECT_TRUE(ledger.HasTrialStop("r1", "t"));
  EXPECT_FALSE(ledger.HasTrialStop("r1", "u"));
}

TEST(EventLedger, WaitForTrialStopsNamesTheMissingAfterTheBound) {
  EventLedger ledger;
  ledger.Admit(Event("r1", "t", 0, wire::EventKind::kTrialStop));
  ledger.Admit(Event("r2", "other", 0, wire::EventKind::kTrialStop));  // another trial's
  const auto missing = ledger.WaitForTrialStops("t", {"r1", "r2", "r3"}, std::chrono::milliseconds(50));
  EXPECT_EQ(missing, (std::vector<std::string>{"r2", "r3"}));
}

TEST(EventLedger, WaitForTrialStopsReturnsOnceTheLastArrives) {
  EventLedger ledger;
  std::thread late([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ledger.Admit(Event("r1", "t", 0, wire::EventKind::kTrialStop));
  });
  // A bound far above the arrival: returning empty shows it woke up on the
  // event rather than at the bound (no timing is asserted).
  const auto missing = ledger.WaitForTrialStops("t", {"r1"}, std::chrono::seconds(30));
  late.join();
  EXPECT_TRUE(missing.empty());
}

}  // namespace
}  // namespace swarm::recorder
