// Plain -> Cyclone DDS generated (a borrowing view) -> plain for every type,
// no network: a field missing from either direction breaks operator==.
#include "swarm_dds/cyclonedds/convert.h"

#include <gtest/gtest.h>

#include "swarm_dds/convert_test_util.h"
#include "swarm_dds/dds_test_util.h"

namespace swarm::dds::cyclone {
namespace {

TEST(CycloneConvert, EveryTypeRoundTrips) {
  testing::ExpectEveryTypeRoundTrips([](const auto& in) {
    using Plain = std::decay_t<decltype(in)>;
    typename GenOf<Plain>::Type gen{};
    Scratch scratch;
    ToGen(in, gen, scratch);  // a view borrowing `in`'s strings
    Plain out;
    FromGen(gen, out);
    return out;
  });
}

TEST(CycloneConvert, ViewBorrowsTheStrings) {
  const wire::TrialCommand in = testing::MakeTrialCommand();
  swarm_msg_TrialCommand gen{};
  Scratch scratch;
  ToGen(in, gen, scratch);
  EXPECT_EQ(gen.trial_id, in.trial_id.c_str());  // no copy
  ASSERT_EQ(gen.robot_ids._length, in.robot_ids.size());
  EXPECT_EQ(gen.robot_ids._buffer[1], in.robot_ids[1].c_str());
  EXPECT_FALSE(gen.robot_ids._release);  // nothing for Cyclone to free
}

TEST(CycloneConvert, EmptySequenceAndNullStrings) {
  wire::TrialCommand empty;
  swarm_msg_TrialCommand gen{};
  Scratch scratch;
  ToGen(empty, gen, scratch);
  EXPECT_EQ(gen.robot_ids._length, 0u);
  wire::TrialCommand out = testing::MakeTrialCommand();
  FromGen(gen, out);
  EXPECT_EQ(out, empty);
  gen.trial_id = nullptr;  // what a sample without valid data may hold
  FromGen(gen, out);
  EXPECT_EQ(out.trial_id, "");
}

}  // namespace
}  // namespace swarm::dds::cyclone
