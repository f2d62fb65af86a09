#include "spec/controller_params_io.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/test_util.h"
#include "robot_agent/controller/params_table.h"

namespace swarm::spec {
namespace {

TEST(ControllerParamsIo, EveryFieldNamedOnceInSiUnits) {
  const auto fields = ControllerParamsFields(wire::ControllerParams{});
  EXPECT_EQ(fields.size(), 35u);
  EXPECT_EQ(fields[0].first, "rho");
  EXPECT_EQ(fields[0].second, "0.97");
  bool seen_repel = false;
  for (const auto& [name, value] : fields) {
    if (name == "repel_method") {
      EXPECT_EQ(value, "TURN_BACK");
      seen_repel = true;
    }
  }
  EXPECT_TRUE(seen_repel);
}

TEST(ControllerParamsIo, JsonQuotesEnumsNotNumbers) {
  const std::string json = ControllerParamsJson(wire::ControllerParams{});
  EXPECT_EQ(common::testing::MissingParts(json, {"\"impact_range_m\":0.15", "\"repel_method\":\"TURN_BACK\"",
                                                "\"banned_repel_boundary\":false", "\"debounce_mode\":\"TEXT\"",
                                                "\"dead_end_escape\":\"OFF\""}),
            "")
      << json;
}

// The params table (controller/params_table.h) and the wire field list
// (idl/wire_fields.h) name the same fields in the same order.
TEST(ControllerParamsIo, ParamsTableFollowsTheWireFieldList) {
  std::vector<std::string> wire_names, table_names;
  wire::ForEachField(wire::ControllerParams{}, [&](const char* name, const auto&) { wire_names.push_back(name); });
  for (const controller::ParamField& f : controller::ControllerParamFields()) table_names.push_back(f.name);
  EXPECT_EQ(table_names, wire_names);
}

TEST(ControllerParamsIo, JsonStringEscapes) {
  EXPECT_EQ(JsonString("a\"b\\c\n\x01"), "\"a\\\"b\\\\c\\n\\u0001\"");
  EXPECT_EQ(JsonNumber(0.1), "0.1");
  EXPECT_EQ(JsonNumber(1.0 / 0.0), "null");
}

}  // namespace
}  // namespace swarm::spec
