// Plain -> Fast DDS generated -> plain for every type, no network: a field
// missing from either direction of the conversion breaks operator==.
#include "swarm_dds/fastdds/convert.h"

#include <gtest/gtest.h>

#include "swarm_dds/convert_test_util.h"
#include "swarm_dds/dds_test_util.h"

namespace swarm::dds::fast {
namespace {

TEST(FastDdsConvert, EveryTypeRoundTrips) {
  testing::ExpectEveryTypeRoundTrips([](const auto& in) {
    using Plain = std::decay_t<decltype(in)>;
    typename GenOf<Plain>::Type gen;
    ToGen(in, gen);
    Plain out;
    FromGen(gen, out);
    return out;
  });
}

TEST(FastDdsConvert, ControllerParamsEveryField) {
  const wire::ControllerParams in = testing::MakeTrialCommand().params;
  msg::ControllerParams gen;
  ToGen(in, gen);
  wire::ControllerParams out;
  FromGen(gen, out);
  EXPECT_EQ(out, in);
  EXPECT_FALSE(out == wire::ControllerParams{});
}

TEST(FastDdsConvert, EmptySequenceAndStrings) {
  const wire::TrialCommand in;  // empty strings, no robot ids
  msg::TrialCommand gen;
  ToGen(in, gen);
  wire::TrialCommand out = testing::MakeTrialCommand();
  FromGen(gen, out);
  EXPECT_EQ(out, in);
}

}  // namespace
}  // namespace swarm::dds::fast
