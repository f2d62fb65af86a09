#include "ground_station/dashboard/query_params.h"

#include <gtest/gtest.h>

namespace swarm::dashboard {
namespace {

TEST(QueryReader, ReadsValuesAndFallsBackWhenAbsent) {
  const QueryMap params{{"after", "12"}, {"t_s", "3.5"}, {"robot", "ep-01"}};
  QueryReader q(params, {"after", "t_s", "robot", "limit"});
  EXPECT_EQ(q.Int("after", 0, 0, 100), 12);
  EXPECT_DOUBLE_EQ(q.Double("t_s", 0.0, 0.0, 10.0), 3.5);
  EXPECT_EQ(q.Id("robot", ""), "ep-01");
  EXPECT_EQ(q.Int("limit", 7, 1, 10), 7);
  EXPECT_TRUE(q.ok()) << q.error();
}

TEST(QueryReader, UnknownParameterIsAnError) {
  const QueryMap params{{"afterr", "1"}};
  QueryReader q(params, {"after"});
  EXPECT_FALSE(q.ok());
  EXPECT_NE(q.error().find("afterr"), std::string::npos);
}

TEST(QueryReader, RepeatedParameterIsAnError) {
  const QueryMap params{{"after", "1"}, {"after", "2"}};
  QueryReader q(params, {"after"});
  EXPECT_FALSE(q.ok());
  EXPECT_NE(q.error().find("more than once"), std::string::npos);
}

TEST(QueryReader, GarbageAndOutOfRangeNumbersAreErrors) {
  for (const char* bad : {"", "abc", "1x", "1e999", "nan", "-1", "101", " 5"}) {
    const QueryMap params{{"after", bad}};
    QueryReader q(params, {"after"});
    q.Int("after", 0, 0, 100);
    EXPECT_FALSE(q.ok()) << "'" << bad << "' accepted";
    EXPECT_NE(q.error().find("'after'"), std::string::npos) << q.error();
  }
  for (const char* bad : {"nan", "inf", "1.5.2", "-0.1", "2e3"}) {
    const QueryMap params{{"t_s", bad}};
    QueryReader q(params, {"t_s"});
    q.Double("t_s", 0.0, 0.0, 1000.0);
    EXPECT_FALSE(q.ok()) << "'" << bad << "' accepted";
  }
}

TEST(QueryReader, IdRejectsPathAndMarkupCharacters) {
  for (const char* bad : {"../etc", "a/b", "<x>", "a b", ""}) {
    const QueryMap params{{"robot", bad}};
    QueryReader q(params, {"robot"});
    q.Id("robot", "");
    EXPECT_FALSE(q.ok()) << "'" << bad << "' accepted";
  }
}

}  // namespace
}  // namespace swarm::dashboard
