#include "idl/wire_names.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace swarm::wire {
namespace {

// The enumerators of every enum in idl/swarm.idl, in order, as written there
// (with their prefix: "EV_OBSTACLE_CONFIRMED").
std::map<std::string, std::vector<std::string>> IdlEnums() {
  std::ifstream in(SWARM_IDL_PATH);
  std::stringstream text;
  text << in.rdbuf();
  std::string idl = std::regex_replace(text.str(), std::regex("//[^\n]*"), "");
  std::map<std::string, std::vector<std::string>> out;
  const std::regex enum_re(R"(enum\s+(\w+)\s*\{([^}]*)\})");
  for (auto it = std::sregex_iterator(idl.begin(), idl.end(), enum_re); it != std::sregex_iterator(); ++it) {
    std::vector<std::string>& names = out[(*it)[1]];
    const std::string body = (*it)[2];
    const std::regex word(R"(\w+)");
    for (auto w = std::sregex_iterator(body.begin(), body.end(), word); w != std::sregex_iterator(); ++w) {
      names.push_back(w->str());
    }
  }
  return out;
}

template <typename E>
std::vector<std::string> TableOf() {
  const auto& t = NamesOf(E{});
  return {t.names.begin(), t.names.end()};
}

// Each table is the IDL's enumerators in IDL order, without their common
// prefix (EV_, FSM_, ...): so enumerator i of the C++ enum, which the vendors'
// generated code maps by value, has the IDL name of value i.
TEST(WireNames, EveryTableIsTheIdlEnumeratorsWithoutTheirPrefix) {
  const auto idl = IdlEnums();
  std::map<std::string, std::vector<std::string>> tables;
#define SWARM_TEST_TABLE(Enum) tables[#Enum] = TableOf<Enum>();
  SWARM_WIRE_ENUMS(SWARM_TEST_TABLE)
#undef SWARM_TEST_TABLE
  ASSERT_EQ(tables.size(), idl.size()) << "an IDL enum is missing from wire_enums.h, or the reverse";
  for (const auto& [name, table] : tables) {
    ASSERT_TRUE(idl.count(name)) << name << " is not an enum of swarm.idl";
    const std::vector<std::string>& raw = idl.at(name);
    ASSERT_EQ(raw.size(), table.size()) << name;
    for (size_t i = 0; i < raw.size(); ++i) {
      const std::string& r = raw[i];
      EXPECT_TRUE(r == table[i] || (r.size() > table[i].size() && r.ends_with("_" + table[i])))
          << name << "[" << i << "]: IDL " << r << ", table " << table[i];
    }
  }
}

TEST(WireNames, NamesParseBackAndValuesOutsideTheEnumAreMarked) {
  EXPECT_STREQ(EnumName(EventKind::kAgentLost), "AGENT_LOST");
  EXPECT_EQ(kEventKindNames.Parse("AGENT_LOST"), EventKind::kAgentLost);
  EXPECT_EQ(kEventKindNames.Parse("agent_lost"), std::nullopt);
  EXPECT_EQ(kFsmStateNames.Parse(EnumName(FsmState::kRepelMove)), FsmState::kRepelMove);
  EXPECT_STREQ(EnumName(static_cast<FsmState>(99)), "INVALID");
  EXPECT_EQ(LowerName(CameraClass::kNeither), "neither");
  EXPECT_EQ(LowerName(static_cast<CameraClass>(-1)), "?");
  EXPECT_EQ(kDeadEndEscapeNames.Choices(), "OFF or RETREAT");
  EXPECT_EQ(kObstacleKindNames.Choices(" | "), "UNKNOWN, ROBOT | BOUNDARY");
}

}  // namespace
}  // namespace swarm::wire
