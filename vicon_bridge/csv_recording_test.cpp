#include "vicon_bridge/csv_recording.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

#include <cmath>
#include <numbers>

namespace swarm::vicon {
namespace {

const char* kTracker =
    "Objects\n"
    "100\n"
    ",,Global Angle epuck11,,,Global Position epuck11,,,Global Angle epuck12,,,Global Position epuck12,,\n"
    "Frame,Sub Frame,RX,RY,RZ,TX,TY,TZ,RX,RY,RZ,TX,TY,TZ\n"
    ",,rad,rad,rad,mm,mm,mm,rad,rad,rad,mm,mm,mm\n"
    "1,0,0,0,0.5,100,200,10,0,0,1.5,-300,400,12\n"
    "2,0,0,0,0.6,101,201,10,,,,,,\n"
    "4,0,0,0,0.7,102,202,10,0,0,1.6,-301,401,12\n";

TEST(CsvRecording, TrackerExport) {
  const CsvRecording r = ParseViconCsv(kTracker, "t.csv");
  EXPECT_EQ(r.section, "Objects");
  EXPECT_EQ(r.frame_rate_hz, 100.0);
  ASSERT_EQ(r.subjects, (std::vector<std::string>{"epuck11", "epuck12"}));
  ASSERT_EQ(r.frames.size(), 3u);
  EXPECT_EQ(r.frames[0].frame_number, 1u);
  EXPECT_EQ(r.frames[0].line, 6);
  EXPECT_EQ(r.frames[0].objects[1].translation_mm[0], -300.0);
  EXPECT_EQ(r.frames[0].objects[1].rotation_rad[2], 1.5);
  EXPECT_FALSE(r.frames[0].occluded[1]);
  EXPECT_TRUE(r.frames[1].occluded[1]);   // empty cells
  EXPECT_FALSE(r.frames[1].occluded[0]);
  EXPECT_EQ(r.frames[2].frame_number, 4u);
}

TEST(CsvRecording, ColumnsFoundByLabelNotPosition) {
  // Translation before rotation, an extra quality column, CRLF line ends.
  const char* text =
      "Objects\r\n"
      "50\r\n"
      ",,Global Position A,,,,Global Angle A,,\r\n"
      "Frame,Sub Frame,TX,TY,TZ,Quality,RX,RY,RZ\r\n"
      ",,mm,mm,mm,,rad,rad,rad\r\n"
      "7,0,1,2,3,0.9,0.1,0.2,0.3\r\n";
  const CsvRecording r = ParseViconCsv(text, "p.csv");
  ASSERT_EQ(r.subjects.size(), 1u);
  EXPECT_EQ(r.frames[0].objects[0].translation_mm[2], 3.0);
  EXPECT_EQ(r.frames[0].objects[0].rotation_rad[0], 0.1);
  EXPECT_EQ(r.frame_rate_hz, 50.0);
}

TEST(CsvRecording, NexusSegmentsWithOtherSectionsAndDegrees) {
  const char* text =
      "Devices\n"
      "1000\n"
      ",,Force Plate\n"
      "Frame,Sub Frame,Fx\n"
      ",,N\n"
      "1,0,0.5\n"
      "\n"
      "Segments\n"
      "100\n"
      ",,robot:robot,,,,,\n"
      "Frame,Sub Frame,RX,RY,RZ,TX,TY,TZ\n"
      ",,deg,deg,deg,m,m,m\n"
      "10,0,0,0,90,1.5,2,0.01\n"
      "11,0,0,0,180,1.5,2,0.01\n"
      "\n"
      "Trajectories\n"
      "100\n";
  const CsvRecording r = ParseViconCsv(text, "n.csv");
  EXPECT_EQ(r.section, "Segments");
  ASSERT_EQ(r.subjects, (std::vector<std::string>{"robot:robot"}));
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_NEAR(r.frames[0].objects[0].rotation_rad[2], std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(r.frames[0].objects[0].translation_mm[0], 1500.0);
}

TEST(CsvRecording, NexusTrajectoriesHaveNoRotation) {
  const char* text =
      "Trajectories\n"
      "100\n"
      ",,epuck:M1,,\n"
      "Frame,Sub Frame,X,Y,Z\n"
      ",,mm,mm,mm\n"
      "1,0,1,2,3\n";
  const CsvRecording r = ParseViconCsv(text, "tr.csv");
  EXPECT_EQ(r.frames[0].objects[0].translation_mm[1], 2.0);
  EXPECT_EQ(r.frames[0].objects[0].rotation_rad[2], 0.0);
}

void ExpectError(const std::string& text, const std::string& needle) {
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>([&] { ParseViconCsv(text, "bad.csv"); }, needle));
}

TEST(CsvRecording, ErrorsNameFileAndLine) {
  const std::string head =
      "Objects\n100\n,,Global Angle A,,,Global Position A,,\nFrame,Sub Frame,RX,RY,RZ,TX,TY,TZ\n,,rad,rad,rad,mm,mm,mm\n";
  ExpectError(head + "1,0,0,0,0,1,2,x\n", "bad.csv:6: column 8 (TZ of 'A')");
  ExpectError(head + "1,0,0,0,0,1,2,3\n1,0,0,0,0,1,2,3\n", "bad.csv:7: Frame 1 is not after");
  ExpectError(head + "1,0,0,0,0,1,2,nan\n", "bad.csv:6");
  ExpectError(head, "bad.csv:6: no data rows");
  ExpectError("Objects\nfast\n", "bad.csv:");
  ExpectError("Objects\nabc\n,,A\nFrame\n,\n1\n", "bad.csv:2: expected the frame rate");
  ExpectError("hello,world\n", "bad.csv:1: no 'Objects'");
  ExpectError("", "bad.csv:1: empty file");
  ExpectError("Objects\n100\n,,Global Angle A,,,Global Position A,,\nFrame,Sub Frame,RX,RY,RZ,TX,TY,TZ\n"
              ",,rad,rad,rad,inch,mm,mm\n1,0,0,0,0,1,2,3\n",
              "bad.csv:5: column 6 (TX of 'A'): unknown length unit 'inch'");
  ExpectError("Objects\n100\n,,A,,\nFrame,Sub Frame,RX,RY,RZ\n,,rad,rad,rad\n1,0,0,0,0\n",
              "bad.csv:4: subject 'A': missing TX");
  ExpectError("Objects\n100\n,,A,,,,,\nSubFrame,RX,RY,RZ,TX,TY,TZ\n,rad,rad,rad,mm,mm,mm\n1,0,0,0,0,1,2\n",
              "bad.csv:4: no 'Frame' column");
}

TEST(CsvRecording, MissingFileNamed) {
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { ReadViconCsv("/nonexistent/x.csv"); }, "/nonexistent/x.csv"));
}

}  // namespace
}  // namespace swarm::vicon
