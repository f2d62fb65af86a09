// The e-puck2 I2C packets against buffers written out by hand from the
// layout in i2c_codec.h (docs/epuck.md).
#include "robot_agent/body/i2c_codec.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

namespace swarm::body::i2c {
namespace {

TEST(I2cCodec, ActuatorPacketByteByByte) {
  Actuators a;
  a.left_steps_s = 600;    // 0x0258
  a.right_steps_s = -410;  // 0xFE66
  a.sound = 2;
  a.red_leds = 0x05;
  a.rgb_leds[0] = {100, 0, 50};
  a.rgb_leds[3] = {1, 2, 3};
  a.settings = settings_bit::kCalibrateIr;
  const ActuatorPacket expected = {0x58, 0x02, 0x66, 0xFE, 0x02, 0x05, 100, 0, 50, 0, 0, 0, 0, 0, 0, 1, 2, 3, 0x01,
                                   // XOR of the 19 bytes above
                                   0x58 ^ 0x02 ^ 0x66 ^ 0xFE ^ 0x02 ^ 0x05 ^ 100 ^ 50 ^ 1 ^ 2 ^ 3 ^ 0x01};
  EXPECT_EQ(EncodeActuators(a, 1000), expected);
}

TEST(I2cCodec, ActuatorSpeedsAndColoursAreClamped) {
  Actuators a;
  a.left_steps_s = 1500;
  a.right_steps_s = -32768;
  a.rgb_leds[1] = {255, 101, 100};
  a.red_leds = 0xFF;  // only 4 red LEDs
  const ActuatorPacket p = EncodeActuators(a, 800);
  EXPECT_EQ(p[0] | (p[1] << 8), 800);
  EXPECT_EQ(static_cast<int16_t>(p[2] | (p[3] << 8)), -800);
  EXPECT_EQ(p[5], 0x0F);
  EXPECT_EQ(p[9], 100);
  EXPECT_EQ(p[10], 100);
  EXPECT_EQ(p[11], 100);
  EXPECT_EQ(p[19], XorChecksum(p.data(), 19));
}

TEST(I2cCodec, SensorPacketByteByByte) {
  SensorPacket p{};
  p[0] = 0x34, p[1] = 0x02;    // prox[0] = 0x0234
  p[14] = 0xFF, p[15] = 0x0F;  // prox[7] = 4095
  p[16] = 0x10, p[17] = 0x00;  // ambient[0] = 16
  p[30] = 0xE8, p[31] = 0x03;  // ambient[7] = 1000
  p[32] = 0x01, p[33] = 0x01;  // mic[0] = 257
  p[38] = 0x00, p[39] = 0x80;  // mic[3] = 32768
  p[40] = 0x1A;                // selector 10, button pressed
  p[41] = 0xFF, p[42] = 0x7F;  // left steps 32767
  p[43] = 0x00, p[44] = 0x80;  // right steps -32768
  p[45] = 0x2C;                // TV remote
  p[47] = XorChecksum(p.data(), 47);
  const Sensors s = DecodeSensors(p);
  EXPECT_EQ(s.proximity[0], 0x0234);
  EXPECT_EQ(s.proximity[7], 4095);
  EXPECT_EQ(s.ambient[0], 16);
  EXPECT_EQ(s.ambient[7], 1000);
  EXPECT_EQ(s.microphones[0], 257);
  EXPECT_EQ(s.microphones[3], 32768);
  EXPECT_EQ(s.selector, 10);
  EXPECT_TRUE(s.button);
  EXPECT_EQ(s.left_steps, 32767);
  EXPECT_EQ(s.right_steps, -32768);
  EXPECT_EQ(s.tv_remote, 0x2C);
  EXPECT_EQ(EncodeSensors(s), p);  // the fake's encoder writes the same bytes
}

TEST(I2cCodec, WrongChecksumsAreRejectedWithBothValues) {
  SensorPacket p{};
  p[3] = 0x42;
  p[47] = 0x41;  // should be 0x42
  try {
    DecodeSensors(p);
    FAIL();
  } catch (const I2cError& e) {
    EXPECT_STREQ(e.what(), "sensor packet checksum 0x41, expected 0x42");
  }
  ActuatorPacket a = EncodeActuators({}, 1000);
  a[0] = 1;  // payload changed, checksum not
  EXPECT_THROW(DecodeActuators(a), I2cError);
}

// A read the slave abandoned half-way: 0xFF from byte 20 on. With an
// all-zero payload the XOR still matches; the selector byte gives it away.
TEST(I2cCodec, ShortReadWithAValidChecksumIsStillRejected) {
  SensorPacket p{};
  for (std::size_t i = 20; i < p.size(); ++i) p[i] = 0xFF;
  ASSERT_EQ(p[47], XorChecksum(p.data(), 47));
  EXPECT_TRUE(common::testing::ThrowsWith<I2cError>([&] { DecodeSensors(p); }, "short read"));
  SensorPacket q{};
  q[6] = 0x00, q[7] = 0x10;  // proximity[3] = 4096
  q[47] = XorChecksum(q.data(), 47);
  EXPECT_THROW(DecodeSensors(q), I2cError);
}

TEST(I2cCodec, ActuatorRoundTripThroughTheRobotsDecoder) {
  Actuators a;
  a.left_steps_s = -123;
  a.right_steps_s = 456;
  a.red_leds = 0x0A;
  a.rgb_leds[2] = {10, 20, 30};
  EXPECT_EQ(DecodeActuators(EncodeActuators(a, 1000)), a);
}

}  // namespace
}  // namespace swarm::body::i2c
