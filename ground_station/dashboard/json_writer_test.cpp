#include "ground_station/dashboard/json_writer.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace swarm::dashboard {
namespace {

TEST(JsonWriter, NestsObjectsAndArraysWithCommas) {
  JsonWriter w;
  w.BeginObject().Key("a").Int(1).Key("b").BeginArray().Int(2).Int(3).BeginObject().EndObject().EndArray();
  w.Key("c").String("x").EndObject();
  EXPECT_EQ(w.str(), R"({"a":1,"b":[2,3,{}],"c":"x"})");
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
  JsonWriter w;
  w.BeginArray().Double(std::nan("")).Fixed(std::numeric_limits<double>::infinity(), 3).Double(0.5).EndArray();
  EXPECT_EQ(w.str(), "[null,null,0.5]");
}

TEST(JsonWriter, FixedDropsTrailingZerosAndNegativeZero) {
  JsonWriter w;
  w.BeginArray().Fixed(1.25, 4).Fixed(2.0, 4).Fixed(-0.00001, 3).Fixed(0.123456, 4).EndArray();
  EXPECT_EQ(w.str(), "[1.25,2,0,0.1235]");
}

TEST(JsonWriter, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(JsonEscape("a\"b\\c\nd\x01"), "a\\\"b\\\\c\\nd\\u0001");
  JsonWriter w;
  w.BeginObject().Key("k\"").String("</script>").EndObject();
  EXPECT_EQ(w.str(), R"({"k\"":"</script>"})");
}

}  // namespace
}  // namespace swarm::dashboard
