#include "ground_station/report/json_writer.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace swarm::report {
namespace {

TEST(JsonWriterTest, WritesNestedDocument) {
  JsonWriter j;
  j.BeginObject();
  j.Field("a", 1.5);
  j.Key("b").BeginArray().Int(1).Int(2).EndArray();
  j.Key("c").BeginObject().EndObject();
  j.Field("d", std::optional<double>());
  j.BoolField("e", true);
  j.EndObject();
  EXPECT_EQ(j.str(), "{\n  \"a\": 1.5,\n  \"b\": [\n    1,\n    2\n  ],\n  \"c\": {},\n  \"d\": null,\n  \"e\": true\n}\n");
}

TEST(JsonWriterTest, NonFiniteBecomesNullAndDoublesRoundTrip) {
  JsonWriter j;
  j.BeginArray();
  j.Number(std::numeric_limits<double>::quiet_NaN());
  j.Number(std::numeric_limits<double>::infinity());
  j.Number(0.1);
  j.Number(1e-300);
  j.EndArray();
  EXPECT_EQ(j.str(), "[\n  null,\n  null,\n  0.1,\n  1e-300\n]\n");
}

TEST(JsonWriterTest, EscapesStrings) {
  EXPECT_EQ(JsonQuote("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
  EXPECT_EQ(JsonQuote("caf\xc3\xa9"), "\"caf\xc3\xa9\"");
}

TEST(JsonWriterTest, MisuseThrows) {
  JsonWriter j;
  j.BeginObject();
  EXPECT_THROW(j.Int(1), std::logic_error);  // no key
  EXPECT_THROW(j.EndArray(), std::logic_error);
  EXPECT_THROW(j.str(), std::logic_error);   // unclosed
}

}  // namespace
}  // namespace swarm::report
