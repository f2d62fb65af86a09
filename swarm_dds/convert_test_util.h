// Test-only: the conversion check both backends' convert_test.cpp run
// (swarm_dds/fastdds, swarm_dds/cyclonedds), written once.
#pragma once

#include <gtest/gtest.h>

#include <type_traits>

#include "swarm_dds/dds_test_util.h"

namespace swarm::dds::testing {

// Every wire type's sample (ForEachSample) through a backend's conversion to
// its generated type and back: `round_trip(in)` returns the plain sample it
// gets back, which must equal `in` (a field missing from either direction
// breaks operator==) and not be the default one.
template <typename RoundTrip>
void ExpectEveryTypeRoundTrips(RoundTrip&& round_trip) {
  ForEachSample(3, [&](const auto& in) {
    using Plain = std::decay_t<decltype(in)>;
    const Plain out = round_trip(in);
    EXPECT_EQ(out, in);
    EXPECT_FALSE(out == Plain{});  // the sample really is non-default
  });
}

}  // namespace swarm::dds::testing
