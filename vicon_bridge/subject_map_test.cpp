#include "vicon_bridge/subject_map.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace swarm::vicon {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("vicon_subject_map_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(SubjectMap, EmptyPassesEverythingUnchanged) {
  SubjectMap map;
  EXPECT_EQ(map.Map("anything"), "anything");
}

TEST(SubjectMap, EntriesRenameAndFilter) {
  SubjectMap map;
  map.AddEntry("epuck11=epuck-11");
  map.AddEntry(" epuck12 = epuck-12 ");
  EXPECT_EQ(map.Map("epuck11"), "epuck-11");
  EXPECT_EQ(map.Map("epuck12"), "epuck-12");
  EXPECT_EQ(map.Map("wand"), std::nullopt);
  map.set_pass_unmapped(true);
  EXPECT_EQ(map.Map("wand"), "wand");
}

TEST(SubjectMap, BadEntriesNameTheEntry) {
  SubjectMap map;
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>([&] { map.AddEntry("epuck11"); }, "epuck11"));
  EXPECT_THROW(map.AddEntry("=x"), std::invalid_argument);
  EXPECT_THROW(map.AddEntry("x="), std::invalid_argument);
  map.AddEntry("a=robot");
  EXPECT_THROW(map.AddEntry("b=robot"), std::invalid_argument);  // two subjects onto one key
  EXPECT_THROW(map.AddEntry("a=other"), std::invalid_argument);
  EXPECT_NO_THROW(map.AddEntry("a=robot"));                       // repeating is harmless
}

TEST(SubjectMap, YamlFile) {
  const std::string path = WriteTemp("ok.yaml", "subjects:\n  epuck11: epuck-11\n  epuck12: epuck-12\npass_unmapped: true\n");
  SubjectMap map;
  map.LoadYamlFile(path);
  EXPECT_EQ(map.Map("epuck12"), "epuck-12");
  EXPECT_TRUE(map.pass_unmapped());
  EXPECT_EQ(map.MappedViconNames(), (std::vector<std::string>{"epuck11", "epuck12"}));
}

TEST(SubjectMap, YamlErrorsNameFileLineAndKey) {
  const std::string path = WriteTemp("dup.yaml", "subjects:\n  a: robot\n  b: robot\n");
  SubjectMap map;
  try {
    map.LoadYamlFile(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":3"), std::string::npos) << what;
    EXPECT_NE(what.find("subjects.b"), std::string::npos) << what;
  }
  const std::string unknown = WriteTemp("unknown.yaml", "subjects: {a: b}\nsubject: {}\n");
  EXPECT_THROW(SubjectMap().LoadYamlFile(unknown), std::invalid_argument);
  const std::string nested = WriteTemp("nested.yaml", "subjects:\n  a: [1, 2]\n");
  EXPECT_THROW(SubjectMap().LoadYamlFile(nested), std::invalid_argument);
  const std::string broken = WriteTemp("broken.yaml", "subjects: [a\n");
  EXPECT_THROW(SubjectMap().LoadYamlFile(broken), std::invalid_argument);
  EXPECT_THROW(SubjectMap().LoadYamlFile("/nonexistent/map.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::vicon
