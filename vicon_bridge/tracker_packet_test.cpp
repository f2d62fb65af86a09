#include "vicon_bridge/tracker_packet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "vicon_bridge/test_bytes.h"

namespace swarm::vicon {
namespace {

using testing::Bytes;

ParsedDatagram Parse(const std::vector<uint8_t>& bytes) {
  ParsedDatagram out;
  ParseTrackerDatagram(bytes, out);
  return out;
}

// The names of the objects a datagram kept, in order.
std::vector<std::string> ObjectNames(const ParsedDatagram& p) {
  std::vector<std::string> names;
  for (const TrackerObject& o : p.objects) names.push_back(o.name);
  return names;
}

TEST(TrackerPacket, GoldenSingleObjectByteByByte) {
  // Frame 0x01020304 = 16909060, one item; every byte spelled out.
  std::vector<uint8_t> d = {0x04, 0x03, 0x02, 0x01,  // frame number, LE
                            0x01,                    // items in block
                            0x00,                    // item id: object
                            0x48, 0x00};             // item data size 72, LE
  const char name[] = "epuck11";
  for (int i = 0; i < 24; ++i) d.push_back(i < 7 ? static_cast<uint8_t>(name[i]) : 0);
  // 1.0 = 0x3FF0000000000000, -2.5 = 0xC004000000000000, 0.5 = 0x3FE0000000000000 (LE bytes).
  const uint8_t one[8] = {0, 0, 0, 0, 0, 0, 0xF0, 0x3F};
  const uint8_t minus_2_5[8] = {0, 0, 0, 0, 0, 0, 0x04, 0xC0};
  const uint8_t half[8] = {0, 0, 0, 0, 0, 0, 0xE0, 0x3F};
  const uint8_t zero[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (const uint8_t* v : {one, minus_2_5, half, zero, half, one}) d.insert(d.end(), v, v + 8);
  ASSERT_EQ(d.size(), 5u + 75u);

  const ParsedDatagram p = Parse(d);
  EXPECT_EQ(p.error, DatagramError::kNone);
  EXPECT_EQ(p.frame_number, 16909060u);
  EXPECT_EQ(p.declared_items, 1);
  ASSERT_EQ(p.objects.size(), 1u);
  EXPECT_EQ(p.objects[0].name, "epuck11");
  EXPECT_EQ(p.objects[0].translation_mm[0], 1.0);
  EXPECT_EQ(p.objects[0].translation_mm[1], -2.5);
  EXPECT_EQ(p.objects[0].translation_mm[2], 0.5);
  EXPECT_EQ(p.objects[0].rotation_rad[0], 0.0);
  EXPECT_EQ(p.objects[0].rotation_rad[1], 0.5);
  EXPECT_EQ(p.objects[0].rotation_rad[2], 1.0);
  EXPECT_EQ(p.trailing_bytes, 0u);
}

TEST(TrackerPacket, SeveralObjectsAndUnknownItemsSkippedBySize) {
  Bytes b;
  b.U32(42).U8(4);
  b.Object("a", 1, 2, 3, 0.1, 0.2, 0.3);
  b.U8(7).U16(5).U8(1).U8(2).U8(3).U8(4).U8(5);  // unknown id 7, 5 bytes of data
  b.U8(9).U16(0);                                // unknown id, empty
  b.Object("bb", -1, -2, -3, -0.1, -0.2, -0.3);
  const ParsedDatagram p = Parse(b.bytes());
  EXPECT_EQ(p.error, DatagramError::kNone);
  EXPECT_EQ(p.frame_number, 42u);
  ASSERT_EQ(p.objects.size(), 2u);
  EXPECT_EQ(p.objects[0].name, "a");
  EXPECT_EQ(p.objects[1].name, "bb");
  EXPECT_EQ(p.objects[1].translation_mm[2], -3.0);
  EXPECT_EQ(p.objects[1].rotation_rad[1], -0.2);
  EXPECT_EQ(p.drops.unknown_id, 2u);
  EXPECT_EQ(p.drops.Total(), 0u);
}

TEST(TrackerPacket, ThirteenObjectsFitTrackersLimit) {
  Bytes b;
  b.U32(1).U8(13);
  for (int i = 0; i < 13; ++i) {
    std::string name = "s";  // (operator+ on a literal trips gcc 12's -Wrestrict false positive)
    name += std::to_string(i);
    b.Object(name, i, i, i, 0, 0, 0);
  }
  EXPECT_LE(b.size(), kMaxTrackerDatagramBytes);
  const ParsedDatagram p = Parse(b.bytes());
  ASSERT_EQ(p.objects.size(), 13u);
  EXPECT_EQ(p.objects[12].name, "s12");
  EXPECT_EQ(p.objects[12].translation_mm[0], 12.0);
}

TEST(TrackerPacket, TooShortHeaderRejected) {
  for (size_t n = 0; n < 5; ++n) {
    std::vector<uint8_t> d(n, 0x01);
    EXPECT_EQ(Parse(d).error, DatagramError::kTooShort) << n;
  }
}

TEST(TrackerPacket, ZeroItemsIsAnEmptyValidDatagram) {
  Bytes b;
  b.U32(5).U8(0);
  const ParsedDatagram p = Parse(b.bytes());
  EXPECT_EQ(p.error, DatagramError::kNone);
  EXPECT_EQ(p.frame_number, 5u);
  EXPECT_TRUE(p.objects.empty());
}

TEST(TrackerPacket, TruncatedAtEveryByteNeverReadsPastTheEnd) {
  Bytes b;
  b.U32(3).U8(2).Object("a", 1, 2, 3, 0, 0, 0).Object("b", 4, 5, 6, 0, 0, 0);
  const auto& full = b.bytes();
  for (size_t n = 5; n < full.size(); ++n) {
    // Copy into an exactly sized buffer so ASan would catch an over-read.
    std::vector<uint8_t> d(full.begin(), full.begin() + static_cast<long>(n));
    const ParsedDatagram p = Parse(d);
    EXPECT_EQ(p.error, DatagramError::kTruncated) << n;
    EXPECT_TRUE(p.objects.empty()) << n;
  }
  EXPECT_EQ(Parse(full).objects.size(), 2u);
}

TEST(TrackerPacket, TwoHundredFiftyFiveDeclaredButFewPresentIsTruncated) {
  Bytes b;
  b.U32(3).U8(255).Object("a", 1, 2, 3, 0, 0, 0);
  EXPECT_EQ(Parse(b.bytes()).error, DatagramError::kTruncated);
}

TEST(TrackerPacket, TwoHundredFiftyFiveEmptyUnknownItemsAreFine) {
  Bytes b;
  b.U32(3).U8(255);
  for (int i = 0; i < 255; ++i) b.U8(200).U16(0);
  const ParsedDatagram p = Parse(b.bytes());
  EXPECT_EQ(p.error, DatagramError::kNone);
  EXPECT_EQ(p.drops.unknown_id, 255u);
}

TEST(TrackerPacket, SizeFieldLargerThanDatagramRejects) {
  Bytes b;
  b.U32(3).U8(1).U8(0).U16(0xffff).Name("a");
  EXPECT_EQ(Parse(b.bytes()).error, DatagramError::kTruncated);
}

TEST(TrackerPacket, ObjectWithWrongSizeDroppedOthersKept) {
  // An object item claiming 60 bytes (not 72), then a good object.
  Bytes c;
  c.U32(3).U8(2);
  c.U8(0).U16(60);
  for (int i = 0; i < 60; ++i) c.U8(0x41);
  c.Object("ok", 1, 2, 3, 0, 0, 0);
  const ParsedDatagram p = Parse(c.bytes());
  EXPECT_EQ(p.error, DatagramError::kNone);
  EXPECT_EQ(p.drops.bad_object_size, 1u);
  EXPECT_EQ(ObjectNames(p), (std::vector<std::string>{"ok"}));
}

TEST(TrackerPacket, NameWithoutNulDropped) {
  Bytes b;
  b.U32(3).U8(2);
  b.U8(0).U16(72).Name("ABCDEFGHIJKLMNOPQRSTUVWX").F64(1).F64(2).F64(3).F64(0).F64(0).F64(0);
  b.Object("good", 1, 2, 3, 0, 0, 0);
  const ParsedDatagram p = Parse(b.bytes());
  EXPECT_EQ(p.drops.bad_name, 1u);
  EXPECT_EQ(ObjectNames(p), (std::vector<std::string>{"good"}));
}

TEST(TrackerPacket, TwentyThreeCharacterNameAccepted) {
  Bytes b;
  b.U32(3).U8(1).Object("ABCDEFGHIJKLMNOPQRSTUVW", 1, 2, 3, 0, 0, 0);
  const ParsedDatagram p = Parse(b.bytes());
  ASSERT_EQ(p.objects.size(), 1u);
  EXPECT_EQ(p.objects[0].name.size(), 23u);
}

TEST(TrackerPacket, EmptyOrControlCharacterNamesDropped) {
  Bytes b;
  b.U32(3).U8(2).Object("", 1, 2, 3, 0, 0, 0).Object("a\tb", 1, 2, 3, 0, 0, 0);
  const ParsedDatagram p = Parse(b.bytes());
  EXPECT_EQ(p.drops.bad_name, 2u);
  EXPECT_TRUE(p.objects.empty());
}

TEST(TrackerPacket, NonFiniteValuesDropped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Bytes b;
  b.U32(3).U8(4);
  b.Object("n", nan, 0, 0, 0, 0, 0).Object("i", 0, 0, 0, 0, -inf, 0).Object("r", 1, 1, 1, 0, 0, inf);
  b.Object("fine", 1, 2, 3, 0.1, 0.2, 0.3);
  const ParsedDatagram p = Parse(b.bytes());
  EXPECT_EQ(p.drops.non_finite, 3u);
  EXPECT_EQ(ObjectNames(p), (std::vector<std::string>{"fine"}));
}

TEST(TrackerPacket, TrailingBytesCountedButObjectsKept) {
  Bytes b;
  b.U32(3).U8(1).Object("a", 1, 2, 3, 0, 0, 0).U8(0xAA).U8(0xBB);
  const ParsedDatagram p = Parse(b.bytes());
  EXPECT_EQ(p.error, DatagramError::kNone);
  EXPECT_EQ(p.trailing_bytes, 2u);
  EXPECT_EQ(p.objects.size(), 1u);
}

TEST(TrackerPacket, OutputIsResetBetweenCalls) {
  ParsedDatagram out;
  Bytes b;
  b.U32(3).U8(1).Object("a", 1, 2, 3, 0, 0, 0);
  ParseTrackerDatagram(b.bytes(), out);
  ASSERT_EQ(out.objects.size(), 1u);
  const std::vector<uint8_t> junk = {1, 2};
  ParseTrackerDatagram(junk, out);
  EXPECT_EQ(out.error, DatagramError::kTooShort);
  EXPECT_TRUE(out.objects.empty());
}

}  // namespace
}  // namespace swarm::vicon
